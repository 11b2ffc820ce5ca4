#include "solve/klu_solver.hpp"

#include <cholmod.h>
#include <klu.h>

#include <algorithm>
#include <string>

#include <vfsim/error.hpp>

namespace vfsim {

namespace {

// KLU's user ordering (ordering = 3): METIS nested dissection of a diagonal block's pattern
// through CHOLMOD. A finite-element tangent has a symmetric pattern, so its upper part
// describes the graph METIS partitions.
int metis_order(int n, int* Ap, int* Ai, int* perm, klu_common* kc) {
    auto* cc = static_cast<cholmod_common*>(kc->user_data);
    cholmod_sparse a{};
    a.nrow = a.ncol = static_cast<std::size_t>(n);
    a.nzmax = static_cast<std::size_t>(Ap[n]);
    a.p = Ap, a.i = Ai;
    a.stype = 1;
    a.itype = CHOLMOD_INT, a.xtype = CHOLMOD_PATTERN, a.dtype = CHOLMOD_DOUBLE;
    a.sorted = 1, a.packed = 1;
    if (!cholmod_metis(&a, nullptr, 0, /*postorder=*/1, perm, cc)) return 0;
    return std::max(Ap[n], 1);  // KLU takes this as a first guess of the factor's size only
}

}  // namespace

struct KluSolver::Impl {
    klu_common common;
    cholmod_common cholmod;  // METIS ordering only
    klu_symbolic* symbolic = nullptr;
    klu_numeric* numeric = nullptr;
    // The analysed pattern, compared by content: a new matrix object may reuse the old one's
    // address with a different pattern (a coupled Jacobian whose coupling block moves).
    std::vector<int> outer, inner;
    int n = 0, nnz = 0;
};

KluSolver::KluSolver() : impl_(new Impl) {
    klu_defaults(&impl_->common);
    cholmod_start(&impl_->cholmod);
}
KluSolver::~KluSolver() {
    release();
    cholmod_finish(&impl_->cholmod);
    delete impl_;
}

void KluSolver::set_ordering(LuOrdering o) {
    if (o == ordering_) return;
    ordering_ = o;
    klu_common& c = impl_->common;
    if (o == LuOrdering::metis) {
        c.ordering = 3, c.user_order = metis_order, c.user_data = &impl_->cholmod;
    } else {
        c.ordering = 0, c.user_order = nullptr, c.user_data = nullptr;
    }
    release();  // a new symbolic analysis at the next factor()
    impl_->symbolic = nullptr, impl_->numeric = nullptr;
}

void KluSolver::release() {
    if (impl_->numeric) klu_free_numeric(&impl_->numeric, &impl_->common);
    if (impl_->symbolic) klu_free_symbolic(&impl_->symbolic, &impl_->common);
}

bool KluSolver::factor(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& A) {
    if (!A.isCompressed()) throw Error("internal: KluSolver needs a compressed matrix");
    auto* Ap = const_cast<int*>(A.outerIndexPtr());
    auto* Ai = const_cast<int*>(A.innerIndexPtr());
    auto* Ax = const_cast<double*>(A.valuePtr());
    const int n = static_cast<int>(A.rows());
    const int nnz = static_cast<int>(A.nonZeros());
    Impl& m = *impl_;
    const bool same_pattern = m.symbolic && m.n == n && m.nnz == nnz &&
                              std::equal(m.outer.begin(), m.outer.end(), A.outerIndexPtr()) &&
                              std::equal(m.inner.begin(), m.inner.end(), A.innerIndexPtr());
    if (!same_pattern) {
        release();
        m.symbolic = klu_analyze(n, Ap, Ai, &m.common);
        if (!m.symbolic) throw Error("KLU symbolic analysis failed (status " + std::to_string(m.common.status) + ")");
        m.n = n, m.nnz = nnz;
        m.outer.assign(Ap, Ap + n + 1);
        m.inner.assign(Ai, Ai + nnz);
    }
    if (m.numeric) {
        // Reuse the pivot order; fall back to a fresh factorisation if it became poor.
        if (klu_refactor(Ap, Ai, Ax, m.symbolic, m.numeric, &m.common) && klu_rcond(m.symbolic, m.numeric, &m.common) &&
            m.common.rcond > 1e-12) {
            ++refactor_;
            last_values_.assign(Ax, Ax + nnz);
            return true;
        }
        klu_free_numeric(&m.numeric, &m.common);
    }
    m.numeric = klu_factor(Ap, Ai, Ax, m.symbolic, &m.common);
    ++full_;
    last_values_.clear();
    if (m.numeric)
        pivot_values_.assign(Ax, Ax + nnz);
    else
        pivot_values_.clear();  // no numeric factorisation: the next factor() is a full one
    return m.numeric != nullptr && m.common.status == KLU_OK;
}

long KluSolver::factor_nonzeros() const {
    return impl_->numeric ? static_cast<long>(impl_->numeric->lnz) + impl_->numeric->unz : 0L;
}

KluSnapshot KluSolver::snapshot() const {
    KluSnapshot s;
    if (impl_->numeric) {
        s.pivot_values = pivot_values_;
        s.last_values = last_values_;
    }
    s.full = full_, s.refactor = refactor_;
    return s;
}

void KluSolver::restore(Eigen::SparseMatrix<double, Eigen::ColMajor, int>& A, const KluSnapshot& s) {
    const auto nnz = static_cast<std::size_t>(A.nonZeros());
    if ((!s.pivot_values.empty() && s.pivot_values.size() != nnz) ||
        (!s.last_values.empty() && s.last_values.size() != nnz) || (s.pivot_values.empty() && !s.last_values.empty()))
        throw Error("the saved linear-solver state does not fit the Jacobian pattern (" + std::to_string(nnz) +
                    " nonzeros)");
    release();
    impl_->symbolic = nullptr, impl_->numeric = nullptr;
    pivot_values_.clear(), last_values_.clear();
    if (!s.pivot_values.empty()) {
        // The same calls as the original process made: a full factorisation that sets the
        // pivots, then (if it had one) the refactorisation with them.
        std::copy(s.pivot_values.begin(), s.pivot_values.end(), A.valuePtr());
        if (!factor(A)) throw Error("KLU could not refactorise the saved pivot matrix");
        if (!s.last_values.empty()) {
            std::copy(s.last_values.begin(), s.last_values.end(), A.valuePtr());
            Impl& m = *impl_;
            if (!klu_refactor(const_cast<int*>(A.outerIndexPtr()), const_cast<int*>(A.innerIndexPtr()), A.valuePtr(),
                              m.symbolic, m.numeric, &m.common))
                throw Error("KLU could not refactorise the saved Jacobian");
            last_values_ = s.last_values;
        }
    }
    full_ = s.full, refactor_ = s.refactor;
}

void KluSolver::solve(Eigen::VectorXd& b) {
    if (!impl_->numeric) throw Error("internal: KluSolver::solve before a successful factor");
    klu_solve(impl_->symbolic, impl_->numeric, impl_->n, 1, b.data(), &impl_->common);
}

}  // namespace vfsim
