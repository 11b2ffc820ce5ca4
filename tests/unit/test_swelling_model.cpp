// Kernel + swelling law together: the zero residual of the unswollen reference state, the
// free swelling of a plane-strain block (checked against an independent scalar solve), and
// the global Jacobian of the M5 model in a swollen, pressure-loaded, contacting state
// against central differences.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "../../materials/swelling_svk/swelling_svk.hpp"
#include "../support/fd_jacobian.hpp"
#include "../support/structured_mesh.hpp"
#include "drivers/static_solve.hpp"
#include "fem/system.hpp"
#include "input/deck.hpp"
#include "plugins/loader.hpp"
#include "run/simulation.hpp"

using namespace vfsim;

namespace {

std::unique_ptr<System> swelling_block(double v, double m_slope) {
    auto sys = std::make_unique<System>(testing::structured_rectangle(2e-3, 1e-3, 8, 4, 0.0, 0.25));
    laws::SwellingSVKParameters p;
    p.E = 2.5e3, p.nu = 0.4, p.v = v, p.m_slope = m_slope;
    Region r;
    r.name = "solid";
    r.cells = sys->mesh().cells_of("solid");
    r.material = std::make_shared<laws::SwellingSVK>(p);
    r.density = 1000;
    sys->add_region(std::move(r));
    // Symmetry planes only: the block is otherwise free to swell in the plane.
    sys->constrain(sys->mesh().nodes_of("left", 1), {true, false});
    sys->constrain(sys->mesh().nodes_of("bottom", 1), {false, true});
    sys->finalize();
    return sys;
}

}  // namespace

TEST_CASE("unswollen reference state has zero residual", "[model][swelling]") {
    auto sys = swelling_block(1.0, -0.8);
    Vector u = Vector::Zero(sys->num_dofs()), R;
    AssemblyRequest q;
    q.u = &u;
    REQUIRE(sys->assemble(q, R, nullptr).ok());
    CHECK(R.norm() == 0.0);
}

TEST_CASE("a laterally free plane-strain block swells to S_xx = S_yy = 0", "[model][swelling]") {
    const double v = 1.3, m = -0.8, nu = 0.4;
    auto sys = swelling_block(v, m);
    Vector u;
    SparseMatrix J = sys->pattern();
    KluSolver solver;
    NewtonSettings ns;
    ns.abs_tol = 1e-14;
    REQUIRE(solve_static(*sys, u, 10, J, solver, ns).converged);

    // Independent answer: with F = diag(λ, λ, 1), Ē_xx = ½(v^{-2/3} λ² − 1), Ē_zz = ½(v^{-2/3} − 1),
    // and S_xx ∝ λ_L (2Ē_xx + Ē_zz) + 2μ Ē_xx = 0 is linear in λ²: solve it in closed form.
    const double lam = nu / ((1 + nu) * (1 - 2 * nu)), mu = 1 / (2 * (1 + nu));  // E = 1: the ratio is all that matters
    const double w = std::pow(v, -2.0 / 3.0);
    // (2λ_L + 2μ) ½(w s − 1) + λ_L ½(w − 1) = 0 with s = λ²
    const double s = (1 + (-lam * (w - 1)) / (2 * lam + 2 * mu)) / w;
    const double stretch = std::sqrt(s);
    INFO("in-plane stretch " << stretch);
    CHECK(stretch > 1.0);
    for (int c = 0; c < sys->mesh().num_cells(); ++c) {
        const Mat3 F = sys->deformation_gradient(c, u);
        CHECK(F(0, 0) == Approx(stretch).epsilon(1e-10));
        CHECK(F(1, 1) == Approx(stretch).epsilon(1e-10));
        CHECK(std::abs(F(0, 1)) < 1e-10);
        CHECK(std::abs(F(1, 0)) < 1e-10);
    }
}

TEST_CASE("global Jacobian of the M5 model matches finite differences", "[model][jacobian]") {
    // The shipped plugins and deck, in a swollen (static), pressure-loaded and contacting state
    // with non-zero velocity and acceleration.
    PluginManager pm;
    pm.load_folder(VFSIM_PLUGIN_DIR);
    Deck deck = Deck::load(std::string(VFSIM_SOURCE_DIR) + "/inputs/decks/m5_swelling.toml",
                           {"mesh.file=\"../m5/m5_ga3_cl1.00.msh\""});
    load_deck_plugins(pm, deck);
    Simulation sim(pm, std::move(deck));
    System& sys = sim.system();
    const int nd = sys.num_dofs();
    Vector u;
    SparseMatrix J = sys.pattern();
    KluSolver solver;
    REQUIRE(solve_static(sys, u, 30, J, solver, NewtonSettings{}).converged);

    // Contact plane below the highest swollen node; Bernoulli-like suction/pressure on the surface.
    double y_max = 0;
    for (int n = 0; n < static_cast<int>(sys.mesh().nodes.size()); ++n)
        y_max = std::max(y_max, sys.mesh().nodes[n].y() + u[sys.dofs().dof(n, 1)]);
    sys.contacts().front().plane = y_max - 5e-6;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> d(-1, 1);
    for (double& p : sys.pressures().front().nodal_pressure) p = 0;
    for (int n : sys.mesh().nodes_of("pressure", 1)) sys.pressures().front().nodal_pressure[n] = 150 + 150 * d(rng);
    Vector v(nd), a(nd);
    for (int i = 0; i < nd; ++i) v[i] = 1e-2 * d(rng), a[i] = 10 * d(rng);
    const double c_v = 2 / 1.25e-5, c_a = 4 / (1.25e-5 * 1.25e-5);
    auto residual = [&](const Vector& uu, Vector& R, SparseMatrix* Jp) {
        Vector vv = v + c_v * (uu - u), aa = a + c_a * (uu - u);
        AssemblyRequest q;
        q.u = &uu, q.v = &vv, q.a = &aa, q.c_v = c_v, q.c_a = c_a;
        REQUIRE(sys.assemble(q, R, Jp).ok());
    };
    Vector R0;
    residual(u, R0, &J);
    int penetrating = 0;
    for (double p : sys.contacts().front().nodal_pressure) penetrating += p > 0;
    REQUIRE(penetrating > 0);

    // The whole tangent, each column by central differences with h = 1e-9 m.
    const Eigen::MatrixXd Jd = Eigen::MatrixXd(J);
    const Eigen::MatrixXd Jfd = testing::fd_jacobian([&](const Vector& x, Vector& R) { residual(x, R, nullptr); }, u,
                                                     1e-9, Jd, sys.constrained());
    // The inertia term dominates the norm; check the stiffness part K = J − c_a M − c_v C too.
    const double rel = (Jd - Jfd).norm() / Jd.norm();
    INFO("penetrating nodes " << penetrating << ", relative Frobenius error " << rel);
    CHECK(rel < 1e-6);
    Eigen::MatrixXd M = Eigen::MatrixXd(sys.mass());
    for (int i = 0; i < nd; ++i)
        if (sys.constrained()[i]) M.row(i).setZero();
    const Eigen::MatrixXd K = Jd - c_a * M, Kfd = Jfd - c_a * M;
    const double rel_k = (K - Kfd).norm() / K.norm();
    INFO("without inertia: relative Frobenius error " << rel_k);
    CHECK(rel_k < 1e-6);
}
