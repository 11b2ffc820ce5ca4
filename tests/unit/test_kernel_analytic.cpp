// Kernel tests against analytic answers: constant-strain patch test, pure bending of a
// plane-strain beam with O(h²) convergence, Newmark energy and period on an undamped
// oscillator, and quadratic convergence of Newton.
#include <catch2/catch.hpp>
#include <cmath>

#include "../../materials/linear_elastic/linear_elastic.hpp"
#include "../support/structured_mesh.hpp"
#include "drivers/newmark.hpp"
#include "drivers/static_solve.hpp"
#include "fem/system.hpp"

using namespace vfsim;

namespace {

std::unique_ptr<System> make_system(Mesh mesh, double E, double nu, double rho = 1000.0) {
    auto sys = std::make_unique<System>(std::move(mesh));
    Region r;
    r.name = "solid";
    r.cells = sys->mesh().cells_of("solid");
    r.material = std::make_shared<laws::LinearElastic>(E, nu, rho);
    r.density = rho;
    sys->add_region(std::move(r));
    return sys;
}

/// Dead traction on the line group "right", given per node by traction(X).
template <class Fn>
void load_right_face(System& sys, Fn traction) {
    TractionTerm t;
    t.name = "right";
    t.facets = sys.facet_group("right");
    t.nodal_traction.assign(sys.mesh().nodes.size(), Vec3::Zero());
    for (int n : sys.mesh().nodes_of("right", 1)) t.nodal_traction[n] = traction(sys.mesh().nodes[n]);
    sys.add_traction(std::move(t));
}

}  // namespace

TEST_CASE("constant-strain patch test on a distorted mesh is exact to round-off", "[kernel][patch]") {
    // Unit square, u_x = 0 on the left, u_y = 0 on the bottom, dead traction t_x on the right.
    // The exact solution is a homogeneous deformation (P1 represents it exactly) with
    // P_xx = t_x and all other P components zero, for any hyperelastic law.
    const double E = 1e4, nu = 0.3, tx = 500.0;  // 5 % strain: geometrically nonlinear
    auto sys = make_system(testing::structured_rectangle(1.0, 1.0, 5, 4, 0.0, 0.3), E, nu);
    sys->constrain(sys->mesh().nodes_of("left", 1), {true, false});
    sys->constrain(sys->mesh().nodes_of("bottom", 1), {false, true});
    load_right_face(*sys, [&](const Vec3&) { return Vec3(tx, 0.0, 0.0); });
    sys->finalize();

    Vector u;
    SparseMatrix J = sys->pattern();
    KluSolver solver;
    NewtonSettings ns;
    ns.abs_tol = 1e-10;
    StaticResult res = solve_static(*sys, u, 2, J, solver, ns);
    REQUIRE(res.converged);

    const Mat3 F0 = sys->deformation_gradient(0, u);
    laws::LinearElastic law(E, nu, 1000.0);
    for (int c = 0; c < sys->mesh().num_cells(); ++c) {
        const Mat3 F = sys->deformation_gradient(c, u);
        CHECK((F - F0).norm() < 1e-12);
        Mat3 S;
        REQUIRE(law.stress({F, 1.0}, S, nullptr) == Status::ok);
        const Mat3 P = F * S;
        CHECK(std::abs(P(0, 0) - tx) < 1e-9 * tx);
        CHECK(std::abs(P(0, 1)) < 1e-9 * tx);
        CHECK(std::abs(P(1, 0)) < 1e-9 * tx);
        CHECK(std::abs(P(1, 1)) < 1e-9 * tx);
    }
    CHECK(F0(0, 0) > 1.04);  // a real, finite stretch
}

