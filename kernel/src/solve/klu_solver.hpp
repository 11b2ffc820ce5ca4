#pragma once
// Sparse direct LU (SuiteSparse KLU) for the non-symmetric tangent. The symbolic analysis
// (ordering, block triangular form) is computed once per sparsity pattern; later matrices
// with the same pattern are refactorised numerically (klu_refactor, reusing the pivot
// sequence), with a full factorisation as fallback when the reused pivots degrade.
#include <Eigen/SparseCore>

namespace vfsim {

class KluSolver {
public:
    KluSolver();
    ~KluSolver();
    KluSolver(const KluSolver&) = delete;
    KluSolver& operator=(const KluSolver&) = delete;

    /// Factorise A (compressed, column-major, int indices). Returns false if A is singular.
    bool factor(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& A);
    /// Solve A x = b in place with the last factorisation.
    void solve(Eigen::VectorXd& b);

    int full_factorisations() const { return full_; }
    int refactorisations() const { return refactor_; }

private:
    void release();
    struct Impl;
    Impl* impl_;
    int full_ = 0, refactor_ = 0;
};

}  // namespace vfsim
