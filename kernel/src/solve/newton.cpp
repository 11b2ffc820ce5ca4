#include "solve/newton.hpp"

#include <chrono>
#include <cmath>
#include <limits>

namespace vfsim {

namespace {

NewtonRecord iterate(const NewtonAssemble& assemble, Eigen::VectorXd& x,
                     Eigen::SparseMatrix<double, Eigen::ColMajor, int>& J, KluSolver& solver, const NewtonSettings& s,
                     NewtonCache* cache) {
    NewtonRecord rec;
    NewtonCache local;
    const bool reuse = s.reuse_jacobian && cache;
    NewtonCache& c = cache ? *cache : local;
    Eigen::VectorXd& R = c.residual;
    Eigen::VectorXd& x_prev = c.previous;
    R.resize(x.size());
    bool last_step_stale = false;  // the last update used a reused (not fresh) Jacobian
    bool revisit = false;          // back at an iterate whose residual is recorded already
    using clock = std::chrono::steady_clock;
    auto seconds_since = [](clock::time_point t0) { return std::chrono::duration<double>(clock::now() - t0).count(); };
    for (;;) {
        const bool fresh = !reuse || c.refresh || !c.factorised;
        auto t0 = clock::now();
        std::string err = assemble(x, R, fresh ? &J : nullptr);
        c.assembly_s += seconds_since(t0);
        const double norm = err.empty() ? R.norm() : INFINITY;
        // A reused Jacobian whose update did not contract enough (or led to an inadmissible
        // state) is undone: back to the previous iterate, with a fresh Jacobian there.
        // The undone update is not an iteration: the history stays that of x_prev, so the
        // divergence window and the iteration limit count Newton iterates only.
        if (last_step_stale && !(norm <= s.refresh_ratio * rec.residuals.back())) {
            x = x_prev;
            c.refresh = true;
            last_step_stale = false;
            revisit = true;
            continue;
        }
        if (!err.empty()) {
            rec.failure = err;
            return rec;
        }
        if (!revisit) rec.residuals.push_back(norm);
        revisit = false;
        const int k = static_cast<int>(rec.residuals.size()) - 1;  // iterate index: ‖R_k‖ = norm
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

}  // namespace

NewtonRecord newton_solve(const NewtonAssemble& assemble, Eigen::VectorXd& x,
                          Eigen::SparseMatrix<double, Eigen::ColMajor, int>& J, KluSolver& solver,
                          const NewtonSettings& s, NewtonCache* cache) {
    const bool reuse = s.reuse_jacobian && cache;
    if (!reuse) return iterate(assemble, x, J, solver, s, cache);
    // Modified Newton must never fail a solve that plain Newton converges: on any failure,
    // start again from the same guess with a fresh Jacobian at every iteration.
    cache->initial = x;
    NewtonRecord rec = iterate(assemble, x, J, solver, s, cache);
    if (rec.converged) return rec;
    x = cache->initial;
    NewtonSettings exact = s;
    exact.reuse_jacobian = false;
    NewtonRecord again = iterate(assemble, x, J, solver, exact, cache);
    ++cache->fallbacks;
    cache->refresh = true;  // the next solve starts from a fresh factorisation
    again.fell_back = true;
    again.iterations += rec.iterations;
    if (!again.converged)
        again.failure += " (with a fresh Jacobian every iteration, after modified Newton failed: " + rec.failure + ")";
    return again;
}

}  // namespace vfsim
