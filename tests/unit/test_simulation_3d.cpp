// A whole 3D run through the deck, the Gmsh reader and the writers: a tetrahedron block in
// uniaxial tension (symmetry planes x = 0, y = 0, z = 0 fixed in their normal component by
// [[dirichlet]] components "x", "y", "z"; a dead traction [0, 0, t] on z = H). The homogeneous
// state is exact for P1, so every cell has P_zz = t and all other P components zero.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../../materials/linear_elastic/linear_elastic.hpp"
#include "../support/tet_mesh.hpp"
#include "drivers/static_solve.hpp"
#include "input/deck.hpp"
#include "plugins/loader.hpp"
#include "run/simulation.hpp"

using namespace vfsim;
namespace fs = std::filesystem;

namespace {

/// MSH 2.2 text of an in-memory mesh: tetrahedra (type 4), triangle facets (type 2), points (15).
std::string msh22(const Mesh& m) {
    std::ostringstream s;
    s.precision(17);
    s << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n" << m.groups.size() << "\n";
    for (const auto& g : m.groups) s << g.dim << " " << g.tag << " \"" << g.name << "\"\n";
    s << "$EndPhysicalNames\n$Nodes\n" << m.nodes.size() << "\n";
    for (size_t n = 0; n < m.nodes.size(); ++n)
        s << n + 1 << " " << m.nodes[n].x() << " " << m.nodes[n].y() << " " << m.nodes[n].z() << "\n";
    s << "$EndNodes\n$Elements\n" << m.cells.size() + m.facets.size() + m.points.size() << "\n";
    long id = 0;
    for (size_t c = 0; c < m.cells.size(); ++c) {
        s << ++id << " 4 2 " << m.cell_tag[c] << " 1";
        for (int k = 0; k < 4; ++k) s << " " << m.cells[c][k] + 1;
        s << "\n";
    }
    for (size_t f = 0; f < m.facets.size(); ++f) {
        s << ++id << " 2 2 " << m.facet_tag[f] << " 1";
        for (int k = 0; k < 3; ++k) s << " " << m.facets[f][k] + 1;
        s << "\n";
    }
    for (size_t p = 0; p < m.points.size(); ++p)
        s << ++id << " 15 2 " << m.point_tag[p] << " 1 " << m.points[p] + 1 << "\n";
    s << "$EndElements\n";
    return s.str();
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

TEST_CASE("a 3D deck runs end to end: uniaxial tension of a tetrahedron block", "[kernel3d][run]") {
    const fs::path dir = fs::temp_directory_path() / ("vfsim_run3d_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const double E = 1e4, nu = 0.3, t = 200.0, H = 0.4;
    {
        std::ofstream(dir / "block.msh") << msh22(testing::structured_box(0.3, 0.2, H, 3, 2, 4, 0.25, 2));
        std::ofstream(dir / "deck.toml")
            << "[mesh]\nfile = \"block.msh\"\n\n"
               "[[region]]\ncells = \"solid\"\n"
               "material = { type = \"linear_elastic\", E = 1e4, nu = 0.3, rho = 1000.0 }\n\n"
               "[[dirichlet]]\nfacets = \"x0\"\ncomponents = \"x\"\n\n"
               "[[dirichlet]]\nfacets = \"y0\"\ncomponents = \"y\"\n\n"
               "[[dirichlet]]\nfacets = \"z0\"\ncomponents = \"z\"\n\n"
               "[[traction]]\nfacets = \"z1\"\nvalue = [0.0, 0.0, 200.0]\n";
    }
    PluginManager pm;
    pm.load_folder(VFSIM_PLUGIN_DIR);
    Deck deck = Deck::load(dir / "deck.toml");
    load_deck_plugins(pm, deck);
    Simulation sim(pm, std::move(deck));
    REQUIRE(sim.system().dim() == 3);
    REQUIRE(sim.run(dir / "out", false) == 0);

    const std::string summary = slurp(dir / "out" / "summary.json");
    CHECK(summary.find("\"status\": \"completed\"") != std::string::npos);
    const std::string vtu = slurp(dir / "out" / "fields" / "step_000000.vtu");
    const int cells = sim.system().mesh().num_cells();
    CHECK(vtu.find("NumberOfCells=\"" + std::to_string(cells) + "\"") != std::string::npos);
    CHECK(vtu.find("Name=\"types\" format=\"ascii\">\n          10 10") != std::string::npos);

    // The static state the run wrote is not kept by Simulation: solve the same system again.
    System& sys = sim.system();
    Vector u;
    SparseMatrix J = sys.pattern();
    KluSolver solver;
    NewtonSettings ns;
    ns.abs_tol = 1e-10;
    REQUIRE(solve_static(sys, u, 1, J, solver, ns).converged);
    laws::LinearElastic law(E, nu, 1000.0);
    double worst = 0;
    for (int c = 0; c < cells; ++c) {
        const Mat3 F = sys.deformation_gradient(c, u);
        Mat3 S;
        REQUIRE(law.stress({F, 1.0}, S, nullptr) == Status::ok);
        Mat3 P = F * S;
        P(2, 2) -= t;
        worst = std::max(worst, P.cwiseAbs().maxCoeff() / t);
    }
    INFO("max |P - t e_z e_z| / t = " << worst);
    CHECK(worst < 1e-9);
    // And the top moved up by about t H / E (small strain: 2 %).
    const int top = sys.mesh().nodes_of("z1", 2).front();
    CHECK(u[sys.dofs().dof(top, 2)] == Approx(t * H / E).epsilon(0.03));
    fs::remove_all(dir);
}

TEST_CASE("[[dirichlet]] without components fixes every component of a 3D mesh", "[kernel3d][dirichlet]") {
    const fs::path dir = fs::temp_directory_path() / ("vfsim_dir3d_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "block.msh") << msh22(testing::structured_box(0.3, 0.2, 0.4, 2, 2, 2));
    std::ofstream(dir / "deck.toml") << "[mesh]\nfile = \"block.msh\"\n\n"
                                        "[[region]]\ncells = \"solid\"\n"
                                        "material = { type = \"linear_elastic\", E = 1e4, nu = 0.3, rho = 1000.0 }\n\n"
                                        "[[dirichlet]]\nfacets = \"z0\"\n\n"
                                        "[[dirichlet]]\nfacets = \"z1\"\ncomponents = \"xy\"\n";
    PluginManager pm;
    pm.load_folder(VFSIM_PLUGIN_DIR);
    Deck deck = Deck::load(dir / "deck.toml");
    load_deck_plugins(pm, deck);
    Simulation sim(pm, std::move(deck));
    const System& sys = sim.system();
    const std::vector<char>& fixed = sys.constrained();
    const std::vector<int> bottom = sys.mesh().nodes_of("z0", 2), top = sys.mesh().nodes_of("z1", 2);
    REQUIRE(!bottom.empty());
    for (int n : bottom)
        for (int i = 0; i < 3; ++i) CHECK(fixed[sys.dofs().dof(n, i)]);
    for (int n : top) {
        CHECK(fixed[sys.dofs().dof(n, 0)]);
        CHECK(fixed[sys.dofs().dof(n, 1)]);
        CHECK_FALSE(fixed[sys.dofs().dof(n, 2)]);  // an explicit "xy" still leaves z free
    }
    fs::remove_all(dir);
}