TEST_CASE("pure bending of a plane-strain beam converges to the closed form at O(h^2)", "[kernel][bending]") {
    // Beam [0, L] × [−H/2, H/2], bending moment M (per unit depth) through the linear traction
    // t_x = −M y / I on x = L; symmetry u_x = 0 on x = 0, u_y = 0 at (0, 0). The elasticity
    // solution gives the deflection u_y(L, 0) = M L² / (2 E' I), E' = E/(1−ν²) (plane strain),
    // I = H³/12. M is small (strains ~1e-6) so geometric nonlinearity is far below the discretisation error.
    const double L = 4.0, H = 1.0, E = 1e5, nu = 0.3, M = 1e-2;
    const double I = H * H * H / 12.0, Ep = E / (1 - nu * nu);
    const double exact = M * L * L / (2 * Ep * I);
    std::vector<double> err;
    for (int level = 0; level < 4; ++level) {
        const int ny = 2 << level, nx = 4 * ny;
        auto sys = make_system(testing::structured_rectangle(L, H, nx, ny, -H / 2), E, nu);
        sys->constrain(sys->mesh().nodes_of("left", 1), {true, false});
        sys->constrain(sys->mesh().nodes_of("origin", 0), {false, true});
        load_right_face(*sys, [&](const Vec3& X) { return Vec3(-M * X.y() / I, 0.0, 0.0); });
        sys->finalize();
        Vector u;
        SparseMatrix J = sys->pattern();
        KluSolver solver;
        NewtonSettings ns;
        // Relative criterion only. With strains ~1e-6, F = I + H in double precision holds H to
        // ~1e-10 relative, so the residual floor is ~1e-9 ‖R₀‖.
        ns.abs_tol = 1e-30;
        ns.rel_tol = 1e-8;
        StaticResult res = solve_static(*sys, u, 1, J, solver, ns);
        INFO("Newton: " << res.levels.back().failure << ", residuals " << res.levels.back().residuals.size()
                        << " history " << [&] {
                               std::string h;
                               for (double x : res.levels.back().residuals)
                                   h += Catch::StringMaker<double>::convert(x) + " ";
                               return h;
                           }());
        REQUIRE(res.converged);
        const int tip = sys->mesh().nodes_of("tip", 0).front();
        const double uy = u[sys->dofs().dof(tip, 1)];
        err.push_back(std::abs(uy - exact) / exact);
        INFO("ny = " << ny << ": u_y(L,0) = " << uy << ", exact " << exact << ", rel. error " << err.back());
        CHECK(uy > 0);
    }
    // Error falls by ≈ 4 per halving of h (second order; the coarsest pair is pre-asymptotic,
    // ratio 2.9) and is small on the finest mesh.
    for (size_t k = 2; k < err.size(); ++k) {
        INFO("level " << k << ": error ratio " << err[k - 1] / err[k]);
        CHECK(err[k - 1] / err[k] > 3.5);
        CHECK(err[k - 1] / err[k] < 4.5);
    }
    CHECK(err.back() < 0.02);
}

TEST_CASE("Newmark average acceleration conserves the energy of an undamped oscillator", "[kernel][newmark]") {
    // m ü + k u = 0, u(0) = 1, u̇(0) = 0: energy ½mu̇² + ½ku² is conserved to round-off and the
    // period is 2π√(m/k) up to the rule's period elongation ≈ (ωΔt)²/12.
    const double m = 2.0, k = 50.0, omega = std::sqrt(k / m), T = 2 * M_PI / omega;
    const double dt = T / 100;
    SparseMatrix J(1, 1);
    J.insert(0, 0) = 0.0;
    J.makeCompressed();
    KluSolver solver;
    NewtonSettings ns;
    ns.abs_tol = 1e-13;
    DynamicAssemble asm1 = [&](const Vector& u, const Vector&, const Vector& a, double, double c_a, Vector& R,
                               SparseMatrix* Jp) {
        R.resize(1);
        R[0] = m * a[0] + k * u[0];
        if (Jp) Jp->valuePtr()[0] = c_a * m + k;
        return std::string();
    };
    DynamicState s;
    s.u = Vector::Constant(1, 1.0);
    s.v = Vector::Zero(1);
    s.a = Vector::Constant(1, -k / m);
    Newmark nm(0.5, 0.25);
    const double E0 = 0.5 * k;
    double max_drift = 0;
    std::vector<double> crossings;  // upward zero crossings, linearly interpolated
    double u_prev = s.u[0], t_prev = 0;
    for (int n = 0; n < 2000; ++n) {
        REQUIRE(nm.step(asm1, s, dt, J, solver, ns).converged);
        const double E = 0.5 * m * s.v[0] * s.v[0] + 0.5 * k * s.u[0] * s.u[0];
        max_drift = std::max(max_drift, std::abs(E - E0) / E0);
        if (u_prev < 0 && s.u[0] >= 0) crossings.push_back(t_prev + dt * (-u_prev) / (s.u[0] - u_prev));
        u_prev = s.u[0], t_prev = s.t;
    }
    CHECK(max_drift < 1e-12);
    REQUIRE(crossings.size() > 10);
    const double T_num = (crossings.back() - crossings.front()) / (crossings.size() - 1);
    INFO("period " << T_num << " vs analytic " << T);
    CHECK(std::abs(T_num - T) / T < 1e-3);
    // and the rule's own period elongation, 2π/ω̃ with ω̃Δt = 2 atan(ωΔt/2), to 1e-6
    const double T_rule = 2 * M_PI * dt / (2 * std::atan(omega * dt / 2));
    CHECK(std::abs(T_num - T_rule) / T_rule < 1e-5);
}

