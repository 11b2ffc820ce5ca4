// NewtonRecord::at_last_assembly (solve/newton): true when the residual test stops the solve at
// the iterate just assembled, false when the stagnation stop ends it after an update that was not
// assembled again. The time loop relies on it to let the step view reuse that assembly's
// kinematics (System::keep_kinematics), so a wrong `true` would show stale F and ε̇.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <Eigen/SparseCore>

#include "solve/newton.hpp"

using namespace vfsim;
using Sparse = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

namespace {

/// R(x) = x + x³/3 − b componentwise (n = 200: too many components for all of R to round to
/// exactly 0 at once), the exact Jacobian; x_assembled records the iterate of the last evaluation.
NewtonRecord solve(double abs_tol, double rel_tol, bool reuse, Eigen::VectorXd& x, Eigen::VectorXd& x_assembled) {
    const int n = 200;
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) b[i] = 1.5 + std::sin(1.3 * i);
    NewtonAssemble assemble = [&](const Eigen::VectorXd& xi, Eigen::VectorXd& R, Sparse* J) {
        x_assembled = xi;
        R = xi + xi.array().cube().matrix() / 3.0 - b;
        if (J) {
            std::vector<Eigen::Triplet<double>> t;
            for (int i = 0; i < n; ++i) t.emplace_back(i, i, 1.0 + xi[i] * xi[i]);
            J->setFromTriplets(t.begin(), t.end());
            J->makeCompressed();
        }
        return std::string();
    };
    Sparse J(n, n);
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < n; ++i) t.emplace_back(i, i, 1.0);
    J.setFromTriplets(t.begin(), t.end());
    KluSolver solver;
    NewtonSettings s;
    s.abs_tol = abs_tol, s.rel_tol = rel_tol, s.reuse_jacobian = reuse;
    s.max_iterations = 100, s.divergence_window = 100;
    NewtonCache cache;
    x = Eigen::VectorXd::Zero(n);
    return newton_solve(assemble, x, J, solver, s, &cache);
}

}  // namespace

TEST_CASE("NewtonRecord: at_last_assembly after the residual test, not after the stagnation stop") {
    for (bool reuse : {false, true}) {
        INFO("reuse " << reuse);
        Eigen::VectorXd x, x_assembled;
        // A reachable tolerance: the test passes at an assembled iterate.
        NewtonRecord r = solve(1e-10, 1e-14, reuse, x, x_assembled);
        REQUIRE(r.converged);
        CHECK(r.at_last_assembly);
        CHECK((x.array() == x_assembled.array()).all());
        // Tolerances below the round-off of R: only the stagnation stop can end the solve, after
        // an update of x that the solve does not assemble again.
        r = solve(1e-300, 1e-300, reuse, x, x_assembled);
        REQUIRE(r.converged);
        CHECK_FALSE(r.at_last_assembly);
        CHECK_FALSE((x.array() == x_assembled.array()).all());  // what the flag says
    }
}
