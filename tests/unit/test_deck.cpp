// The deck layer: overrides, ${name} substitution, validation messages, resolved-deck writer.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <vfsim/error.hpp>
#include <vfsim/params.hpp>

#include "input/deck.hpp"
#include "input/suggest.hpp"

using namespace vfsim;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using Catch::Matchers::StartsWith;
namespace fs = std::filesystem;

namespace {

// Line numbers matter: the tests check file:line:col.
const std::string deck_text = R"([params]
v = 1.3
m_slope = -0.8
n = 3

[mesh]
file = "inputs/m5/m5_ga3.msh"
label = "run_${v}_x"

[[region]]
cells = "cover"
material = { type = "swelling_svk", E = 2.5e3, nu = 0.4, v = "${v}", m_slope = "${m_slope}" }

[[region]]
cells = "body"
material = { type = "swelling_svk", E = 8e3, nu = 0.45 }

[flow]
p_sub = 300.0
steps = "${n}"
)";

const toml::table& region(const Deck& d, std::size_t i) { return *d.root()["region"][i].as_table(); }

// A material-like spec used by the validation tests.
ParamList material_spec() {
    ParamList p;
    p.real("E", "Pa", "Young's modulus").positive();
    p.real("nu", "1", "Poisson ratio").range(-1.0, 0.5, /*hi_open=*/true);
    p.real("rho", "kg/m^3", "density").fallback(1000.0).positive();
    p.string("model", "stiffness model").one_of({"linear", "quadratic"}).fallback(std::string("linear"));
    p.integer("steps", "1", "number of load steps").fallback(std::int64_t{10}).at_least(1);
    p.boolean("verbose", "print progress").fallback(false);
    p.real_list("weights", "1", "quadrature weights").fallback(std::vector<double>{1.0}).non_negative();
    return p;
}

// Validate [mat] of a small deck; the header is on line 1, keys from line 2.
ParamValues validate_mat(const std::string& body, const std::vector<std::string>& overrides = {}) {
    Deck d = Deck::parse("[mat]\ntype = \"x\"\n" + body, "deck.toml", overrides);
    return d.validate(*d.root()["mat"].as_table(), material_spec(), "mat (x)", {"type"});
}

}  // namespace

TEST_CASE("deck parses and applies overrides", "[deck]") {
    Deck d = Deck::parse(deck_text, "inputs/deck.toml",
                         {"flow.p_sub=400", "mesh.file=\"other.msh\"", "region.1.material.E=9e3", "params.v=1.2",
                          "flow.tags=[1, 2, 3]", "new.section.key=bare_word", "region.0.cells = 'skin'"});
    const toml::table& r = d.root();
    CHECK(r["flow"]["p_sub"].value<std::int64_t>() == 400);
    CHECK(r["mesh"]["file"].value<std::string>() == "other.msh");
    CHECK(region(d, 1)["material"]["E"].value<double>() == 9e3);
    CHECK(region(d, 0)["cells"].value<std::string>() == "skin");
    CHECK(r["params"]["v"].value<double>() == 1.2);
    // The override of params.v is what ${v} sees.
    CHECK(region(d, 0)["material"]["v"].value<double>() == 1.2);
    CHECK(r["mesh"]["label"].value<std::string>() == "run_1.2_x");
    REQUIRE(r["flow"]["tags"].as_array());
    CHECK(r["flow"]["tags"].as_array()->size() == 3);
    CHECK(r["new"]["section"]["key"].value<std::string>() == "bare_word");

    CHECK(d.where(*r["flow"]["p_sub"].node()) == "--set flow.p_sub=400");
    CHECK(d.where(*r["new"].node()) == "--set new.section.key=bare_word");
    CHECK(d.where(*r["new"]["section"]["key"].node()) == "--set new.section.key=bare_word");
    CHECK(d.where(*r["flow"]["tags"][1].node()) == "--set flow.tags=[1, 2, 3]");
    // Untouched values keep their position.
    CHECK(d.where(*r["mesh"]["file"].node()) == "--set mesh.file=\"other.msh\"");
    CHECK(d.where(*region(d, 1)["cells"].node()) == "inputs/deck.toml:15:9");

    CHECK(d.file() == fs::path("inputs/deck.toml"));
    CHECK(d.dir() == fs::path("inputs"));
    CHECK(Deck::parse("a = 1", "deck.toml").dir() == fs::path("."));
    CHECK(d.overrides().size() == 7);
}

