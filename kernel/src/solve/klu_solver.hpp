#pragma once
// Sparse direct LU (SuiteSparse KLU) for the non-symmetric tangent. The symbolic analysis
// (ordering, block triangular form) is computed once per sparsity pattern; later matrices
// with the same pattern are refactorised numerically (klu_refactor, reusing the pivot
// sequence), with a full factorisation as fallback when the reused pivots degrade.
//
// Fill-reducing ordering: AMD (KLU's default) or METIS nested dissection (through CHOLMOD).
// Measured on the coarse 3D M5 tangent (bench/solvers_3d.cpp, 5472 unknowns): METIS leaves
// 15 % less fill than AMD and refactorises 35 % faster; on the 2D meshes AMD is as good and
// analyses faster, and it keeps the 2D validation runs bitwise as before.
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

/// The fill-reducing ordering of the symbolic analysis.
enum class LuOrdering { amd, metis };

class KluSolver {
public:
    KluSolver();
    ~KluSolver();
    KluSolver(const KluSolver&) = delete;
    KluSolver& operator=(const KluSolver&) = delete;

    /// Choose the ordering; takes effect at the next symbolic analysis (a new pattern).
    void set_ordering(LuOrdering o);
    LuOrdering ordering() const { return ordering_; }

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

    /// Nonzeros of the last numeric factorisation's L + U (0 before one).
    long factor_nonzeros() const;
    int full_factorisations() const { return full_; }
    int refactorisations() const { return refactor_; }

private:
    void release();
    struct Impl;
    Impl* impl_;
    int full_ = 0, refactor_ = 0;
    LuOrdering ordering_ = LuOrdering::amd;
    // Copies of the factorised values (a memcpy of nnz doubles per factorisation, small next
    // to the factorisation itself), kept so that a checkpoint can reproduce this state.
    std::vector<double> pivot_values_, last_values_;
};

}  // namespace vfsim
