// Check C9 of physics-spec-3d-growth.md (A11, non-uniform swelling from a damage field) on the
// shipped M5 decks, 2D (m5_swelling.toml, clscale 1.00) and 3D (m5_3d_swelling.toml on the
// coarse cl3.00 mesh), without solving anything: an earlier run's folder is written here
// (summary.json, deck.resolved.toml, averages.vtu with a known per-cell field D), the deck
// names it in [[region]] cell_parameter_run, and the built model must hold
//   Σ_cover V_c v_c = v̄ V_cover (to round-off), v_c − 1 ∝ D_c, body v ≡ 1, the cover density
//   ρ0 + (v̄ − 1)ρ_v in every cover cell (or ρ0 + (v_c − 1)ρ_v with the physical option),
//   a law of each cell that is the swelling law at that cell's v_c, v̄ = 1 uniform without
//   any earlier run, and every wrong earlier run refused with the key, file and line.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <vfsim/error.hpp>

#include "../../materials/swelling_svk/swelling_svk.hpp"
#include "io/vtu_writer.hpp"
#include "mesh/gmsh_reader.hpp"
#include "run/cell_parameter.hpp"
#include "run/simulation.hpp"

using namespace vfsim;
namespace fs = std::filesystem;

namespace {

struct Case {
    const char* name;
    std::string deck;
    std::vector<std::string> base_overrides;  ///< e.g. the coarse 3D mesh
    fs::path mesh;
    laws::StiffnessLaw law;
    double nu;
};

std::vector<Case> cases() {
    const std::string src = VFSIM_SOURCE_DIR;
    return {{"2D",
             src + "/inputs/decks/m5_swelling.toml",
             {"mesh.file=\"../m5/m5_ga3_cl1.00.msh\""},
             src + "/inputs/m5/m5_ga3_cl1.00.msh",
             laws::StiffnessLaw::linear,
             0.4},
            {"3D",
             src + "/inputs/decks/m5_3d_swelling.toml",
             {"mesh.file=\"../m5/m5_ga3_3d_nz15_cl3.00.msh\""},
             src + "/inputs/m5/m5_ga3_3d_nz15_cl3.00.msh",
             laws::StiffnessLaw::power,
             0.45}};
}

/// The known damage field: smooth, positive, different in every cell (from the centroid).
std::vector<double> damage_field(const Mesh& mesh) {
    std::vector<double> d(mesh.cells.size());
    for (size_t c = 0; c < d.size(); ++c) {
        Vec3 x = Vec3::Zero();
        const int n = mesh.nodes_per_cell();
        for (int k = 0; k < n; ++k) x += mesh.nodes[mesh.cells[c][k]] / n;
        d[c] = 0.5 + std::sin(1e3 * x.x()) * std::sin(1e3 * x.x()) + 2e2 * x.y() + 3e2 * x.z();
        // As averages.vtu holds it: 10 significant digits (io/vtu_writer.hpp).
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.9e", d[c]);
        d[c] = std::strtod(buf, nullptr);
    }
    return d;
}

/// An earlier run's folder as `vfsim run` leaves it, with the cover's v = `v_ref`.
fs::path write_earlier_run(const fs::path& dir, const Case& k, const std::vector<double>& D, double v_ref = 1.0,
                           const char* status = "completed", const char* field = "viscous_dissipation_mean_w_m3") {
    fs::create_directories(dir);
    std::ofstream(dir / "summary.json") << "{\n  \"status\": \"" << status << "\"\n}\n";
    std::ofstream(dir / "deck.resolved.toml")
        << "[mesh]\nfile = \"" << fs::absolute(k.mesh).lexically_normal().string() << "\"\n\n[[region]]\ncells = "
        << "\"cover\"\nmaterial = { type = \"swelling_svk\", v = " << std::to_string(v_ref) << " }\n";
    const Mesh mesh = read_gmsh(k.mesh, 1.0);
    FieldData fd;
    fd.cell_scalars = {{field, &D}};
    write_vtu(dir / "averages.vtu", 0.5, mesh, fd);
    return dir;
}

std::unique_ptr<Simulation> build(PluginManager& pm, const Case& k, std::vector<std::string> set) {
    std::vector<std::string> o = k.base_overrides;
    o.insert(o.end(), set.begin(), set.end());
    Deck deck = Deck::load(k.deck, o);
    return std::make_unique<Simulation>(pm, std::move(deck));
}

std::string quoted(const fs::path& p) {
    std::string q = "\"";
    q += p.string();
    q += '"';
    return q;
}

const std::vector<double>& v_field(const Simulation& s) {
    for (const auto& [name, values] : s.model().cell_fields)
        if (name == "cell_parameter_v") return values;
    FAIL("no cell_parameter_v field");
    static std::vector<double> none;
    return none;
}

}  // namespace