TEST_CASE("malformed overrides are refused", "[deck]") {
    const auto bad = [](const std::string& o) { return Deck::parse(deck_text, "deck.toml", {o}); };
    CHECK_THROWS_WITH(bad("flow.p_sub"), Contains("malformed override '--set flow.p_sub'") && Contains("key=value"));
    CHECK_THROWS_WITH(bad("=3"), Contains("no key"));
    CHECK_THROWS_WITH(bad("flow.p_sub="), Contains("no value"));
    CHECK_THROWS_WITH(bad("flow..p_sub=1"), Contains("empty component"));
    CHECK_THROWS_WITH(bad("region.2.cells=x"), Contains("index 2 is out of range") && Contains("has 2 entries"));
    CHECK_THROWS_WITH(bad("region.cells=x"), Contains("'region' is an array; use a 0-based index"));
    CHECK_THROWS_WITH(bad("flow.p_sub.x=1"), Contains("'flow.p_sub' is a real, not a table"));
    CHECK_THROWS_WITH(bad("flow.p_sub=\"400"), Contains("not valid TOML"));
    CHECK_THROWS_WITH(bad("flow.p_sub=[1, 2"), Contains("not valid TOML"));
    CHECK_THROWS_AS(bad("flow.p_sub"), vfsim::Error);
}

TEST_CASE("${name} substitution keeps the type; longer strings are substituted textually", "[deck]") {
    Deck d = Deck::parse(deck_text, "deck.toml");
    const toml::node& v = *region(d, 0)["material"]["v"].node();
    REQUIRE(v.is_floating_point());
    CHECK(v.value<double>() == 1.3);
    CHECK(region(d, 0)["material"]["m_slope"].value<double>() == -0.8);
    REQUIRE(d.root()["flow"]["steps"].is_integer());
    CHECK(d.root()["flow"]["steps"].value<std::int64_t>() == 3);
    CHECK(d.root()["mesh"]["label"].value<std::string>() == "run_1.3_x");
    // A substituted value reports where it is used and where its value came from.
    CHECK_THAT(d.where(v), StartsWith("deck.toml:12:") && Contains("(${v} from deck.toml:2:5)"));

    // Params may refer to params; reals, integers and strings all read as text.
    Deck p = Deck::parse(
        "[params]\na = \"${v}\"\nb = \"x${a}_${n}_${s}\"\nv = 2.5\nn = 4\ns = \"q\"\n"
        "[out]\nname = \"${b}\"\nlist = [\"${v}\", 1.0]\n",
        "p.toml");
    CHECK(p.root()["params"]["a"].value<double>() == 2.5);
    CHECK(p.root()["out"]["name"].value<std::string>() == "x2.5_4_q");
    CHECK(p.root()["out"]["list"][0].value<double>() == 2.5);

    CHECK_THROWS_WITH(Deck::parse("[params]\na = \"${b}\"\nb = \"${a}\"\n", "c.toml"),
                      Contains("cyclic reference") && Contains("${a} -> ${b} -> ${a}"));
    CHECK_THROWS_WITH(Deck::parse("[params]\nv = 1.0\n[x]\ny = \"a${v\"\n", "u.toml"),
                      StartsWith("u.toml:4:5: unterminated '${'"));
}

TEST_CASE("an undefined ${name} is an error with position and suggestion", "[deck]") {
    const std::string text = "[params]\nv = 1.3\n\n[mat]\nE = 1.0\nv = \"${vv}\"\n";
    CHECK_THROWS_WITH(Deck::parse(text, "deck.toml"),
                      Equals("deck.toml:6:5: undefined reference '${vv}'; did you mean 'v'? [params] defines: v"));
    CHECK_THROWS_WITH(Deck::parse("[mat]\nv = \"${v}\"\n", "deck.toml"), Contains("no [params] table"));
}

