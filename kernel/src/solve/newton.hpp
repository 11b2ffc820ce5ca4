#pragma once
// Newton's method with the exact Jacobian for R(x) = 0.
//   converged: ‖R_k‖ ≤ abs_tol  or  ‖R_k‖ ≤ rel_tol ‖R_0‖, or stagnated: the last update
//              ‖Δx‖∞ ≤ 8 ε ‖x‖∞ (round-off: no further iteration can lower ‖R‖)
//   failed:    non-finite residual, a law reporting an inadmissible state, a singular
//              Jacobian, more than max_iterations, or divergence (k ≥ window and
//              ‖R_{k−window}‖ < ‖R_k‖)
// Norms are Euclidean over all unknowns (Dirichlet rows are zero), in the residual's units.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "solve/klu_solver.hpp"

namespace vfsim {

/// A known change of the Jacobian since its last factorisation J₀, applied to the answer of the
/// reused factorisation (modified Newton): factorised() is called right after J₀ is factorised
/// (the state it was assembled at is J₀'s); correct() turns d = J₀⁻¹R into (J₀ + ΔJ)⁻¹R, where
/// ΔJ is the change at the state of the last residual assembly. Never throws.
class JacobianCorrection {
public:
    virtual ~JacobianCorrection() = default;
    virtual void factorised() noexcept = 0;
    virtual void correct(KluSolver& solver, Eigen::VectorXd& d) noexcept = 0;
};

struct NewtonSettings {
    double abs_tol = 1e-11;  ///< N/m (= 1e-8 dyn/cm)
    double rel_tol = 1e-10;
    int max_iterations = 50;
    int divergence_window = 4;
    /// Keep the last factorised Jacobian across iterations and solves (modified Newton) and
    /// refresh it only when an iteration reduces the residual by less than `refresh_ratio`.
    /// The convergence test is the same, so the converged answer is too.
    bool reuse_jacobian = false;
    double refresh_ratio = 0.03;  ///< measured on the default deck: 0.02–0.05 within 8 % of the best
    /// With reuse_jacobian: correct the reused factorisation J₀ within each solve by Broyden's
    /// ("good") rank-one secant updates, B_{k+1} = B_k + (y_k − B_k s_k) s_kᵀ/(s_kᵀs_k), applied
    /// to J₀⁻¹ in Sherman–Morrison product form from the steps s_k and residuals alone (no extra
    /// solve). The history starts afresh with every solve and every factorisation; the refresh
    /// rule and the fallback are those of modified Newton, so the converged answer meets the same
    /// test. Off by default: the reuse-mode results stay bitwise as before.
    bool broyden = false;
    int broyden_memory = 8;  ///< at most this many pairs; then the history starts again on J₀
    /// With reuse_jacobian (not with broyden): corrects every reused solve (nullptr: none).
    JacobianCorrection* correction = nullptr;
};

/// State kept between solves when the Jacobian is reused: whether the solver holds a valid
/// factorisation and whether the next iteration must refresh it.
struct NewtonCache {
    bool factorised = false;
    bool refresh = true;
    long factorisations = 0;  ///< Jacobian assemblies + factorisations so far
    long fallbacks = 0;       ///< solves that modified Newton failed and plain Newton redid
    // Wall-clock seconds spent so far, for the benchmark's breakdown.
    double assembly_s = 0, factor_s = 0, solve_s = 0;
    Eigen::VectorXd residual, previous, initial;          ///< workspace, kept to avoid allocating per solve
    std::vector<Eigen::VectorXd> secant_steps, secant_p;  ///< Broyden: pairs (s_j, p_j) on J₀
    Eigen::VectorXd secant_last;                          ///< the last secant step s_k
    int secant_count = 0;                                 ///< pairs in use (the vectors stay allocated)
};

struct NewtonRecord {
    bool converged = false;
    int iterations = 0;             ///< number of linear solves
    std::vector<double> residuals;  ///< ‖R_k‖, k = 0 … iterations
    std::string failure;            ///< why it failed (empty if converged)
    bool fell_back = false;         ///< modified Newton failed; the result is plain Newton's
    /// Converged at the iterate of the last assembly (the residual test passed there), not
    /// after an update that was not assembled again (the stagnation stop).
    bool at_last_assembly = false;
};

/// The problem: fill R (and J if non-null) at x; return an empty string on success or a
/// description of what failed (e.g. "cell 12 (region cover): inadmissible state").
using NewtonAssemble = std::function<std::string(const Eigen::VectorXd& x, Eigen::VectorXd& R,
                                                 Eigen::SparseMatrix<double, Eigen::ColMajor, int>* J)>;

/// Solve in place from the initial guess x. J must already have the problem's pattern.
/// With s.reuse_jacobian, `cache` (required then) carries the factorisation state across calls,
/// and a failed modified-Newton solve is redone from the same guess by plain Newton (a fresh
/// Jacobian every iteration), so reuse never fails a solve that exact Newton converges.
NewtonRecord newton_solve(const NewtonAssemble& assemble, Eigen::VectorXd& x,
                          Eigen::SparseMatrix<double, Eigen::ColMajor, int>& J, KluSolver& solver,
                          const NewtonSettings& s, NewtonCache* cache = nullptr);

}  // namespace vfsim