TEST_CASE("C9: the cover's v distributed by an earlier run's damage field", "[cell_parameter][c9]") {
    PluginManager pm;
    pm.load_folder(VFSIM_PLUGIN_DIR);
    const fs::path tmp = fs::temp_directory_path() / ("vfsim_c9_" + std::to_string(::getpid()));
    for (const Case& k : cases()) {
        SECTION(k.name) {
            const Mesh mesh = read_gmsh(k.mesh, 1.0);
            const std::vector<double> D = damage_field(mesh);
            const fs::path r0 = write_earlier_run(tmp / k.name / "r0", k, D);
            const double vbar = 1.3, rho0 = 1000, rho_v = 1000;
            const std::vector<std::string> distributed = {"params.v=1.3", "region.0.cell_parameter=\"v\"",
                                                          "region.0.cell_parameter_run=" + quoted(r0)};
            auto sim = build(pm, k, distributed);
            const System& sys = sim->system();
            const std::vector<double>& v = v_field(*sim);
            REQUIRE(v.size() == static_cast<size_t>(sys.mesh().num_cells()));
            const auto cover = sys.mesh().cells_of("cover");
            const auto body = sys.mesh().cells_of("body");

            // Σ_cover V_c v_c = v̄ V_cover to round-off.
            double V = 0, Vv = 0;
            for (int c : cover) V += sys.cell_measure(c), Vv += sys.cell_measure(c) * v[c];
            CHECK(std::abs(Vv - vbar * V) <= 1e-14 * vbar * V);
            // v_c − 1 ∝ D_c with one constant κ = (v̄ − 1) V / Σ V_c D_c.
            double VD = 0;
            for (int c : cover) VD += sys.cell_measure(c) * D[c];
            const double kappa = (vbar - 1) * V / VD;
            double worst = 0, vmin = INFINITY, vmax = 0;
            for (int c : cover) {
                worst = std::max(worst, std::abs((v[c] - 1) / D[c] - kappa) / kappa);
                vmin = std::min(vmin, v[c]), vmax = std::max(vmax, v[c]);
            }
            CHECK(worst < 1e-12);
            CHECK(vmax - vmin > 0.1);  // genuinely non-uniform
            CHECK(vmin > 1.0);
            // Body v ≡ 1 (its own law, not distributed), in the field written for ParaView.
            for (int c : body) REQUIRE(v[c] == 1.0);
            // Density: uniform ρ0 + (v̄ − 1)ρ_v in the cover as the reference, ρ0 in the body.
            for (int c : cover) REQUIRE(sys.density(c) == rho0 + (vbar - 1) * rho_v);
            for (int c : body) REQUIRE(sys.density(c) == rho0);
            // Each cover cell's law is the swelling law at its own v_c: same S and C at a strain.
            laws::SwellingSVKParameters p;
            p.E = 2.5e3, p.nu = k.nu, p.v = 1, p.m_slope = -0.8, p.stiffness_law = k.law;
            Mat3 F = Mat3::Identity();
            F(0, 0) = 1.03, F(0, 1) = 0.02, F(1, 1) = 0.97;
            if (sys.dim() == 3) F(2, 2) = 1.01, F(1, 2) = -0.01;
            for (size_t i = 0; i < cover.size(); i += cover.size() / 7) {
                const int c = cover[i];
                p.v = v[c];
                const laws::SwellingSVK own(p);
                Mat3 S1, S2;
                Tensor4 C1, C2;
                REQUIRE(sys.material(c).stress({F, 1.0}, S1, &C1) == Status::ok);
                REQUIRE(own.stress({F, 1.0}, S2, &C2) == Status::ok);
                CHECK((S1 - S2).norm() <= 1e-13 * S2.norm());
                CHECK((C1 - C2).norm() <= 1e-13 * C2.norm());
            }
            // The summary holds the mean (= v̄), min and max.
            for (const auto& [key, x] : sim->model().summary_scalars)
                if (key == "cover_v_mean") CHECK(x == Approx(vbar).epsilon(1e-14));

            // The physical choice: each cell's own density ρ0 + (v_c − 1)ρ_v.
            auto own = distributed;
            own.push_back("region.0.cell_parameter_density=\"per_cell\"");
            auto sim2 = build(pm, k, own);
            for (int c : cover) REQUIRE(sim2->system().density(c) == Approx(rho0 + (v[c] - 1) * rho_v).epsilon(1e-14));
            // Rule "values": the earlier run's field as it is (a swelling field, e.g. of a growth step).
            std::vector<double> swelling(D.size());
            for (size_t c = 0; c < D.size(); ++c) swelling[c] = 1.0 + 0.1 * D[c];
            const fs::path step = write_earlier_run(tmp / k.name / "step", k, swelling, 1.0, "completed", "v_field");
            auto sim3 =
                build(pm, k,
                      {"params.v=1.3", "region.0.cell_parameter=\"v\"", "region.0.cell_parameter_rule=\"values\"",
                       "region.0.cell_parameter_field=\"v_field\"", "region.0.cell_parameter_run=" + quoted(step)});
            for (int c : cover) REQUIRE(v_field(*sim3)[c] == Approx(swelling[c]).epsilon(1e-9));  // VTU: 10 digits
            for (int c : body) REQUIRE(v_field(*sim3)[c] == 1.0);
        }
    }
    fs::remove_all(tmp);
}