TEST_CASE("Newton converges quadratically on a nonlinear system", "[kernel][newton]") {
    // R(x) = (x₀² + x₁² − 4, eˣ⁰ + x₁ − 1): a root near (−1.82, 0.84).
    SparseMatrix J(2, 2);
    std::vector<Eigen::Triplet<double, int>> t = {{0, 0, 0.0}, {0, 1, 0.0}, {1, 0, 0.0}, {1, 1, 0.0}};
    J.setFromTriplets(t.begin(), t.end());
    J.makeCompressed();
    NewtonAssemble f = [](const Vector& x, Vector& R, SparseMatrix* Jp) {
        R.resize(2);
        R << x[0] * x[0] + x[1] * x[1] - 4, std::exp(x[0]) + x[1] - 1;
        if (Jp) {
            Jp->coeffRef(0, 0) = 2 * x[0], Jp->coeffRef(0, 1) = 2 * x[1];
            Jp->coeffRef(1, 0) = std::exp(x[0]), Jp->coeffRef(1, 1) = 1;
        }
        return std::string();
    };
    KluSolver solver;
    NewtonSettings ns;
    ns.abs_tol = 1e-14;
    ns.rel_tol = 0;
    Vector x(2);
    x << -1.0, 1.0;
    NewtonRecord rec = newton_solve(f, x, J, solver, ns);
    REQUIRE(rec.converged);
    const auto& r = rec.residuals;
    REQUIRE(r.size() >= 4);
    // r_{k+1} ≤ C r_k² in the asymptotic range, with a modest constant
    for (size_t k = 1; k + 1 < r.size(); ++k)
        if (r[k] < 1e-2 && r[k + 1] > 1e-13) {
            INFO("k = " << k << ": r_k = " << r[k] << ", r_k+1 = " << r[k + 1]);
            CHECK(r[k + 1] / (r[k] * r[k]) < 10.0);
        }
    CHECK(std::abs(x[0] * x[0] + x[1] * x[1] - 4) < 1e-13);

    SECTION("modified Newton (reused Jacobian) converges to the same root") {
        Vector y(2);
        y << -1.0, 1.0;
        NewtonSettings reuse = ns;
        reuse.reuse_jacobian = true;
        reuse.refresh_ratio = 0.5;
        NewtonCache cache;
        NewtonRecord rr = newton_solve(f, y, J, solver, reuse, &cache);
        REQUIRE(rr.converged);
        CHECK((y - x).norm() < 1e-12);
        // fewer factorisations than iterations: the Jacobian really was reused
        CHECK(cache.factorisations < rr.iterations);
        // a second solve from a nearby start reuses the last factorisation first
        const long before = cache.factorisations;
        y << y[0] + 1e-3, y[1];
        REQUIRE(newton_solve(f, y, J, solver, reuse, &cache).converged);
        CHECK(cache.factorisations - before <= 1);
    }

    SECTION("a modified-Newton failure falls back to plain Newton, which converges") {
        // A stale factorisation of 3 J(x*) contracts the error only by 2/3 per iteration: with
        // refresh_ratio 0.9 every such step is accepted, so modified Newton needs ~60
        // iterations, more than max_iterations = 8; plain Newton from the same guess needs ~4.
        const Vector x_star = x;
        Vector y(2);
        y << x_star[0] + 0.05, x_star[1] - 0.05;
        NewtonSettings reuse = ns;
        reuse.reuse_jacobian = true;
        reuse.refresh_ratio = 0.9;
        reuse.max_iterations = 8;
        NewtonRecord plain_only = newton_solve(f, y, J, solver, [&] {
            NewtonSettings e = reuse;
            e.reuse_jacobian = false;
            return e;
        }());
        REQUIRE(plain_only.converged);
        REQUIRE(plain_only.iterations <= reuse.max_iterations);
        y << x_star[0] + 0.05, x_star[1] - 0.05;
        NewtonCache cache;
        Vector R0(2);
        f(x_star, R0, &J);
        J *= 3.0;
        REQUIRE(solver.factor(J));
        cache.factorised = true, cache.refresh = false;  // the state a previous solve leaves
        NewtonRecord rr = newton_solve(f, y, J, solver, reuse, &cache);
        INFO("failure: " << rr.failure);
        REQUIRE(rr.converged);
        CHECK(rr.fell_back);
        CHECK(cache.fallbacks == 1);
        CHECK((y - x_star).norm() < 1e-12);
        CHECK(rr.iterations > plain_only.iterations);  // the failed modified-Newton attempt counts
        CHECK(cache.refresh);                          // the next solve starts with a fresh factorisation

        SECTION("without the fallback condition (a good factorisation) nothing falls back") {
            y << y[0] + 1e-3, y[1];
            NewtonRecord again = newton_solve(f, y, J, solver, reuse, &cache);
            REQUIRE(again.converged);
            CHECK_FALSE(again.fell_back);
            CHECK(cache.fallbacks == 1);
        }
    }

    SECTION("an iteration limit and a divergence are failures with a reason") {
        Vector y(2);
        y << -1.0, 1.0;
        NewtonSettings one;
        one.max_iterations = 1;
        one.abs_tol = 1e-14;
        one.rel_tol = 0;
        NewtonRecord fail = newton_solve(f, y, J, solver, one);
        CHECK_FALSE(fail.converged);
        CHECK_THAT(fail.failure, Catch::Contains("no convergence in 1 iterations"));
        NewtonAssemble grow = [](const Vector& x2, Vector& R, SparseMatrix* Jp) {
            R = x2 * 10.0;  // the Jacobian below pushes the wrong way
            if (Jp)
                Jp->coeffRef(0, 0) = -0.1, Jp->coeffRef(1, 1) = -0.1, Jp->coeffRef(0, 1) = 0, Jp->coeffRef(1, 0) = 0;
            return std::string();
        };
        Vector z(2);
        z << 1.0, 1.0;
        NewtonRecord div = newton_solve(grow, z, J, solver, NewtonSettings{});
        CHECK_FALSE(div.converged);
        CHECK_THAT(div.failure, Catch::Contains("diverging"));
    }
}
