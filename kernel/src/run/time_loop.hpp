#pragma once
// One nominal time step of a run: the Newmark solve of the solid under the couplings' loads
// of the previous level, the failure policy ([failure] policy = "cut_step": a failed step is
// redone as two half steps, recursively down to Δt / 2^max_cuts, under the same loads), then
// the staggered coupling: every coupling evaluated on the new level, in deck order, and all
// committed when each of them succeeded. A coupling that fails discards every trial of the
// level; under the cut policy the step is then redone in halves and the couplings evaluated
// again from their committed state, so a cut step never advances a coupling's state twice.
// (A coupling failure after a step that Newton already needed cuts for ends the run: the
// couplings are redone once, at half steps, not recursively.)
#include <memory>
#include <string>
#include <vector>

#include "drivers/newmark.hpp"
#include "fem/contact_update.hpp"
#include "run/model.hpp"
#include "solve/klu_solver.hpp"
#include "solve/newton.hpp"

namespace vfsim {

/// "r0, r1, …" of a Newton record's residual norms (N/m), for failure messages.
std::string residual_history(const NewtonRecord& r);

/// How a step ended.
struct StepOutcome {
    bool ok = false;
    int iterations = 0;          ///< linear solves of the step, cut sub-steps included
    int cut_depth = 0;           ///< 0: not cut
    std::string cut_reason;      ///< why the nominal step was cut (for the log)
    std::string failure;         ///< why the step failed (ok = false), a whole sentence
    bool newton_failed = false;  ///< the failure was the solid's Newton (else a coupling's)
};

class TimeLoop {
public:
    TimeLoop(Model& m, SparseMatrix& J, KluSolver& solver, NewtonCache& cache);
    /// Ends the kinematics a step kept in the system (System::keep_kinematics): they name the
    /// state vectors of this loop's run.
    ~TimeLoop();
    TimeLoop(const TimeLoop&) = delete;
    TimeLoop& operator=(const TimeLoop&) = delete;
    /// Advance s from level n to n+1 (nominal Δt). On failure s is left at level n.
    StepOutcome advance(DynamicState& s);

    long total_iterations = 0;  ///< over the whole run (a restart sets it from its checkpoint)
    long cut_steps = 0;
    double coupling_s = 0;  ///< wall time spent evaluating the couplings (s)

    /// [newton] contact_update = "woodbury": the correction's state for a checkpoint (empty
    /// without it) and its restore.
    std::vector<double> contact_update_state() const;
    void set_contact_update_state(const std::vector<double>& slopes);

private:
    NewtonRecord solve(DynamicState& s, double h);
    /// The step as 2^depth sub-steps of h; false with failed_ set when one fails at max depth.
    bool advance_halves(DynamicState& s, double h, int depth);
    /// The solid part of a step (with cuts when allowed); false with out.failure set.
    bool solid_step(DynamicState& s, bool cut_now, StepOutcome& out);
    std::string newton_failure(int step, const DynamicState& level_n) const;
    bool evaluate_couplings(const DynamicState& s, std::string& why);

    Model& m_;
    SparseMatrix& J_;
    KluSolver& solver_;
    NewtonCache& cache_;
    Newmark newmark_;
    std::unique_ptr<ContactUpdate> contact_update_;
    NewtonSettings newton_;  ///< the deck's, with the contact correction when there is one
    AssemblyRequest request_;
    DynamicAssemble assemble_;
    double solve_h_;                 ///< Δt of the last solve: another h refreshes a reused Jacobian
    DynamicState level_n_;           ///< the level a step starts from (to go back to)
    std::vector<double> history_n_;  ///< the materials' history at level n (when a law has any)
    int step_iterations_ = 0, step_depth_ = 0;
    bool solved_at_assembly_ = false;  ///< the last solve converged at its last assembly's iterate
    struct Failed {
        NewtonRecord r;
        double h = 0, t = 0;
        int depth = 0;
    } failed_;  ///< the solve that ended a step
};

}  // namespace vfsim
