#pragma once
// Sparse direct LU (SuiteSparse KLU) for the non-symmetric tangent. The symbolic analysis
// (ordering, block triangular form) is computed once per sparsity pattern; later matrices
// with the same pattern are refactorised numerically (klu_refactor, reusing the pivot
// sequence), with a full factorisation as fallback when the reused pivots degrade.
#include <vector>

#include <Eigen/SparseCore>

namespace vfsim {

/// Enough to put a KluSolver of another process into the same numerical state, bit for bit:
/// the pivot sequence is a deterministic function of the matrix given to the last full
/// factorisation, and a refactorisation with fixed pivots a function of its matrix alone.
struct KluSnapshot {
    std::vector<double> pivot_values;  ///< values of the last fully factorised matrix; empty: none yet
    std::vector<double> last_values;   ///< values of the last refactorised matrix; empty: the full one is the last
    int full = 0, refactor = 0;        ///< counters (statistics only)
};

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

    /// The state that decides what the next factor() and solve() compute (see KluSnapshot).
    KluSnapshot snapshot() const;
    /// Recreate a snapshot's state. `A` must have the pattern (the same object) that later
    /// factor() calls use; its values are overwritten. Throws vfsim::Error when the snapshot
    /// does not fit A or KLU fails.
    void restore(Eigen::SparseMatrix<double, Eigen::ColMajor, int>& A, const KluSnapshot& s);

    int full_factorisations() const { return full_; }
    int refactorisations() const { return refactor_; }

private:
    void release();
    struct Impl;
    Impl* impl_;
    int full_ = 0, refactor_ = 0;
    // Copies of the factorised values (a memcpy of nnz doubles per factorisation, small next
    // to the factorisation itself), kept so that a checkpoint can reproduce this state.
    std::vector<double> pivot_values_, last_values_;
};

}  // namespace vfsim
