#include "solve/newton.hpp"

#include <chrono>
#include <cmath>
#include <limits>

namespace vfsim {

NewtonRecord newton_solve(const NewtonAssemble& assemble, Eigen::VectorXd& x,
                          Eigen::SparseMatrix<double, Eigen::ColMajor, int>& J, KluSolver& solver,
                          const NewtonSettings& s, NewtonCache* cache) {
    NewtonRecord rec;
    NewtonCache local;
    const bool reuse = s.reuse_jacobian && cache;
    NewtonCache& c = cache ? *cache : local;
    Eigen::VectorXd& R = c.residual;
    Eigen::VectorXd& x_prev = c.previous;
    R.resize(x.size());
    bool last_step_stale = false;  // the last update used a reused (not fresh) Jacobian
    using clock = std::chrono::steady_clock;
    auto seconds_since = [](clock::time_point t0) { return std::chrono::duration<double>(clock::now() - t0).count(); };
    for (int k = 0;; ++k) {
        const bool fresh = !reuse || c.refresh || !c.factorised;
        auto t0 = clock::now();
        std::string err = assemble(x, R, fresh ? &J : nullptr);
        c.assembly_s += seconds_since(t0);
        const double norm = err.empty() ? R.norm() : INFINITY;
        // A reused Jacobian whose update did not contract enough (or led to an inadmissible
        // state) is undone: back to the previous iterate, with a fresh Jacobian there.
        if (last_step_stale && !(norm <= s.refresh_ratio * rec.residuals.back())) {
            x = x_prev;
            c.refresh = true;
            last_step_stale = false;
            --k;
            continue;
        }
        if (!err.empty()) {
            rec.failure = err;
            return rec;
        }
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
            rec.failure =
                "diverging (the residual grew over the last " + std::to_string(s.divergence_window) + " iterations)";
            return rec;
        }
        if (fresh) {
            t0 = clock::now();
            c.factorised = solver.factor(J);
            c.factor_s += seconds_since(t0);
            ++c.factorisations;
            c.refresh = false;
            if (!c.factorised) {
                rec.failure = "the Jacobian is singular";
                return rec;
            }
        }
        if (reuse) x_prev = x;
        t0 = clock::now();
        solver.solve(R);
        c.solve_s += seconds_since(t0);
        x -= R;
        last_step_stale = !fresh;
        rec.iterations += 1;
        // Stagnation: an update at the round-off of x cannot lower ‖R‖ any further. With the
        // Newmark predictor ‖R₀‖ can be tiny, so rel_tol·‖R₀‖ (or a user's abs_tol) may lie
        // below the floating-point floor of the residual; without this the solve would end
        // in "no convergence" at a solution that is as exact as doubles allow.
        if (R.lpNorm<Eigen::Infinity>() <= 8 * std::numeric_limits<double>::epsilon() * x.lpNorm<Eigen::Infinity>()) {
            rec.converged = true;
            return rec;
        }
    }
}

}  // namespace vfsim
