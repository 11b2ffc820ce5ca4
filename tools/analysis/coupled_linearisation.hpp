#pragma once
// The fold–flow system linearised about a flow-loaded static equilibrium u₀ (models spec
// §4.3–4.4), on the unconstrained unknowns:
//   M δü + C δu̇ + K_c δu = 0,   K_c = K(u₀; p(u₀)) + ∂f_pres/∂p · ∂p/∂u  (non-symmetric),
// with C the viscous tangent ∂f_visc/∂u̇ and M the consistent mass. Contact is excluded, as
// in the reference: a state in contact is refused.
#include <string>

#include "analysis/linearised_solid.hpp"
#include "run/model.hpp"

namespace vfsim::analysis {

struct CoupledLinearisation {
    SparseMatrix K, C, M;        ///< reduced (N/m², N·s/m², kg/m per unit depth in 2D)
    std::vector<int> free_dofs;  ///< reduced index → system unknown
};

/// Throws vfsim::Error when the state is in contact (naming the contact block and the largest
/// contact pressure) or an assembly fails.
CoupledLinearisation linearise_coupled(Model& m, const Vector& u0);

}  // namespace vfsim::analysis