TEST_CASE("unreadable files and TOML syntax errors", "[deck]") {
    CHECK_THROWS_WITH(Deck::load("/nonexistent/deck.toml"), StartsWith("cannot read deck '/nonexistent/deck.toml'"));
    CHECK_THROWS_WITH(Deck::load(fs::temp_directory_path()), Contains("cannot read deck") && Contains("directory"));
    CHECK_THROWS_WITH(Deck::parse("a = 1\nb = = 2\n", "deck.toml"),
                      StartsWith("deck.toml:2:") && Contains("TOML syntax error"));
}

TEST_CASE("validate: unknown key with suggestion and file:line:col", "[deck][validate]") {
    ParamList spec;
    spec.real("E", "Pa", "Young's modulus").positive();
    spec.real("nu", "1", "Poisson ratio").range(-1.0, 0.5, true);
    spec.real("poissons_ratio", "1", "the same, long name").fallback(0.3);
    Deck d = Deck::parse("[material]\ntype = \"x\"\nE = 1e3\nnu = 0.3\n  poisons_ratio = 0.3\n", "deck.toml");
    CHECK_THROWS_WITH(d.validate(*d.root()["material"].as_table(), spec, "material (x)", {"type"}),
                      Equals("deck.toml:5:3: unknown key 'poisons_ratio' in material (x); did you mean "
                             "'poissons_ratio'? valid keys: E, nu, poissons_ratio, type"));
    // Without a close candidate there is no suggestion, only the list.
    Deck e = Deck::parse("[material]\nzzzzzz = 1\n", "deck.toml");
    CHECK_THROWS_WITH(e.validate(*e.root()["material"].as_table(), spec, "material (x)"),
                      Equals("deck.toml:2:1: unknown key 'zzzzzz' in material (x); valid keys: E, nu, poissons_ratio"));
}

TEST_CASE("validate: types, ranges, choices, required keys", "[deck][validate]") {
    CHECK_THROWS_WITH(validate_mat("E = \"abc\"\nnu = 0.3\n"),
                      Equals("deck.toml:3:5: 'E' in mat (x) must be a real number (Pa), got string \"abc\""));
    CHECK_THROWS_WITH(validate_mat("E = 1.0\nnu = 0.3\nsteps = 2.5\n"),
                      Contains("'steps' in mat (x) must be an integer (dimensionless), got real 2.5"));
    CHECK_THROWS_WITH(validate_mat("E = 1.0\nnu = 0.3\nverbose = 1\n"),
                      Contains("must be true or false, got integer 1"));

    // Open upper bound: 0.5 itself is refused.
    CHECK_THROWS_WITH(validate_mat("E = 1.0\nnu = 0.5\n"),
                      Equals("deck.toml:4:6: 'nu' in mat (x) = 0.5 is out of range [-1, 0.5) (Poisson ratio)"));
    // Closed lower bound: -1 is accepted, below it is not.
    CHECK(validate_mat("E = 1.0\nnu = -1\n").real("nu") == -1.0);
    CHECK_THROWS_WITH(validate_mat("E = 1.0\nnu = -1.01\n"), Contains("= -1.01 is out of range [-1, 0.5)"));
    // Open lower bound of positive().
    CHECK_THROWS_WITH(validate_mat("E = 0.0\nnu = 0.3\n"), Contains("'E' in mat (x) = 0 is out of range (0, inf)"));
    CHECK_THROWS_WITH(validate_mat("E = 1.0\nnu = 0.3\nsteps = 0\n"), Contains("= 0 is out of range [1, inf)"));
    CHECK_THROWS_WITH(validate_mat("E = 1.0\nnu = 0.3\nweights = [1.0, -2.0]\n"),
                      Contains("'weights' in mat (x) element #2 = -2 is out of range [0, inf)"));
    CHECK_THROWS_WITH(validate_mat("E = 1.0\nnu = 0.3\nweights = [1.0, \"a\"]\n"),
                      Contains("must be a list of real numbers (dimensionless), got string \"a\""));

    CHECK_THROWS_WITH(validate_mat("nu = 0.3\n"),
                      Equals("deck.toml:1:1: missing required key 'E' (Pa: Young's modulus) in mat (x)"));

    CHECK_THROWS_WITH(validate_mat("E = 1.0\nnu = 0.3\nmodel = \"lineer\"\n"),
                      Equals("deck.toml:5:9: 'model' in mat (x) = \"lineer\" is not one of: linear, quadratic; "
                             "did you mean 'linear'?"));

    CHECK_THROWS_WITH(validate_mat("E = nan\nnu = 0.3\n"),
                      Contains("'E' in mat (x) must be a finite real number (Pa), got nan"));
    CHECK_THROWS_WITH(validate_mat("E = inf\nnu = 0.3\n"), Contains("got inf"));

    // A bad value from the command line points at the override.
    CHECK_THROWS_WITH(validate_mat("E = 1.0\nnu = 0.3\n", {"mat.E=-5"}),
                      Equals("--set mat.E=-5: 'E' in mat (x) = -5 is out of range (0, inf) (Young's modulus)"));
    // A bad value from [params] points at the use and the definition.
    Deck d = Deck::parse("[params]\nbad = -3.0\n[mat]\nE = \"${bad}\"\nnu = 0.3\n", "deck.toml");
    CHECK_THROWS_WITH(d.validate(*d.root()["mat"].as_table(), material_spec(), "mat"),
                      StartsWith("deck.toml:4:5 (${bad} from deck.toml:2:7): 'E' in mat = -3 is out of range"));
}

