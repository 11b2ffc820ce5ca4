#pragma once
// The static equilibrium of the solid under the flow's pressure (models spec §4.1): find u with
//   R_static(u; p(u)) = 0,   p(u) = the couplings' nodal pressures evaluated on the shape u,
// starting from the static swollen state (swelling first, then the flow load). R_static is the
// elastic, surface, follower-pressure and contact residual (no inertia, no viscosity).
//
//   Newton   monolithic, J = K(u; p) + ∂f_pres/∂p · ∂p/∂u. The coupling block ∂p/∂u is the
//            plugins' own (vfsim::PressureDerivative, ABI 2.1) when every coupling that loads a
//            surface has it and reads no input signal (a chained input would add
//            ∂p/∂input · ∂input/∂u, which only differences see); otherwise forward differences
//            of the couplings over every surface unknown. ∂f_pres/∂p is exact either way: the
//            follower load is linear in the nodal pressures, so its column for node n is
//            R(u; e_n) − R(u; 0), assembled for many nodes at once (nodes that share no facet
//            neighbour load disjoint rows).
//   Picard   the fallback: p frozen at p(u^k), the solid solved by Newton, repeat.
//
// Both stop when ‖R_static(u; p(u))‖ ≤ abs_tol or ≤ rel_tol × its first value (Euclidean, N/m).
#include <string>
#include <vector>

#include "run/model.hpp"

namespace vfsim::analysis {

enum class CoupledMethod { newton, picard };

/// Where ∂p/∂u comes from: the plugins' derivative when they all have it (automatic), or
/// forward differences of the couplings whatever they have (the fallback, and the check).
enum class FlowDerivative { automatic, finite_differences };

struct CoupledSettings {
    CoupledMethod method = CoupledMethod::newton;
    double abs_tol = 1e-11;  ///< N/m (2D) or N (3D)
    double rel_tol = 1e-12;
    int max_iterations = 50;
    double fd_step = 1e-9;  ///< m: forward-difference step of the coupling block (fallback)
    FlowDerivative flow_derivative = FlowDerivative::automatic;
};

struct CoupledResult {
    bool converged = false;
    std::string failure;
    Vector u;                         ///< the flow-loaded equilibrium (m)
    std::vector<double> residuals;    ///< ‖R_static(u^k; p(u^k))‖ per outer iteration (N/m)
    int solid_newton_iterations = 0;  ///< Picard: the inner solves' iterations
};

/// Newton from `start` with the default settings, and Picard from the swollen state
/// `u_static` when Newton fails (the continuation of a scan).
CoupledResult solve_coupled_static_or_picard(Model& m, const Vector& u_static, const Vector& start);

/// Couplings and contact planes must be set up on the static state first (see
/// prepare_couplings). `u_static` is the start; the pressures left on the System's pressure
/// terms are p(u) of the returned state.
CoupledResult solve_coupled_static(Model& m, const Vector& u_static, const CoupledSettings& s);

/// Set the couplings up on the static state (as `vfsim run` does before its time steps) and
/// place the contact planes. Throws vfsim::Error.
void prepare_couplings(Model& m, const Vector& u_static);

/// Evaluate every coupling on the shape u and put its pressures on the System's pressure terms.
/// Returns false with `why` when a coupling fails.
bool apply_flow_pressures(Model& m, const Vector& u, std::string& why);

/// The monolithic Jacobian of R_static(u; p(u)) at u: K(u; p(u)) + ∂f_pres/∂p · ∂p/∂u (full
/// numbering, Dirichlet rows identity). Leaves p(u) on the System. False with `why` on a failure.
bool coupled_jacobian(Model& m, const Vector& u, SparseMatrix& J, std::string& why, double fd_step = 1e-9,
                      FlowDerivative mode = FlowDerivative::automatic);

/// Whether coupled_jacobian(automatic) uses the plugins' ∂p/∂x on this model (every coupling
/// that loads a surface has vfsim::PressureDerivative and no input signals).
bool uses_plugin_flow_derivative(const Model& m);

/// ‖R_static(u; p)‖ with the pressures currently on the System (N/m); false on a failed assembly.
bool static_residual(System& sys, const Vector& u, Vector& R, SparseMatrix* J, std::string& why);

}  // namespace vfsim::analysis
