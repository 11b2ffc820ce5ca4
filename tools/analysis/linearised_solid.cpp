#include "analysis/linearised_solid.hpp"

#include <vfsim/error.hpp>

namespace vfsim::analysis {

SparseMatrix restrict_matrix(const SparseMatrix& A, const std::vector<int>& keep, const std::vector<int>& reduced) {
    std::vector<Eigen::Triplet<double, int>> t;
    t.reserve(static_cast<size_t>(A.nonZeros()));
    for (int jr = 0; jr < static_cast<int>(keep.size()); ++jr)
        for (SparseMatrix::InnerIterator it(A, keep[jr]); it; ++it) {
            const int ir = reduced[it.row()];
            if (ir >= 0) t.emplace_back(ir, jr, it.value());
        }
    const int n = static_cast<int>(keep.size());
    SparseMatrix R(n, n);
    R.setFromTriplets(t.begin(), t.end());
    R.makeCompressed();
    return R;
}

ReducedSolid linearise_solid(System& sys, const Vector& u0, LinearisationTerms terms) {
    ReducedSolid s;
    const int n = sys.num_dofs();
    s.reduced.assign(n, -1);
    for (int d = 0; d < n; ++d)
        if (!sys.constrained()[d]) {
            s.reduced[d] = static_cast<int>(s.free_dofs.size());
            s.free_dofs.push_back(d);
        }
    SparseMatrix J = sys.pattern();
    Vector R;
    AssemblyRequest q;
    q.u = &u0;
    q.with_pressure = terms.pressure;
    q.with_contact = terms.contact;
    const AssemblyStatus st = sys.assemble(q, R, &J);
    if (!st.ok()) throw Error("the tangent at the static state could not be assembled: " + st.where);
    s.K = restrict_matrix(J, s.free_dofs, s.reduced);
    s.M = restrict_matrix(sys.mass(), s.free_dofs, s.reduced);
    const SparseMatrix Kt = s.K.transpose();
    const double norm = s.K.norm();
    s.asymmetry = norm > 0 ? SparseMatrix(s.K - Kt).norm() / norm : 0.0;
    return s;
}

Vector expand(const ReducedSolid& s, const Vector& reduced_vector, int num_dofs) {
    Vector full = Vector::Zero(num_dofs);
    for (size_t i = 0; i < s.free_dofs.size(); ++i) full[s.free_dofs[i]] = reduced_vector[static_cast<Eigen::Index>(i)];
    return full;
}

}  // namespace vfsim::analysis
