#include "analysis/static_state.hpp"

#include "drivers/static_solve.hpp"
#include "run/time_loop.hpp"

namespace vfsim::analysis {

StaticState solve_static_state(Model& m) {
    StaticState s;
    System& sys = *m.system;
    m.set_traction_phase(false);
    NewtonSettings ns = m.settings.newton;
    ns.reuse_jacobian = m.settings.static_reuse;  // as in `vfsim run`: [static] jacobian
    SparseMatrix J = sys.pattern();
    KluSolver solver;
    solver.set_ordering(m.settings.ordering);
    NewtonCache cache;
    const StaticResult st = solve_static(sys, s.u, m.settings.load_steps, J, solver, ns, {}, &cache);
    for (const auto& r : st.levels) s.newton_iterations += r.iterations;
    s.converged = st.converged;
    if (!st.converged) {
        const NewtonRecord& r = st.levels.back();
        s.failure = "static solve failed at load level " + std::to_string(st.failed_level) + " of " +
                    std::to_string(m.settings.load_steps) + ": " + r.failure +
                    "; residual history (N/m): " + residual_history(r);
    }
    return s;
}

}  // namespace vfsim::analysis
