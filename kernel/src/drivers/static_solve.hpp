#pragma once
// Static equilibrium by load stepping: for k = 1 … n the load factor ℓ = k/n scales the dead
// loads and the laws' eigenstrains; each level is solved by Newton from the
// previous one (starting at u = 0). No inertia, no viscosity; pressure and contact are
// excluded (the static state is the equilibrium of the solid alone, before any coupling acts).
#include <functional>
#include <vector>

#include "fem/system.hpp"
#include "solve/newton.hpp"

namespace vfsim {

struct StaticResult {
    bool converged = false;
    int failed_level = -1;             ///< 1-based load level that failed
    int stopped_level = -1;            ///< 1-based load level not started because `stop` said so
    std::vector<NewtonRecord> levels;  ///< one record per load level
};

/// `stop` (optional) is asked before each load level; when it returns true the solve ends
/// unconverged with `stopped_level` set (an interrupt: SIGINT/SIGTERM during the static solve).
/// With settings.reuse_jacobian, `cache` carries the factorisation across iterations and load
/// levels (modified Newton with the plain-Newton fallback of newton_solve).
StaticResult solve_static(System& sys, Vector& u, int load_steps, SparseMatrix& J, KluSolver& solver,
                          const NewtonSettings& settings, const std::function<bool()>& stop = {},
                          NewtonCache* cache = nullptr);

}  // namespace vfsim
