#pragma once
// Newton's method with the exact Jacobian for R(x) = 0.
//   converged: ‖R_k‖ ≤ abs_tol  or  ‖R_k‖ ≤ rel_tol ‖R_0‖
//   failed:    non-finite residual, a law reporting an inadmissible state, a singular
//              Jacobian, more than max_iterations, or divergence (k ≥ window and
//              ‖R_{k−window}‖ < ‖R_k‖)
// Norms are Euclidean over all unknowns (Dirichlet rows are zero), in the residual's units.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/SparseCore>

#include "solve/klu_solver.hpp"

namespace vfsim {

struct NewtonSettings {
    double abs_tol = 1e-11;  ///< N/m (= 1e-8 dyn/cm)
    double rel_tol = 1e-10;
    int max_iterations = 50;
    int divergence_window = 4;
};

struct NewtonRecord {
    bool converged = false;
    int iterations = 0;              ///< number of linear solves
    std::vector<double> residuals;   ///< ‖R_k‖, k = 0 … iterations
    std::string failure;             ///< why it failed (empty if converged)
};

/// The problem: fill R (and J if non-null) at x; return an empty string on success or a
/// description of what failed (e.g. "cell 12 (region cover): inadmissible state").
using NewtonAssemble = std::function<std::string(const Eigen::VectorXd& x, Eigen::VectorXd& R,
                                                 Eigen::SparseMatrix<double, Eigen::ColMajor, int>* J)>;

/// Solve in place from the initial guess x. J must already have the problem's pattern.
NewtonRecord newton_solve(const NewtonAssemble& assemble, Eigen::VectorXd& x,
                          Eigen::SparseMatrix<double, Eigen::ColMajor, int>& J, KluSolver& solver,
                          const NewtonSettings& s);

}  // namespace vfsim
