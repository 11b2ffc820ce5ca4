#include "solve/newton.hpp"

#include <cmath>

namespace vfsim {

NewtonRecord newton_solve(const NewtonAssemble& assemble, Eigen::VectorXd& x,
                          Eigen::SparseMatrix<double, Eigen::ColMajor, int>& J, KluSolver& solver,
                          const NewtonSettings& s) {
    NewtonRecord rec;
    Eigen::VectorXd R(x.size());
    for (int k = 0;; ++k) {
        std::string err = assemble(x, R, &J);
        if (!err.empty()) {
            rec.failure = err;
            return rec;
        }
        const double norm = R.norm();
        rec.residuals.push_back(norm);
        if (!std::isfinite(norm)) {
            rec.failure = "the residual norm is not finite";
            return rec;
        }
        if (norm <= s.abs_tol || norm <= s.rel_tol * rec.residuals.front()) {
            rec.converged = true;
            return rec;
        }
        if (k >= s.max_iterations) {
            rec.failure = "no convergence in " + std::to_string(s.max_iterations) + " iterations";
            return rec;
        }
        if (k >= s.divergence_window && rec.residuals[k - s.divergence_window] < norm) {
            rec.failure = "diverging (the residual grew over the last " + std::to_string(s.divergence_window) +
                          " iterations)";
            return rec;
        }
        if (!solver.factor(J)) {
            rec.failure = "the Jacobian is singular";
            return rec;
        }
        solver.solve(R);
        x -= R;
        rec.iterations = k + 1;
    }
}

}  // namespace vfsim
