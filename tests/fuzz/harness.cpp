// The mesh and deck fuzz harnesses (see harness.hpp for the contract).
#include "harness.hpp"

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <vector>

#include <vfsim/error.hpp>
#include <vfsim/params.hpp>

#include "input/deck.hpp"
#include "input/sections.hpp"
#include "io/printable.hpp"
#include "mesh/gmsh_reader.hpp"

namespace vfsim::fuzz {

namespace {

// A failed invariant is a reader bug; std::logic_error is not a vfsim::Error, so it escapes
// the harness and the fuzzer (or the corpus test) reports the input.
void require(bool ok, const std::string& what) {
    if (!ok) throw std::logic_error("fuzz invariant violated: " + what);
}

void check_mesh(const Mesh& m) {
    const auto n = static_cast<int>(m.nodes.size());
    const auto valid = [n](int i) { return i >= 0 && i < n; };
    require(m.dim == 2 || m.dim == 3, "mesh dimension 2 or 3");
    require(m.cells.size() == m.cell_tag.size(), "one tag per cell");
    require(m.facets.size() == m.facet_tag.size(), "one tag per facet");
    require(m.points.size() == m.point_tag.size(), "one tag per point");
    for (const Vec3& p : m.nodes) require(p.allFinite(), "finite node coordinates");
    for (const Vec3& p : m.nodes) require(m.dim == 3 || p.z() == 0, "z = 0 on a 2D mesh");
    for (std::size_t t = 0; t < m.cells.size(); ++t) {
        for (int k = 0; k < m.nodes_per_cell(); ++k) require(valid(m.cells[t][k]), "cell node index in range");
        // orient_cells promises positively oriented, non-degenerate cells.
        require(m.cell_measure(static_cast<int>(t)) > 0, "positive cell measure after orientation");
    }
    for (const auto& l : m.facets)
        for (int k = 0; k < m.nodes_per_facet(); ++k) require(valid(l[k]), "facet node index in range");
    for (int v : m.points) require(valid(v), "point node index in range");
    // Every group the reader kept must be found again by name (the reader refuses clashes).
    for (const PhysicalGroup& g : m.groups) {
        require(g.dim >= 0 && g.dim <= m.dim && (m.dim == 2 || g.dim != 1), "group dimension of a kept element");
        for (int v : m.nodes_of(g.name, g.dim)) require(valid(v), "group node index in range");
    }
}

// A spec with every parameter type and modifier, standing in for a plugin's ParamList (no
// plugin is loaded here), so validation of reals, integers, booleans, strings with choices
// and real lists all see fuzzed values.
ParamList plugin_like_spec() {
    ParamList p;
    p.real("E", "Pa", "Young's modulus").positive();
    p.real("nu", "1", "Poisson ratio").fallback(0.4).range(-1.0, 0.5, /*hi_open=*/true, /*lo_open=*/true);
    p.real("p_sub", "Pa", "subglottal pressure").fallback(0.0).non_negative();
    p.integer("n", "1", "a count").fallback(std::int64_t{3}).at_least(1);
    p.boolean("on", "a switch").fallback(false);
    p.string("law", "a choice").fallback(std::string("linear")).one_of({"linear", "power"});
    p.real_list("value", "Pa", "a vector").fallback(std::vector<double>{0.0, 0.0});
    return p;
}

// Validation errors are expected (fuzzed values are mostly invalid); each table is tried on
// its own so one bad section does not hide the others.
void try_validate(const Deck& d, toml::node* n, const ParamList& spec, const std::string& context,
                  const std::vector<std::string>& extra = {}) {
    if (!n) return;
    std::vector<toml::table*> tables;
    if (auto* t = n->as_table()) tables.push_back(t);
    if (auto* a = n->as_array())
        for (toml::node& e : *a)
            if (auto* t = e.as_table()) tables.push_back(t);
    for (toml::table* t : tables) {
        try {
            d.validate(*t, spec, context, extra);
        } catch (const Error&) {
        }
    }
}

void walk(Deck& d) {
    toml::table& root = d.root();
    const ParamList plugin = plugin_like_spec();
    // Every kernel section of the table with its own keys; a plugin section's plugin keys are
    // stood in for by the plugin-like spec.
    for (const Section& sec : deck_sections()) {
        if (sec.content == SectionContent::keys)
            try_validate(d, root.get(sec.name), sec.params, sec.heading(), sec.own_keys());
        else if (sec.content == SectionContent::plugin)
            try_validate(d, root.get(sec.name), plugin, sec.heading(), sec.own_keys());
    }
    if (auto* regions = root["region"].as_array())
        for (toml::node& r : *regions)
            if (auto* t = r.as_table()) try_validate(d, t->get("material"), plugin, "material", {"type"});
}

bool has_nan(const toml::node& n) {
    if (const auto* d = n.as_floating_point()) return std::isnan(d->get());
    if (const auto* t = n.as_table())
        for (auto&& [k, v] : *t)
            if (has_nan(v)) return true;
    if (const auto* a = n.as_array())
        for (const toml::node& v : *a)
            if (has_nan(v)) return true;
    return false;
}

// The resolved deck (written for every run) must be valid TOML that reads back to the same
// tree; NaN is the one value that cannot compare equal to itself.
void check_resolved(const Deck& d) {
    const std::string text = d.resolved_text();
    toml::table back;
    try {
        back = toml::parse(std::string_view(text), std::string_view("resolved.toml"));
    } catch (const toml::parse_error& e) {
        throw std::logic_error("fuzz invariant violated: the resolved deck is not valid TOML (" +
                               std::string(e.description()) + "):\n" + text);
    }
    // The resolved deck names the deck's file paths absolute (it runs from the run's folder):
    // those must be absolute, everything else the same tree.
    toml::table mine = d.root();
    for (toml::table* t : {&back, &mine}) {
        if (toml::table* mesh = (*t)["mesh"].as_table()) {
            if (t == &back)
                if (auto f = mesh->get("file") ? mesh->get("file")->value<std::string>() : std::nullopt)
                    require(f->empty() || f->front() == '/', "the resolved deck's mesh file is absolute: " + *f);
            mesh->erase("file");
        }
        t->erase("plugins");
    }
    require(back == mine || has_nan(d.root()), "the resolved deck reads back to the same tree:\n" + text);
}

void deck_attempt(const std::string& text, const std::vector<std::string>& overrides) {
    try {
        Deck d = Deck::parse(text, "fuzz.toml", overrides);
        walk(d);
        check_resolved(d);
    } catch (const Error&) {
    }
}

}  // namespace

namespace {

// A stream that cannot seek, as a pipe: the reader then does not know the size, so only its
// own limits (line length, the reserve cap) bound its memory.
class PipeBuf : public std::streambuf {
public:
    PipeBuf(const char* data, std::size_t size) {
        char* p = const_cast<char*>(data);
        setg(p, p, p + size);
    }
};

// A message of the reader never carries a raw control byte of the input into the terminal.
void check_message(const Error& e) {
    for (const char c : std::string(e.what()))
        require(c == '\n' || c == '\t' || (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f),
                "no raw control byte in the message: " + printable(e.what()));
}

void mesh_attempt(std::istream& in) {
    Mesh m;
    try {
        m = parse_gmsh(in, "fuzz.msh", 1.0);
    } catch (const Error& e) {
        check_message(e);
        return;
    }
    check_mesh(m);
}

}  // namespace

void mesh_input(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    mesh_attempt(in);
    PipeBuf pipe(reinterpret_cast<const char*>(data), size);
    std::istream piped(&pipe);
    mesh_attempt(piped);
}

void deck_input(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    deck_attempt(text, {});
    // Overrides that create tables and change a referenced param, as `--set` does.
    deck_attempt(text, {"params.v=1.2", "time.dt=2e-6"});
    // The first line as an override of the rest: fuzzes the override syntax and path walk.
    if (const auto nl = text.find('\n'); nl != std::string::npos)
        deck_attempt(text.substr(nl + 1), {text.substr(0, nl)});
}

}  // namespace vfsim::fuzz
