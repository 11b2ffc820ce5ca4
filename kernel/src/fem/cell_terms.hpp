#pragma once
// Cell terms of the residual and tangent on P1 elements of dimension Dim (2: plane-strain
// triangles, 3: tetrahedra), total Lagrangian:
//
//   f_a = V (P ∇N_a + σ_v ∇N_a),   P = F S                         (N/m in 2D, N in 3D)
//   K_ab = V [B_aᵀ C B_b + (∇N_a · S ∇N_b) I + c_v B0_aᵀ D B0_b]     (N/m² in 2D, N/m in 3D)
//
// with V the cell's area or volume, B = ∂E/∂u in Voigt form (shears doubled), B0 its small-
// strain counterpart, C = ∂S/∂E and D = ∂σ_v/∂ε̇. In 2D the order of every operation is that
// of the earlier triangle-only kernel, so 2D results are unchanged bit for bit.
// Included by fem/system.cpp only.
#include <cstdio>
#include <string>

#include "fem/system.hpp"

namespace vfsim::cells {

/// (I, J) of each Voigt component: normal ones first, then xy (2D) or xy, yz, xz (3D).
template <int Dim>
constexpr std::array<std::array<int, 2>, P1Elements<Dim>::voigt> voigt_pairs() {
    if constexpr (Dim == 2)
        return {{{0, 0}, {1, 1}, {0, 1}}};
    else
        return {{{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}}};
}

/// The Voigt matrix of a 9×9 tensor with minor symmetries: D(p, q) = C(3I+J, 3K+L).
template <int Dim>
Eigen::Matrix<double, P1Elements<Dim>::voigt, P1Elements<Dim>::voigt> voigt_tangent(const Tensor4& C) {
    constexpr auto pairs = voigt_pairs<Dim>();
    constexpr int nv = P1Elements<Dim>::voigt;
    Eigen::Matrix<double, nv, nv> D;
    for (int p = 0; p < nv; ++p)
        for (int q = 0; q < nv; ++q) D(p, q) = C(3 * pairs[p][0] + pairs[p][1], 3 * pairs[q][0] + pairs[q][1]);
    return D;
}

/// Σ_J M(i, J) g_J, summed in the order J = 0, 1 (, 2).
template <int Dim, class G>
inline double row_dot(const Mat3& M, int i, const G& g) {
    if constexpr (Dim == 2)
        return M(i, 0) * g.x() + M(i, 1) * g.y();
    else
        return M(i, 0) * g.x() + M(i, 1) * g.y() + M(i, 2) * g.z();
}

/// The materials' per-cell history: offsets per cell (null: no law has any), committed values
/// and where the laws write the values of this assembly.
struct History {
    const std::vector<int>* offset = nullptr;
    const double* committed = nullptr;
    double* trial = nullptr;
};

/// "inadmissible state (det F = -0.0312)": the status of a law that refused a state, with the
/// measure of the state it refused; `not_finite` for an ok status with a non-finite result.
inline std::string refusal(Status s, const char* what, double value, const char* unit, const char* not_finite) {
    if (s == Status::ok) return not_finite;
    if (s != Status::inadmissible) return to_string(s);
    char buf[128];
    std::snprintf(buf, sizeof buf, "inadmissible state (%s = %.6g%s)", what, value, unit);
    return buf;
}

/// Elastic and viscous cell terms of every cell into R and (if K) the tangent values; each
/// cell's elastic law is cell_material[c] (its region's, or its own).
template <int Dim>
AssemblyStatus assemble(const P1Elements<Dim>& el, const std::vector<Region>& regions,
                        const std::vector<int>& cell_region, const std::vector<const Material*>& cell_material,
                        const History& history, const AssemblyRequest& q, Vector& R, double* K) {
    using El = P1Elements<Dim>;
    constexpr int nn = El::cell_nodes, nd = El::cell_dofs, nv = El::voigt;
    constexpr auto pairs = voigt_pairs<Dim>();
    const Vector& u = *q.u;
    AssemblyStatus st;
    Eigen::Matrix<double, nd, 1> f;
    Eigen::Matrix<double, nd, nd> Ke;
    Eigen::Matrix<double, nv, nd> B, B0;
    Mat3 S, Sv;
    Tensor4 C, Dv;
    StressPoint sp;
    sp.eigen_load = q.load;
    const int ncells = static_cast<int>(el.measure.size());
    for (int c = 0; c < ncells; ++c) {
        const Region& reg = regions[cell_region[c]];
        const auto& g = el.grad[c];
        const auto& dof = el.cell_dof[c];
        const double A = el.measure[c];
        sp.F = el.deformation_gradient(c, u);
        if (history.offset) {
            const int h = (*history.offset)[c];
            sp.history = h < 0 ? nullptr : history.committed + h;
            sp.history_new = h < 0 ? nullptr : history.trial + h;
        }
        Status s = cell_material[c]->stress(sp, S, K ? &C : nullptr);
        if (s != Status::ok || !S.allFinite()) {
            st.status = s != Status::ok ? s : Status::failed;
            st.where = "cell " + std::to_string(c + 1) + " (region " + reg.name + ", material " +
                       (reg.material_type.empty() ? std::string("?") : reg.material_type) +
                       "): " + refusal(s, "det F", sp.F.determinant(), "", "the stress S is not finite (NaN or Inf)");
            return st;
        }
        const Mat3 P = sp.F * S;
        for (int a = 0; a < nn; ++a)
            for (int i = 0; i < Dim; ++i) f[Dim * a + i] = A * row_dot<Dim>(P, i, g[a]);
        const bool viscous = reg.viscosity && q.v;
        if (viscous) {
            const Mat3 rate = el.strain_rate(c, *q.v);
            s = reg.viscosity->stress(rate, Sv, K ? &Dv : nullptr);
            if (s != Status::ok) {
                st.status = s;
                st.where = "cell " + std::to_string(c + 1) + " (region " + reg.name + ", viscosity " +
                           (reg.viscosity_type.empty() ? std::string("?") : reg.viscosity_type) +
                           "): " + refusal(s, "|strain rate|", rate.norm(), " 1/s", "");
                return st;
            }
            for (int a = 0; a < nn; ++a)
                for (int i = 0; i < Dim; ++i) f[Dim * a + i] += A * row_dot<Dim>(Sv, i, g[a]);
        }
        for (int p = 0; p < nd; ++p) R[dof[p]] += f[p];
        if (!K) continue;

        // Material stiffness A Bᵀ D B with B = ∂(E_xx, E_yy, …, 2E_xy, …)/∂u, plus geometric stiffness.
        const Mat3& F = sp.F;
        for (int a = 0; a < nn; ++a)
            for (int i = 0; i < Dim; ++i) {
                const int col = Dim * a + i;
                for (int p = 0; p < Dim; ++p) B(p, col) = F(i, p) * g[a][p];
                for (int p = Dim; p < nv; ++p) {
                    const int I = pairs[p][0], J = pairs[p][1];
                    B(p, col) = F(i, I) * g[a][J] + F(i, J) * g[a][I];
                }
            }
        Ke.noalias() = A * B.transpose() * voigt_tangent<Dim>(C) * B;
        for (int a = 0; a < nn; ++a)
            for (int b = 0; b < nn; ++b) {
                double gSg = g[a][0] * row_dot<Dim>(S, 0, g[b]);
                for (int I = 1; I < Dim; ++I) gSg += g[a][I] * row_dot<Dim>(S, I, g[b]);
                const double sab = A * gSg;
                for (int i = 0; i < Dim; ++i) Ke(Dim * a + i, Dim * b + i) += sab;
            }
        if (viscous && q.c_v != 0) {
            B0.setZero();
            for (int a = 0; a < nn; ++a) {
                for (int p = 0; p < Dim; ++p) B0(p, Dim * a + p) = g[a][p];
                for (int p = Dim; p < nv; ++p) {
                    const int I = pairs[p][0], J = pairs[p][1];
                    B0(p, Dim * a + I) = g[a][J];
                    B0(p, Dim * a + J) = g[a][I];
                }
            }
            Ke.noalias() += (q.c_v * A) * B0.transpose() * voigt_tangent<Dim>(Dv) * B0;
        }
        const auto& map = el.cell_nz[c];
        for (int k = 0; k < nd * nd; ++k) K[map[k]] += Ke(k / nd, k % nd);
    }
    return st;
}

}  // namespace vfsim::cells
