#pragma once
// The static state an analysis linearises about: the swollen equilibrium `vfsim run` starts
// from (drivers/static_solve: the [static] load ramp, the static-phase dead loads, no flow and
// no contact), with the deck's [newton] tolerances and an exact Jacobian.
#include <string>

#include "run/model.hpp"

namespace vfsim::analysis {

struct StaticState {
    bool converged = false;
    Vector u;  ///< displacement (m)
    int newton_iterations = 0;
    std::string failure;  ///< why not (names the load level and the residual history)
};

StaticState solve_static_state(Model& m);

}  // namespace vfsim::analysis