TEST_CASE("validate: integers for reals, defaults filled and written back", "[deck][validate]") {
    Deck d = Deck::parse("[mat]\ntype = \"x\"\nE = 2500\nnu = 0.3\nweights = [1, 2.5]\n", "deck.toml");
    toml::table& t = *d.root()["mat"].as_table();
    const ParamValues v = d.validate(t, material_spec(), "mat (x)", {"type"});
    CHECK(v.real("E") == 2500.0);
    CHECK(v.real("nu") == 0.3);
    CHECK(v.real("rho") == 1000.0);
    CHECK(v.string("model") == "linear");
    CHECK(v.integer("steps") == 10);
    CHECK(v.boolean("verbose") == false);
    CHECK(v.real_list("weights") == std::vector<double>{1.0, 2.5});
    CHECK_FALSE(v.has("type"));
    // Written back into the deck.
    CHECK(t["rho"].value<double>() == 1000.0);
    CHECK(t["model"].value<std::string>() == "linear");
    CHECK(t["steps"].value<std::int64_t>() == 10);
    CHECK(t["verbose"].value<bool>() == false);
    CHECK(t["type"].value<std::string>() == "x");
}

TEST_CASE("closest_names", "[suggest]") {
    CHECK(closest_names("poisons_ratio", {"E", "nu", "poissons_ratio"}) == std::vector<std::string>{"poissons_ratio"});
    CHECK(closest_names("NU", {"E", "nu", "rho"}) == std::vector<std::string>{"nu"});
    CHECK(closest_names("un", {"E", "nu"}) == std::vector<std::string>{"nu"});  // transposition
    CHECK(closest_names("rhoo", {"ro", "rhooo", "rho"}) == std::vector<std::string>{"rhooo", "rho", "ro"});
    CHECK(closest_names("rhoo", {"ro", "rhooo", "rho"}, 1) == std::vector<std::string>{"rhooo"});
    CHECK(closest_names("x", {"E", "nu"}).empty());  // a full replacement is no suggestion
    CHECK(closest_names("xyzzy", {"E", "nu", "rho"}).empty());
    CHECK(closest_names("visc", {"viscosity", "material"}) == std::vector<std::string>{"viscosity"});  // prefix
    CHECK(closest_names("", {"a"}).empty());
    CHECK(did_you_mean("nuu", {"nu", "mu"}) == "; did you mean 'nu'?");
    CHECK(did_you_mean("nuu", {"nu", "mu", "nux"}) == "; did you mean 'nu' or 'nux'?");
    CHECK(did_you_mean("q", {"nu"}).empty());
}

