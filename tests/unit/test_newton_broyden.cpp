// Broyden secant updates of the reused factorisation (solve/newton, NewtonSettings::broyden):
// on a linear problem with a deliberately wrong Jacobian the secant steps converge where modified
// Newton only contracts linearly, in far fewer solves; on a nonlinear problem with the exact
// tangent as J₀ they reach the same solution as exact Newton (to the tolerance) with fewer
// solves than modified Newton; and without `broyden` the reuse mode is untouched.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <Eigen/SparseCore>

#include "solve/newton.hpp"

using namespace vfsim;
using Sparse = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

namespace {

/// Tridiagonal, non-symmetric, diagonally dominant A (n × n).
Sparse tridiagonal(int n) {
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < n; ++i) {
        t.emplace_back(i, i, 4.0 + 0.1 * i);
        if (i + 1 < n) t.emplace_back(i, i + 1, -1.0);
        if (i > 0) t.emplace_back(i, i - 1, -1.5);
    }
    Sparse A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    A.makeCompressed();
    return A;
}

struct Outcome {
    NewtonRecord rec;
    Eigen::VectorXd x;
    long factorisations = 0;
};

/// R(x) = A x + c x³ − b (componentwise cube); J = A + 3c diag(x²) scaled by `jacobian_scale`
/// on the diagonal (1 = exact).
Outcome solve(bool reuse, bool broyden, double c, double jacobian_scale, double refresh_ratio) {
    const int n = 30;
    const Sparse A = tridiagonal(n);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) b[i] = std::sin(0.3 * i) + 0.5;
    NewtonAssemble assemble = [&](const Eigen::VectorXd& x, Eigen::VectorXd& R, Sparse* J) {
        R = A * x + c * x.array().cube().matrix() - b;
        if (J) {
            *J = A;
            for (int i = 0; i < n; ++i) J->coeffRef(i, i) = jacobian_scale * (A.coeff(i, i) + 3 * c * x[i] * x[i]);
        }
        return std::string();
    };
    Sparse J = A;
    KluSolver solver;
    NewtonSettings s;
    s.reuse_jacobian = reuse;
    s.broyden = broyden;
    s.refresh_ratio = refresh_ratio;
    s.abs_tol = 1e-12;
    s.rel_tol = 1e-12;
    s.max_iterations = 200;
    s.divergence_window = 200;
    NewtonCache cache;
    Outcome o;
    o.x = Eigen::VectorXd::Zero(n);
    o.rec = newton_solve(assemble, o.x, J, solver, s, &cache);
    o.factorisations = cache.factorisations;
    REQUIRE(cache.fallbacks == 0);
    return o;
}

}  // namespace

TEST_CASE("Broyden: a linear problem with a 30 % wrong Jacobian converges in far fewer solves") {
    // Modified Newton contracts by ‖I − J₀⁻¹A‖ ≈ 0.3 per solve; no refresh can help (every
    // refresh gives the same wrong J₀), so the refresh ratio is set to never refresh.
    const Outcome plain = solve(true, false, 0.0, 1.3, 0.999);
    const Outcome secant = solve(true, true, 0.0, 1.3, 0.999);
    REQUIRE(plain.rec.converged);
    REQUIRE(secant.rec.converged);
    CHECK(secant.rec.iterations <= plain.rec.iterations / 2);  // measured: 15 against 30
    CHECK(secant.factorisations <= 2);                         // the memory bound (8 steps) refreshes once
    CHECK((secant.x - plain.x).norm() <= 1e-10 * plain.x.norm());
}

TEST_CASE("Broyden: a nonlinear problem reaches exact Newton's solution with fewer solves than modified Newton") {
    const Outcome exact = solve(false, false, 0.5, 1.0, 0.03);
    const Outcome plain = solve(true, false, 0.5, 1.0, 0.5);
    const Outcome secant = solve(true, true, 0.5, 1.0, 0.5);
    REQUIRE(exact.rec.converged);
    REQUIRE(plain.rec.converged);
    REQUIRE(secant.rec.converged);
    CHECK((secant.x - exact.x).norm() <= 1e-10 * exact.x.norm());
    CHECK(secant.rec.iterations < plain.rec.iterations);  // measured: 11 against 21
    CHECK(secant.factorisations <= 2);
}

TEST_CASE("Broyden is reuse-only: with an exact Jacobian every iteration the flag changes nothing") {
    const Outcome a = solve(false, false, 0.5, 1.0, 0.03);
    const Outcome b = solve(false, true, 0.5, 1.0, 0.03);
    CHECK(a.rec.iterations == b.rec.iterations);
    CHECK(a.rec.residuals == b.rec.residuals);
    CHECK((a.x - b.x).norm() == 0.0);
}
