#include "solve/newton.hpp"

#include <chrono>
#include <cmath>
#include <limits>

namespace vfsim {

namespace {

/// Broyden's ("good") secant update of the reused factorisation J₀, in inverse product form:
///   B_{k+1}⁻¹ = (I + p_k s_kᵀ) B_k⁻¹,   p_k = (s_k − B_k⁻¹y_k)/(s_kᵀB_k⁻¹y_k),   y_k = R_{k+1} − R_k,
/// from the full step s_k = −B_k⁻¹R_k: B_k⁻¹y_k = w + s_k with w = B_k⁻¹R_{k+1}, so the pair costs
/// no extra solve. On entry d = J₀⁻¹R (the solver's answer); on return d = B⁻¹R with every stored
/// pair applied, plus the pair of the last step when `pair` (the last step was a secant one of
/// the same residual function). A degenerate pair (|s_kᵀB_k⁻¹y_k| tiny) is not stored.
void secant_direction(NewtonCache& c, Eigen::VectorXd& d, bool pair, int memory) {
    for (int j = 0; j < c.secant_count; ++j) d += c.secant_p[j] * c.secant_steps[j].dot(d);
    if (!pair) return;
    const Eigen::VectorXd& s = c.secant_last;
    const double den = s.dot(d) + s.squaredNorm();  // s_kᵀ(w + s_k)
    if (!(std::abs(den) > 1e-8 * s.squaredNorm())) return;
    if (c.secant_count >= memory) c.secant_count = 0;  // memory full: start the history again on J₀
    const int m = c.secant_count;
    if (static_cast<int>(c.secant_steps.size()) <= m) {
        c.secant_steps.emplace_back(d.size());
        c.secant_p.emplace_back(d.size());
    }
    c.secant_p[m] = (-1.0 / den) * d;  // (s − (w + s))/den = −w/den
    c.secant_steps[m] = s;
    c.secant_count = m + 1;
    d += c.secant_p[m] * s.dot(d);
}

NewtonRecord iterate(const NewtonAssemble& assemble, Eigen::VectorXd& x,
                     Eigen::SparseMatrix<double, Eigen::ColMajor, int>& J, KluSolver& solver, const NewtonSettings& s,
                     NewtonCache* cache) {
    NewtonRecord rec;
    NewtonCache local;
    const bool reuse = s.reuse_jacobian && cache;
    const bool broyden = reuse && s.broyden;
    NewtonCache& c = cache ? *cache : local;
    // Broyden's pairs start afresh with every solve: measured on the validation deck, keeping them
    // across the steps saved 0.09 of 4.55 solves per step for 0.011 more factorisations, and a
    // history across steps would have to travel in the checkpoint.
    c.secant_count = 0;
    bool secant_pair = false;  // the last update was a full secant step of this solve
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
            secant_pair = false;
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
            rec.at_last_assembly = true;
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
            if (reuse && s.correction) s.correction->factorised();
        }
        if (reuse) x_prev = x;
        t0 = clock::now();
        solver.solve(R);
        if (reuse && !fresh && s.correction) s.correction->correct(solver, R);
        c.solve_s += seconds_since(t0);
        if (broyden) {
            if (fresh) c.secant_count = 0, secant_pair = false;  // a new J₀: no updates on it yet
            secant_direction(c, R, secant_pair, s.broyden_memory);
            x -= R;
            c.secant_last = -R;
            secant_pair = true;
        } else {
            x -= R;
        }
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
