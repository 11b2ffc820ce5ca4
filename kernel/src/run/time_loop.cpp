#include "run/time_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <vfsim/error.hpp>

#include "run/deck_tables.hpp"

namespace vfsim {

std::string residual_history(const NewtonRecord& r) {
    if (r.residuals.empty()) return "none (the first evaluation failed)";
    std::string s;
    for (size_t k = 0; k < r.residuals.size(); ++k) s += (k ? ", " : "") + fmt(r.residuals[k], 4);
    return s;
}

TimeLoop::TimeLoop(Model& m, SparseMatrix& J, KluSolver& solver, NewtonCache& cache)
    : m_(m),
      J_(J),
      solver_(solver),
      cache_(cache),
      newmark_(m.settings.gamma, m.settings.beta),
      newton_(m.settings.newton),
      solve_h_(m.settings.dt) {
    if (m.settings.contact_update && !m.system->contacts().empty()) {
        contact_update_ = std::make_unique<ContactUpdate>(*m.system);
        newton_.correction = contact_update_.get();
    }
    // The reference code's residual is in dyn/cm (2D, per unit depth) or dyn (3D).
    if (m.settings.reference_convergence) newmark_.use_reference_convergence(m.system->dim() == 3 ? 1e-5 : 1e-3);
    request_.load = 1.0;  // full eigenstrain and dead loads
    assemble_ = [this](const Vector& u, const Vector& v, const Vector& a, double c_v, double c_a, Vector& R,
                       SparseMatrix* Jp) {
        request_.u = &u, request_.v = &v, request_.a = &a, request_.c_v = c_v, request_.c_a = c_a;
        AssemblyStatus as = m_.system->assemble(request_, R, Jp);
        return as.ok() ? std::string() : as.where;
    };
}

TimeLoop::~TimeLoop() { m_.system->forget_kinematics(); }

// One Newton solve over h. The integrator's coefficients in the Jacobian depend on h, so a
// reused factorisation is refreshed whenever h differs from the last solve's; after a failure
// the factorisation is of a rejected iterate and is refreshed too.
NewtonRecord TimeLoop::solve(DynamicState& s, double h) {
    if (h != solve_h_) {
        cache_.refresh = true;
        solve_h_ = h;
    }
    NewtonRecord r = newmark_.step(assemble_, s, h, J_, solver_, newton_, &cache_);
    step_iterations_ += r.iterations;
    total_iterations += r.iterations;
    if (!r.converged) cache_.refresh = true;
    solved_at_assembly_ = r.converged && r.at_last_assembly;
    if (r.converged) m_.system->commit_history();  // the materials' history at the solved level
    return r;
}

std::vector<double> TimeLoop::contact_update_state() const {
    return contact_update_ ? contact_update_->slopes_at_factorisation() : std::vector<double>{};
}

void TimeLoop::set_contact_update_state(const std::vector<double>& slopes) {
    if (contact_update_)
        contact_update_->set_slopes_at_factorisation(slopes);
    else if (!slopes.empty())
        throw Error(
            "the checkpoint holds contact slopes of [newton] contact_update = \"woodbury\", which this deck "
            "does not use");
}

bool TimeLoop::advance_halves(DynamicState& s, double h, int depth) {
    step_depth_ = std::max(step_depth_, depth);
    for (int half = 0; half < 2; ++half) {
        const double t_start = s.t;
        NewtonRecord r = solve(s, h);
        if (r.converged) continue;
        if (depth >= m_.settings.max_cuts) {
            failed_ = {std::move(r), h, t_start, depth};
            return false;
        }
        if (!advance_halves(s, h / 2, depth + 1)) return false;
    }
    return true;
}

std::string TimeLoop::newton_failure(int step, const DynamicState& level_n) const {
    const RunSettings& rs = m_.settings;
    std::string why = failed_.r.failure;
    if (rs.cut_step)
        why += " (after " + std::to_string(failed_.depth) + (failed_.depth == 1 ? " step cut" : " step cuts") +
               ", in the sub-step of " + fmt(failed_.h) + " s from t = " + fmt(failed_.t) + " s)";
    return "Newton failed in step " + std::to_string(step) + " (t = " + fmt(step * rs.dt) + " s): " + why +
           "; residual history (N/m): " + residual_history(failed_.r) + ". Results up to t = " + fmt(level_n.t) +
           " s are written.";
}

bool TimeLoop::solid_step(DynamicState& s, bool cut_now, StepOutcome& out) {
    const RunSettings& rs = m_.settings;
    const DynamicState& level_n = level_n_;  // set by advance(): the step's start
    bool ok = false;
    if (!cut_now) {
        NewtonRecord r = solve(s, rs.dt);
        ok = r.converged;
        if (!ok) {
            failed_ = {r, rs.dt, s.t, 0};  // copied: r's failure is logged if a cut rescues the step
            out.cut_reason = r.failure;
        }
        if (ok || !rs.cut_step) {
            if (!ok) out.failure = newton_failure(level_n.step + 1, level_n), out.newton_failed = true;
            return ok;
        }
    }
    ok = advance_halves(s, rs.dt / 2, 1);
    if (!ok) {
        s = level_n;
        out.failure = newton_failure(level_n.step + 1, level_n);
        out.newton_failed = true;
        return false;
    }
    // The stored level is t_{n+1} of the nominal grid, bit for bit as without a cut.
    s.t = level_n.t + rs.dt;
    s.step = level_n.step + 1;
    cache_.refresh = true, solve_h_ = rs.dt;  // next step: nominal Δt, fresh Jacobian
    out.cut_depth = step_depth_;
    return true;
}

bool TimeLoop::evaluate_couplings(const DynamicState& s, std::string& why) {
    const auto t0 = std::chrono::steady_clock::now();
    const bool ok = m_.couplings.evaluate(*m_.system, s.u, s.step, s.t, m_.settings.dt, m_.signals, why);
    coupling_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return ok;
}

StepOutcome TimeLoop::advance(DynamicState& s) {
    const RunSettings& rs = m_.settings;
    StepOutcome out;
    step_iterations_ = 0, step_depth_ = 0;
    level_n_ = s;  // into the same storage every step: no allocation after the first
    const DynamicState& level_n = level_n_;
    // The materials' history of level n, to go back to when the step is redone or fails after a
    // (sub-)solve committed its own. Copied only when a law has history.
    if (m_.system->history().size()) history_n_ = m_.system->history();
    auto back_to_level_n = [&] {
        s = level_n;
        if (!history_n_.empty()) m_.system->set_history(history_n_);
    };
    bool ok = solid_step(s, false, out);
    std::string why;
    if (ok && !evaluate_couplings(s, why)) {
        // Every trial of the level is discarded: redo the step in halves (the couplings'
        // loads are those of level n throughout) and evaluate them once more.
        const std::string coupling_failure =
            "a coupling failed after step " + std::to_string(level_n.step + 1) + " (t = " + fmt(s.t) + " s): " + why;
        ok = false;
        if (rs.cut_step && out.cut_depth == 0) {
            back_to_level_n();
            out.cut_reason = coupling_failure;
            ok = solid_step(s, true, out) && evaluate_couplings(s, why);
            if (!ok && out.failure.empty())
                out.failure = "a coupling failed after step " + std::to_string(level_n.step + 1) + " (t = " + fmt(s.t) +
                              " s), also after the step was cut: " + why;
        } else {
            out.failure = coupling_failure;
        }
        if (!ok) back_to_level_n();
    }
    if (!ok && out.newton_failed) back_to_level_n();
    out.ok = ok;
    out.iterations = step_iterations_;
    if (!ok) return out;
    m_.couplings.commit(*m_.system);
    if (out.cut_depth > 0) ++cut_steps;
    // The state is the last solve's iterate, and the couplings do not assemble: the step view
    // can take the cells' F and ε̇ from that assembly (Newmark's final rate update repeats the
    // one of the assembly on the same values, so s.v is the velocity it used).
    if (solved_at_assembly_) m_.system->keep_kinematics(s.u, s.v);
    return out;
}

}  // namespace vfsim
