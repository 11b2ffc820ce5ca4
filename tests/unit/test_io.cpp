// Output writers: atomic publication, summary JSON, timeseries CSV, VTU/PVD.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <vfsim/error.hpp>

#include "io/atomic_file.hpp"
#include "io/summary.hpp"
#include "io/timeseries.hpp"
#include "io/vtu_writer.hpp"

namespace fs = std::filesystem;
using namespace vfsim;

namespace {

// A fresh directory per test case, removed afterwards.
struct TempDir {
    fs::path path;
    TempDir() {
        static std::atomic<int> counter{0};
        path = fs::temp_directory_path() /
               ("vfsim_test_io_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> listing(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// Enough of XML for our own output: every start tag is closed by the matching end tag, in
// order, with exactly one root element. Returns an empty string when well formed.
std::string xml_problem(const std::string& doc) {
    std::vector<std::string> stack;
    int roots = 0;
    std::size_t i = 0;
    while ((i = doc.find('<', i)) != std::string::npos) {
        std::size_t j = doc.find('>', i);
        if (j == std::string::npos) return "unterminated tag at " + std::to_string(i);
        std::string tag = doc.substr(i + 1, j - i - 1);
        i = j + 1;
        if (tag.empty()) return "empty tag";
        if (tag.front() == '?' || tag.front() == '!') continue;
        if (tag.front() == '/') {
            std::string name = tag.substr(1);
            if (stack.empty() || stack.back() != name) return "unexpected </" + name + ">";
            stack.pop_back();
            continue;
        }
        bool self_closing = tag.back() == '/';
        std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
        if (stack.empty()) ++roots;
        if (!self_closing) stack.push_back(name);
    }
    if (!stack.empty()) return "<" + stack.back() + "> never closed";
    if (roots != 1) return std::to_string(roots) + " root elements";
    // No stray '<' or '&' in text: every '&' starts an entity.
    for (std::size_t k = doc.find('&'); k != std::string::npos; k = doc.find('&', k + 1))
        if (doc.find(';', k) == std::string::npos) return "bare '&'";
    return "";
}

bool have_python_xml() { return std::system("python3 -c 'import xml.dom.minidom' >/dev/null 2>&1") == 0; }

bool python_parses(const fs::path& file) {
    std::string cmd = "python3 -c 'import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])' '" + file.string() +
                      "' >/dev/null 2>&1";
    return std::system(cmd.c_str()) == 0;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

Mesh two_triangles() {
    Mesh m;
    m.source = "two_triangles";
    m.nodes = {Vec3(0, 0, 0), Vec3(1e-3, 0, 0), Vec3(1e-3, 1e-3, 0), Vec3(0, 1e-3, 0)};
    m.cells = {{0, 1, 2, -1}, {0, 2, 3, -1}};
    m.cell_tag = {7, 9};
    return m;
}

}  // namespace

TEST_CASE("write_file_atomic writes, replaces and leaves no temporaries", "[io]") {
    TempDir dir;
    fs::path p = dir.path / "out.txt";
    write_file_atomic(p, "first\n");
    CHECK(slurp(p) == "first\n");
    write_file_atomic(p, "second, longer\n");
    CHECK(slurp(p) == "second, longer\n");
    write_file_atomic(dir.path / "empty.txt", "");
    CHECK(fs::file_size(dir.path / "empty.txt") == 0);
    CHECK(listing(dir.path) == std::vector<std::string>{"empty.txt", "out.txt"});
}

TEST_CASE("write_file_atomic names the path and the reason on failure", "[io]") {
    TempDir dir;
    fs::path p = dir.path / "no_such_dir" / "out.txt";
    try {
        write_file_atomic(p, "x");
        FAIL("no exception");
    } catch (const Error& e) {
        std::string msg = e.what();
        CHECK(contains(msg, p.string()));
        CHECK(contains(msg, "No such file or directory"));
    }
    CHECK(listing(dir.path).empty());
}

TEST_CASE("AtomicStream publishes only on commit and keeps .partial otherwise", "[io]") {
    TempDir dir;
    fs::path p = dir.path / "big.txt";
    {
        AtomicStream s(p, 16);  // tiny buffer: the data really reaches the file before commit
        s.out() << "line one\nline two\n";
        CHECK(fs::exists(dir.path / "big.txt.partial"));
        CHECK_FALSE(fs::exists(p));
        s.commit();
        CHECK(s.committed());
        CHECK_THROWS_AS(s.out(), Error);
        s.commit();  // harmless
    }
    CHECK(slurp(p) == "line one\nline two\n");
    CHECK_FALSE(fs::exists(dir.path / "big.txt.partial"));

    fs::path q = dir.path / "killed.txt";
    {
        AtomicStream s(q);
        s.out() << "half";
    }  // no commit: what was written stays under the unfinished name
    CHECK_FALSE(fs::exists(q));
    CHECK(slurp(dir.path / "killed.txt.partial") == "half");

    CHECK_THROWS_AS(AtomicStream(dir.path / "missing" / "x.txt"), Error);
}

TEST_CASE("Summary JSON: insertion order, types, NaN as null, round-trip doubles", "[io]") {
    Summary s;
    s.set("zeta_hz", 123.5);
    s.set("alpha_m", 0.1);
    s.set("n_steps", 10);
    s.set("law", "neo_hookean");
    s.set("converged", true);
    s.set("spl_db", std::numeric_limits<double>::quiet_NaN());
    s.set("peak_pa", -std::numeric_limits<double>::infinity());
    s.set("one_m", 1.0);
    s.set("big_n", std::size_t{5000000000});
    s.set("note", std::string("say \"hi\"\n\tok\\"));
    s.set("zeta_hz", 250.0);  // replaced in place, keeps its position

    const std::string expected =
        "{\n"
        "  \"zeta_hz\": 250.0,\n"
        "  \"alpha_m\": 0.10000000000000001,\n"
        "  \"n_steps\": 10,\n"
        "  \"law\": \"neo_hookean\",\n"
        "  \"converged\": true,\n"
        "  \"spl_db\": null,\n"
        "  \"peak_pa\": null,\n"
        "  \"one_m\": 1.0,\n"
        "  \"big_n\": 5000000000,\n"
        "  \"note\": \"say \\\"hi\\\"\\n\\tok\\\\\"\n"
        "}\n";
    CHECK(s.to_json() == expected);
    CHECK(Summary().to_json() == "{}\n");

    CHECK(s.get_double("zeta_hz") == 250.0);
    CHECK(s.get_double("n_steps") == 10.0);  // ints read as numbers
    CHECK(std::isnan(s.get_double("spl_db")));
    CHECK(s.get_int("n_steps") == 10);
    CHECK(s.get_string("law") == "neo_hookean");
    CHECK(s.get_bool("converged"));
    CHECK_THROWS_AS(s.get_double("law"), Error);
    CHECK_THROWS_WITH(s.get_double("f0_hz"), Catch::Contains("zeta_hz"));

    // 17 significant digits read back bit-identical.
    Summary r;
    const double x = 1.0 / 3.0 * 1e-7;
    r.set("x_m", x);
    std::string json = r.to_json();
    std::size_t colon = json.find(": ");
    CHECK(std::strtod(json.c_str() + colon + 2, nullptr) == x);

    TempDir dir;
    s.write(dir.path / "summary.json");
    CHECK(slurp(dir.path / "summary.json") == expected);
    CHECK(listing(dir.path) == std::vector<std::string>{"summary.json"});
}

TEST_CASE("TimeseriesWriter: header, rows, .partial until commit", "[io]") {
    TempDir dir;
    fs::path p = dir.path / "timeseries.csv";
    fs::path partial = dir.path / "timeseries.csv.partial";
    {
        TimeseriesWriter w(p, {"time_s", "gap_m", "flow_m2_per_s"});
        const double r0[] = {0.0, 1e-3, 2.5e-5};
        const double r1[] = {1.5e-4, -2.5, std::numeric_limits<double>::quiet_NaN()};
        w.append(r0);
        w.append(std::span<const double>(r1));
        CHECK_THROWS_AS(w.append(std::span<const double>(r1, 2)), Error);
        CHECK(w.rows() == 2);
        CHECK(fs::exists(partial));
        CHECK_FALSE(fs::exists(p));
        w.commit();
        CHECK_FALSE(fs::exists(partial));
        CHECK(fs::exists(p));
    }
    CHECK(slurp(p) ==
          "time_s,gap_m,flow_m2_per_s\n"
          "0.0000000000e+00,1.0000000000e-03,2.5000000000e-05\n"
          "1.5000000000e-04,-2.5000000000e+00,nan\n");
    CHECK(listing(dir.path) == std::vector<std::string>{"timeseries.csv"});

    CHECK_THROWS_AS(TimeseriesWriter(dir.path / "bad.csv", {"a,b"}), Error);
    CHECK_THROWS_AS(TimeseriesWriter(dir.path / "bad.csv", {"t_s", "t_s"}), Error);
    CHECK_THROWS_AS(TimeseriesWriter(dir.path / "bad.csv", {}), Error);
}

TEST_CASE("VtuSeries writes valid VTU files and a PVD listing every step", "[io]") {
    TempDir dir;
    Mesh mesh = two_triangles();
    std::vector<Vec3> u = {Vec3(0, 0, 0), Vec3(1e-5, 0, 0), Vec3(1e-5, -2e-5, 0), Vec3(0, 3e-5, 0)};
    std::vector<double> p = {1.0, 2.0, 3.0, 4.0};
    std::vector<double> j = {1.0, 0.5};
    FieldData f;
    f.point_vectors = {{"displacement_m", &u}};
    f.point_scalars = {{"pressure_pa", &p}};
    f.cell_scalars = {{"det_f", &j}};

    VtuSeries series(dir.path);
    CHECK(xml_problem(slurp(series.pvd_path())).empty());  // valid (empty) from the start
    series.write(0, 0.0, mesh, f);
    {
        std::string pvd = slurp(dir.path / "fields.pvd");
        CHECK(contains(pvd, "file=\"fields/step_000000.vtu\""));
        CHECK_FALSE(contains(pvd, "step_000123"));
    }
    series.write(123, 2.5e-4, mesh, f);
    series.finish();
    CHECK_THROWS_AS(series.write(124, 3e-4, mesh, f), Error);

    const fs::path vtu_file = dir.path / "fields" / "step_000123.vtu";
    std::string vtu = slurp(vtu_file);
    INFO(vtu);
    CHECK(xml_problem(vtu).empty());
    CHECK(contains(vtu, "<VTKFile type=\"UnstructuredGrid\""));
    CHECK(contains(vtu, "NumberOfPoints=\"4\" NumberOfCells=\"2\""));
    CHECK(contains(vtu, "Name=\"displacement_m\" NumberOfComponents=\"3\" format=\"ascii\""));
    CHECK(contains(vtu, "1.000000000e-05 -2.000000000e-05 0\n"));
    CHECK(contains(vtu, "Name=\"pressure_pa\""));
    CHECK(contains(vtu, "Name=\"det_f\""));
    CHECK(contains(vtu, "<DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">\n          7 9\n"));
    CHECK(contains(vtu, "1.000000000e-03 1.000000000e-03 0\n"));  // a point, z = 0
    CHECK(contains(vtu, "          0 2 3\n"));                    // connectivity
    CHECK(contains(vtu, "Name=\"offsets\" format=\"ascii\">\n          3 6\n"));
    CHECK(contains(vtu, "Name=\"types\" format=\"ascii\">\n          5 5\n"));
    CHECK(contains(vtu,
                   "Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">\n"
                   "        0.00025000000000000001\n"));

    std::string pvd = slurp(dir.path / "fields.pvd");
    INFO(pvd);
    CHECK(xml_problem(pvd).empty());
    CHECK(contains(pvd, "<VTKFile type=\"Collection\""));
    CHECK(contains(pvd, "timestep=\"0\" group=\"\" part=\"0\" file=\"fields/step_000000.vtu\""));
    CHECK(contains(pvd,
                   "timestep=\"0.00025000000000000001\" group=\"\" part=\"0\" "
                   "file=\"fields/step_000123.vtu\""));

    CHECK(listing(dir.path) == std::vector<std::string>{"fields", "fields.pvd"});
    CHECK(listing(dir.path / "fields") == std::vector<std::string>{"step_000000.vtu", "step_000123.vtu"});

    if (have_python_xml()) {
        CHECK(python_parses(vtu_file));
        CHECK(python_parses(dir.path / "fields.pvd"));
    }
}

TEST_CASE("a VTU of a tetrahedron mesh has 3D points and VTK tetra cells", "[io][3d]") {
    TempDir dir;
    Mesh mesh;
    mesh.source = "one_tet";
    mesh.dim = 3;
    mesh.nodes = {Vec3(0, 0, 0), Vec3(1e-3, 0, 0), Vec3(0, 1e-3, 0), Vec3(0, 0, 2e-3)};
    mesh.cells = {{0, 1, 2, 3}};
    mesh.cell_tag = {4};
    std::vector<Vec3> u = {Vec3(0, 0, 0), Vec3(1e-5, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, -3e-5)};
    FieldData f;
    f.point_vectors = {{"displacement_m", &u}};
    const fs::path file = dir.path / "tet.vtu";
    write_vtu(file, 0.0, mesh, f);
    const std::string vtu = slurp(file);
    INFO(vtu);
    CHECK(xml_problem(vtu).empty());
    CHECK(contains(vtu, "NumberOfPoints=\"4\" NumberOfCells=\"1\""));
    CHECK(contains(vtu, "0.000000000e+00 0.000000000e+00 2.000000000e-03\n"));   // a point with its z
    CHECK(contains(vtu, "0.000000000e+00 0.000000000e+00 -3.000000000e-05\n"));  // a displacement's z
    CHECK(contains(vtu, "          0 1 2 3\n"));                                 // connectivity
    CHECK(contains(vtu, "Name=\"offsets\" format=\"ascii\">\n          4\n"));
    CHECK(contains(vtu, "Name=\"types\" format=\"ascii\">\n          10\n"));
    if (have_python_xml()) CHECK(python_parses(file));
}

TEST_CASE("VtuSeries rejects arrays that do not fit the mesh", "[io]") {
    TempDir dir;
    Mesh mesh = two_triangles();
    VtuSeries series(dir.path);
    std::vector<double> short_p = {1.0, 2.0};
    FieldData f;
    f.point_scalars = {{"pressure_pa", &short_p}};
    CHECK_THROWS_WITH(series.write(0, 0.0, mesh, f), Catch::Contains("pressure_pa"));
    FieldData g;
    std::vector<double> cells = {1.0, 2.0};
    g.cell_scalars = {{"region", &cells}};
    CHECK_THROWS_AS(series.write(0, 0.0, mesh, g), Error);
    CHECK_THROWS_AS(series.write(-1, 0.0, mesh, FieldData{}), Error);
    CHECK_THROWS_AS(series.write(0, std::nan(""), mesh, FieldData{}), Error);
    CHECK(listing(dir.path / "fields").empty());
}
