#include "drivers/static_solve.hpp"

namespace vfsim {

StaticResult solve_static(System& sys, Vector& u, int load_steps, SparseMatrix& J, KluSolver& solver,
                          const NewtonSettings& settings, const std::function<bool()>& stop, NewtonCache* cache) {
    StaticResult res;
    u.setZero(sys.num_dofs());
    for (int k = 1; k <= load_steps; ++k) {
        if (stop && stop()) {
            res.stopped_level = k;
            return res;
        }
        AssemblyRequest q;
        q.load = static_cast<double>(k) / load_steps;
        q.with_pressure = false;
        q.with_contact = false;
        NewtonRecord rec = newton_solve(
            [&](const Vector& x, Vector& R, SparseMatrix* Jp) {
                q.u = &x;
                AssemblyStatus st = sys.assemble(q, R, Jp);
                return st.ok() ? std::string() : st.where;
            },
            u, J, solver, settings, cache);
        res.levels.push_back(rec);
        if (!rec.converged) {
            res.failed_level = k;
            return res;
        }
        sys.commit_history();  // the materials' history of the converged level
    }
    res.converged = true;
    return res;
}

}  // namespace vfsim