TEST_CASE("C9: v̄ = 1 is the uniform field whatever the key, and needs no earlier run", "[cell_parameter][c9]") {
    PluginManager pm;
    pm.load_folder(VFSIM_PLUGIN_DIR);
    for (const Case& k : cases()) {
        for (const char* field : {"viscous_dissipation_mean_w_m3", "strain_energy_mean_j_m3"}) {
            auto sim = build(pm, k,
                             {"params.v=1.0", "region.0.cell_parameter=\"v\"",
                              std::string("region.0.cell_parameter_field=\"") + field + "\""});
            for (double x : v_field(*sim)) REQUIRE(x == 1.0);
            for (int c : sim->system().mesh().cells_of("cover")) REQUIRE(sim->system().density(c) == 1000.0);
        }
    }
}

TEST_CASE("C9: an earlier run that is missing or is not R0 is refused, naming the key, file and line",
          "[cell_parameter][c9]") {
    PluginManager pm;
    pm.load_folder(VFSIM_PLUGIN_DIR);
    const fs::path tmp = fs::temp_directory_path() / ("vfsim_c9r_" + std::to_string(::getpid()));
    const Case k = cases()[0];
    const Mesh mesh = read_gmsh(k.mesh, 1.0);
    std::vector<double> D = damage_field(mesh);
    auto refused = [&](const std::vector<std::string>& set, const std::string& why) {
        std::vector<std::string> o = {"params.v=1.3", "region.0.cell_parameter=\"v\""};
        o.insert(o.end(), set.begin(), set.end());
        try {
            build(pm, k, o);
            FAIL("accepted: " << why);
        } catch (const Error& e) {
            const std::string m = e.what();
            INFO(m);
            CHECK(m.find(why) != std::string::npos);
            CHECK(m.find("cell_parameter") != std::string::npos);  // the key
        }
    };
    auto run = [&](const fs::path& p) { return "region.0.cell_parameter_run=" + quoted(p); };
    refused({}, "needs cell_parameter_run");
    refused({run(tmp / "nowhere")}, "is not a folder");
    refused({run(write_earlier_run(tmp / "failed", k, D, 1.0, "failed"))}, "did not complete");
    refused({run(write_earlier_run(tmp / "swollen", k, D, 1.3))}, "not 1");
    refused({run(write_earlier_run(tmp / "other_field", k, D, 1.0, "completed", "von_mises_mean_pa"))},
            "has no cell array 'viscous_dissipation_mean_w_m3'; its cell arrays: region, von_mises_mean_pa");
    D[3] = -1;
    refused({run(write_earlier_run(tmp / "negative", k, D))}, "≥ 0");
    // Another mesh: the same folder read by the 3D deck.
    const Case k3 = cases()[1];
    D = damage_field(mesh);
    try {
        build(pm, k3, {"params.v=1.3", "region.0.cell_parameter=\"v\"", run(write_earlier_run(tmp / "m", k, D))});
        FAIL("a run on another mesh was accepted");
    } catch (const Error& e) {
        CHECK(std::string(e.what()).find("a cell field maps only onto the same mesh") != std::string::npos);
    }
    // The place of the key in a deck file: file:line.
    {
        fs::create_directories(tmp / "deck");
        std::ifstream in(k.deck);
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::string anchor = "cells = \"cover\"\n";
        text.replace(text.find(anchor), anchor.size(),
                     anchor + "cell_parameter = \"v\"\ncell_parameter_run = \"no_such_run\"\n");
        std::ofstream(tmp / "deck" / "deck.toml") << text;
        std::vector<std::string> o = {"params.v=1.3", "mesh.file=\"" + k.mesh.string() + "\""};
        try {
            Simulation s(pm, Deck::load(tmp / "deck" / "deck.toml", o));
            FAIL("accepted");
        } catch (const Error& e) {
            const std::string m = e.what();
            INFO(m);
            CHECK(m.find((tmp / "deck" / "deck.toml").string() + ":") != std::string::npos);
            CHECK(m.find("no_such_run") != std::string::npos);
        }
    }
    fs::remove_all(tmp);
}

