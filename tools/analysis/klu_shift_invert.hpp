#pragma once
// The operators Spectra's shift-invert Lanczos needs for K φ = λ M φ, on the kernel's sparse
// LU (SuiteSparse KLU): y = (K − σM)⁻¹ x, factorised once per shift, and y = M x.
#include <Eigen/Core>

#include "fem/system.hpp"
#include "solve/klu_solver.hpp"

namespace vfsim::analysis {

/// (K − σM)⁻¹ for Spectra's SymGEigsShiftSolver (OpType). set_shift factorises; it throws
/// vfsim::Error when K − σM is singular (σ an eigenvalue: the caller moves the shift).
class KluShiftInvert {
public:
    using Scalar = double;
    KluShiftInvert(const SparseMatrix& K, const SparseMatrix& M) : K_(K), M_(M) {}
    Eigen::Index rows() const { return K_.rows(); }
    Eigen::Index cols() const { return K_.cols(); }
    void set_shift(double sigma);
    void perform_op(const double* x_in, double* y_out) const;
    int factorisations() const { return solver_.full_factorisations() + solver_.refactorisations(); }

private:
    const SparseMatrix& K_;
    const SparseMatrix& M_;
    SparseMatrix A_;
    mutable KluSolver solver_;  // solve() reuses its workspace; Spectra's interface is const
    mutable Eigen::VectorXd work_;
};

/// y = M x for Spectra (BOpType); M symmetric positive definite.
class MassProduct {
public:
    using Scalar = double;
    explicit MassProduct(const SparseMatrix& M) : M_(M) {}
    Eigen::Index rows() const { return M_.rows(); }
    Eigen::Index cols() const { return M_.cols(); }
    void perform_op(const double* x_in, double* y_out) const;

private:
    const SparseMatrix& M_;
};

}  // namespace vfsim::analysis
