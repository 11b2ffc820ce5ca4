#pragma once
// The solid linearised about a static state u₀: the tangent stiffness K = ∂R/∂u (elastic laws,
// surface laws and, on request, the follower pressure and contact) and the consistent mass M,
// both restricted to the unconstrained unknowns. The Dirichlet unknowns are removed rather than
// given identity rows, so the eigenproblem K φ = ω² M φ has no spurious eigenvalues.
#include <string>
#include <vector>

#include "fem/system.hpp"

namespace vfsim::analysis {

/// K and M on the free unknowns (reduced numbering).
struct ReducedSolid {
    SparseMatrix K;              ///< tangent stiffness (N/m² per unit depth in 2D, N/m in 3D)
    SparseMatrix M;              ///< consistent mass (kg/m per unit depth in 2D, kg in 3D)
    std::vector<int> free_dofs;  ///< reduced index → system unknown
    std::vector<int> reduced;    ///< system unknown → reduced index (-1: constrained)
    double asymmetry = 0;        ///< ‖K − Kᵀ‖_F / ‖K‖_F (0 for a conservative, hyperelastic solid)
};

/// Which terms of the residual the tangent includes besides the elastic and surface laws.
struct LinearisationTerms {
    bool pressure = false;  ///< the follower pressure of the System's pressure terms (non-symmetric)
    bool contact = false;   ///< the contact penalty
};

/// Assemble K at u0 (load factor 1, no velocity) and reduce K and M. Throws vfsim::Error when
/// the assembly fails at u0 (the message names the cell or facet).
ReducedSolid linearise_solid(System& sys, const Vector& u0, LinearisationTerms terms = {});

/// A reduced vector back on every unknown (zero on the constrained ones).
Vector expand(const ReducedSolid& s, const Vector& reduced_vector, int num_dofs);

/// The rows and columns `keep` (reduced index → full index) of A, with `reduced` the inverse map.
SparseMatrix restrict_matrix(const SparseMatrix& A, const std::vector<int>& keep, const std::vector<int>& reduced);

}  // namespace vfsim::analysis