TEST_CASE("distribute_by_field: the mean, the proportionality and the refusals", "[cell_parameter]") {
    const std::vector<double> V = {1e-9, 3e-9, 2e-9, 0.5e-9}, D = {0.0, 2.0, 1.0, 4.0};
    const auto x = distribute_by_field(V, D, 1.2, 1.0);
    double vol = 0, sum = 0;
    for (size_t k = 0; k < V.size(); ++k) vol += V[k], sum += V[k] * x[k];
    CHECK(std::abs(sum - 1.2 * vol) <= 1e-15 * vol);
    CHECK(x[0] == 1.0);                                            // D = 0: the base value
    CHECK((x[3] - 1) / (x[1] - 1) == Approx(2.0).epsilon(1e-14));  // ∝ D
    CHECK(distribute_by_field(V, D, 1.0, 1.0) == std::vector<double>(4, 1.0));
    CHECK_THROWS_WITH(distribute_by_field(V, {0, 0, 0, 0}, 1.2, 1.0), Catch::Contains("zero in every cell"));
    CHECK_THROWS_WITH(distribute_by_field(V, {1, NAN, 0, 0}, 1.2, 1.0), Catch::Contains("finite field"));
}

TEST_CASE("rule file: v per cell from a file, bit for bit, on every region that names it; refusals",
          "[cell_parameter]") {
    // The growth driver's way in (tools/grow): a field of 17-digit values, one per mesh cell.
    PluginManager pm;
    pm.load_folder(VFSIM_PLUGIN_DIR);
    const fs::path tmp = fs::temp_directory_path() / ("vfsim_cpf_" + std::to_string(::getpid()));
    fs::create_directories(tmp);
    for (const Case& k : cases()) {
        const Mesh mesh = read_gmsh(k.mesh, 1.0);
        std::vector<double> v(mesh.cells.size());
        for (size_t c = 0; c < v.size(); ++c) v[c] = 1.0 + 0.1 * std::sin(0.37 * static_cast<double>(c)) / 3.0;
        {
            std::ofstream f(tmp / "v.txt");
            f << "# v per cell\n";
            char buf[40];
            for (double x : v) {
                std::snprintf(buf, sizeof buf, "%.17g\n", x);
                f << buf;
            }
        }
        const std::string file = "cell_parameter_file=" + quoted(tmp / "v.txt");
        auto sim = build(pm, k,
                         {"params.v=1.0", "region.0.cell_parameter=\"v\"", "region.0.cell_parameter_rule=\"file\"",
                          "region.0." + file, "region.1.cell_parameter=\"v\"", "region.1.cell_parameter_rule=\"file\"",
                          "region.1." + file, "region.1.cell_parameter_density=\"per_cell\""});
        const std::vector<double>& got = v_field(*sim);
        REQUIRE(got.size() == v.size());
        for (size_t c = 0; c < v.size(); ++c) REQUIRE(got[c] == v[c]);  // exact: both regions
        // Density: the cover the mean's (v = 1: ρ0), the body each cell's ρ0 + (v_c − 1)ρ_v.
        for (int c : sim->system().mesh().cells_of("cover")) REQUIRE(sim->system().density(c) == 1000.0);
        for (int c : sim->system().mesh().cells_of("body"))
            REQUIRE(sim->system().density(c) == Approx(1000.0 + (v[c] - 1.0) * 1000.0).epsilon(1e-14));
        // Refusals: too few values, a bad number (its line), no file named.
        std::ofstream(tmp / "short.txt") << "1.0\n1.0\n";
        std::ofstream(tmp / "bad.txt") << "# x\n1.0\n1.0x\n";
        auto refused = [&](const std::vector<std::string>& set, const std::string& why) {
            std::vector<std::string> o = {"params.v=1.0", "region.0.cell_parameter=\"v\"",
                                          "region.0.cell_parameter_rule=\"file\""};
            o.insert(o.end(), set.begin(), set.end());
            try {
                build(pm, k, o);
                FAIL("accepted: " << why);
            } catch (const Error& e) {
                INFO(e.what());
                CHECK(std::string(e.what()).find(why) != std::string::npos);
            }
        };
        refused({"region.0.cell_parameter_file=" + quoted(tmp / "short.txt")}, "2 values, but the mesh has");
        refused({"region.0.cell_parameter_file=" + quoted(tmp / "bad.txt")}, "bad.txt:3: expected one finite number");
        refused({}, "needs cell_parameter_file");
    }
    fs::remove_all(tmp);
}