TEST_CASE("write_resolved round-trips and leaves no temporary file", "[deck]") {
    const fs::path dir = fs::temp_directory_path() / ("vfsim_test_deck_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    { std::ofstream(dir / "deck.toml") << deck_text << "[mat]\nE = 1.0\nnu = 0.3\n"; }
    Deck d = Deck::load(dir / "deck.toml", {"flow.p_sub=400", "params.v=1.25"});
    d.validate(*d.root()["mat"].as_table(), material_spec(), "mat");
    const fs::path out_dir = dir / "out";
    fs::create_directories(out_dir);
    d.write_resolved(out_dir / "resolved.toml");

    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(out_dir)) files.push_back(e.path().filename());
    CHECK(files == std::vector<fs::path>{"resolved.toml"});

    Deck r = Deck::load(out_dir / "resolved.toml");
    CHECK(r.root()["flow"]["p_sub"].value<std::int64_t>() == 400);
    CHECK(r.root()["params"]["v"].value<double>() == 1.25);
    CHECK(region(r, 0)["material"]["v"].value<double>() == 1.25);
    CHECK(region(r, 0)["material"]["m_slope"].value<double>() == -0.8);
    CHECK(region(r, 1)["material"]["E"].value<double>() == 8e3);
    CHECK(r.root()["mesh"]["label"].value<std::string>() == "run_1.25_x");
    CHECK(r.root()["flow"]["steps"].value<std::int64_t>() == 3);
    CHECK(r.root()["mat"]["rho"].value<double>() == 1000.0);
    CHECK(r.root()["mat"]["weights"][0].value<double>() == 1.0);
    CHECK(r.root()["mat"]["model"].value<std::string>() == "linear");
    // The mesh path is written absolute (the resolved deck runs from the run's folder) ...
    const auto file = d.root()["mesh"]["file"].value<std::string>();
    if (file && !file->empty()) {
        CHECK(r.root()["mesh"]["file"].value<std::string>() ==
              fs::absolute(d.dir() / *file).lexically_normal().string());
        r.root()["mesh"].as_table()->erase("file");
        d.root()["mesh"].as_table()->erase("file");
    }
    // ... and every other value compares equal (the writer's reals read back exactly).
    CHECK(r.root() == d.root());

    // Overwriting keeps a single file; a missing folder is a readable error.
    d.write_resolved(out_dir / "resolved.toml");
    CHECK(std::distance(fs::directory_iterator(out_dir), fs::directory_iterator{}) == 1);
    CHECK_THROWS_WITH(d.write_resolved(dir / "missing" / "resolved.toml"), StartsWith("cannot write resolved deck"));
    fs::remove_all(dir);
}

TEST_CASE("write_resolved writes any TOML tree back exactly", "[deck]") {
    const std::string text = R"(top = 0.1
"key with space" = "say \"hi\"\nback\\slash\ttab é"
big = 1e20
small = 1.25e-5
two = 2.0
neg = -7
flags = [true, false]
nested = [[1, 2], ["a"], []]
points = [{ x = 1.0, y = 0.3 }, { x = 2.5, y = -0.1 }]
empty = {}
when = 2024-05-01T12:30:00Z
day = 2024-05-01

[a.b]
c = "deep"

[[region]]
cells = "cover"
[region.material]
E = 2.5e3
[[region.layers]]
t = 1e-6

[[region]]
cells = "body"
)";
    const fs::path dir = fs::temp_directory_path() / ("vfsim_test_deck_rt_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    Deck d = Deck::parse(text, "deck.toml", {"a.b.x=0.30000000000000004"});
    d.write_resolved(dir / "r.toml");
    Deck r = Deck::load(dir / "r.toml");
    CHECK(r.root() == d.root());
    CHECK(r.root()["two"].is_floating_point());
    CHECK(r.root()["a"]["b"]["x"].value<double>() == 0.1 + 0.2);
    CHECK(region(r, 0)["material"]["E"].value<double>() == 2500.0);
    CHECK(region(r, 0)["layers"][0]["t"].value<double>() == 1e-6);
    CHECK(region(r, 1)["cells"].value<std::string>() == "body");
    // Reals are written in their shortest exact form.
    std::ifstream in(dir / "r.toml");
    const std::string written((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK_THAT(written, Contains("top = 0.1\n") && Contains("small = 1.25e-05\n") && Contains("two = 2.0\n"));
    fs::remove_all(dir);
}
