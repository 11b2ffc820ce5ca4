#pragma once
// Cell terms of the residual and tangent on P1 elements of dimension Dim (2: plane-strain
// triangles, 3: tetrahedra), total Lagrangian:
//
//   f_a = V (P ∇N_a + σ_v ∇N_a),   P = F S                         (N/m in 2D, N in 3D)
//   K_ab = V [B_aᵀ C B_b + (∇N_a · S ∇N_b) I + c_v B0_aᵀ D B0_b]     (N/m² in 2D, N/m in 3D)
//
// with V the cell's area or volume, B = ∂E/∂u in Voigt form (shears doubled), B0 its small-
// strain counterpart, C = ∂S/∂E and D = ∂σ_v/∂ε̇. In 2D the order of every operation is that
// of the earlier triangle-only kernel, so 2D results are unchanged bit for bit. The laws are
// evaluated either in blocks (fem/cell_blocks.hpp, when every law has the block interface of
// ABI 2.2) or cell by cell; both fill the same CellResponse, which add_cell turns into the
// cell's forces and tangent, in mesh order, so the two give the same sums in the same order.
// Included by fem/system.cpp only.
#include <cstdio>
#include <string>

#include "fem/cell_blocks.hpp"
#include "fem/system.hpp"

namespace vfsim::cells {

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
template <int Dim, class M, class G>
inline double row_dot(const M& A, int i, const G& g) {
    if constexpr (Dim == 2)
        return A(i, 0) * g.x() + A(i, 1) * g.y();
    else
        return A(i, 0) * g.x() + A(i, 1) * g.y() + A(i, 2) * g.z();
}

/// What the cell terms need of one cell: F (1) and the laws' S (Pa), ∂S/∂E (Pa, Voigt),
/// σ_v (Pa) and ∂σ_v/∂ε̇ (Pa·s, Voigt): the in-plane components in 2D (plane strain: the z
/// row and column of F are those of the identity), all in 3D.
template <int Dim>
struct CellResponse {
    using MatD = std::conditional_t<Dim == 3, Mat3, Eigen::Matrix2d>;
    using VoigtMat = Eigen::Matrix<double, P1Elements<Dim>::voigt, P1Elements<Dim>::voigt>;
    MatD F, S, Sv;
    VoigtMat D, Dv;
};

/// P = F S (Pa). 2D: the in-plane block, F_i0 S_0J + F_i1 S_1J; the 3×3 product of the
/// embedded tensors adds F_iz S_zJ = 0 exactly (F_iz = 0), so the values are the same bit for bit.
template <int Dim>
inline typename CellResponse<Dim>::MatD first_piola(const typename CellResponse<Dim>::MatD& F,
                                                    const typename CellResponse<Dim>::MatD& S) {
    if constexpr (Dim == 2) {
        Eigen::Matrix2d P;
        for (int i = 0; i < 2; ++i)
            for (int J = 0; J < 2; ++J) P(i, J) = F(i, 0) * S(0, J) + F(i, 1) * S(1, J);
        return P;
    } else {
        return F * S;
    }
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

/// The elastic and viscous terms of cell c from its response into R and (if K) the tangent
/// values: f_a = V (P + σ_v) ∇N_a and K_e as in the header comment.
template <int Dim>
inline void add_cell(const P1Elements<Dim>& el, int c, const CellResponse<Dim>& x, bool viscous,
                     const AssemblyRequest& q, Vector& R, double* K) {
    using El = P1Elements<Dim>;
    constexpr int nn = El::cell_nodes, nd = El::cell_dofs, nv = El::voigt;
    constexpr auto pairs = voigt_pairs<Dim>();
    const auto& g = el.grad[c];
    const auto& dof = el.cell_dof[c];
    const double A = el.measure[c];
    Eigen::Matrix<double, nd, 1> f;
    const auto P = first_piola<Dim>(x.F, x.S);
    for (int a = 0; a < nn; ++a)
        for (int i = 0; i < Dim; ++i) f[Dim * a + i] = A * row_dot<Dim>(P, i, g[a]);
    if (viscous)
        for (int a = 0; a < nn; ++a)
            for (int i = 0; i < Dim; ++i) f[Dim * a + i] += A * row_dot<Dim>(x.Sv, i, g[a]);
    for (int p = 0; p < nd; ++p) R[dof[p]] += f[p];
    if (!K) return;

    // Material stiffness A Bᵀ D B with B = ∂(E_xx, E_yy, …, 2E_xy, …)/∂u, plus geometric stiffness.
    Eigen::Matrix<double, nd, nd> Ke;
    Eigen::Matrix<double, nv, nd> B, B0;
    const auto& F = x.F;
    for (int a = 0; a < nn; ++a)
        for (int i = 0; i < Dim; ++i) {
            const int col = Dim * a + i;
            for (int p = 0; p < Dim; ++p) B(p, col) = F(i, p) * g[a][p];
            for (int p = Dim; p < nv; ++p) {
                const int I = pairs[p][0], J = pairs[p][1];
                B(p, col) = F(i, I) * g[a][J] + F(i, J) * g[a][I];
            }
        }
    Ke.noalias() = A * B.transpose() * x.D * B;
    for (int a = 0; a < nn; ++a)
        for (int b = 0; b < nn; ++b) {
            double gSg = g[a][0] * row_dot<Dim>(x.S, 0, g[b]);
            for (int I = 1; I < Dim; ++I) gSg += g[a][I] * row_dot<Dim>(x.S, I, g[b]);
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
        Ke.noalias() += (q.c_v * A) * B0.transpose() * x.Dv * B0;
    }
    const auto& map = el.cell_nz[c];
    for (int k = 0; k < nd * nd; ++k) K[map[k]] += Ke(k / nd, k % nd);
}

/// Elastic and viscous cell terms of every cell, each law called once per cell (the per-cell
/// interfaces of material.hpp and viscosity.hpp); each cell's elastic law is cell_material[c]
/// (its region's, or its own). Names the first cell (in mesh order) whose law refuses its state.
template <int Dim>
AssemblyStatus assemble_per_cell(const P1Elements<Dim>& el, const std::vector<Region>& regions,
                                 const std::vector<int>& cell_region, const std::vector<const Material*>& cell_material,
                                 const History& history, const AssemblyRequest& q, Vector& R, double* K) {
    const Vector& u = *q.u;
    AssemblyStatus st;
    CellResponse<Dim> x;
    Mat3 S, Sv;
    Tensor4 C, Dv;
    StressPoint sp;
    sp.eigen_load = q.load;
    const int ncells = static_cast<int>(el.measure.size());
    for (int c = 0; c < ncells; ++c) {
        const Region& reg = regions[cell_region[c]];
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
        x.F = sp.F.topLeftCorner<Dim, Dim>();
        x.S = S.topLeftCorner<Dim, Dim>();
        if (K) x.D = voigt_tangent<Dim>(C);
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
            x.Sv = Sv.topLeftCorner<Dim, Dim>();
            if (K) x.Dv = voigt_tangent<Dim>(Dv);
        }
        add_cell<Dim>(el, c, x, viscous, q, R, K);
    }
    return st;
}

/// A symmetric Dim×Dim tensor from its Voigt components (cell_block.hpp order).
template <int Dim>
inline void from_voigt(const double* v, typename CellResponse<Dim>::MatD& M) {
    constexpr auto pairs = voigt_pairs<Dim>();
    for (int p = 0; p < P1Elements<Dim>::voigt; ++p) M(pairs[p][0], pairs[p][1]) = M(pairs[p][1], pairs[p][0]) = v[p];
}

/// The residual alone in 2D from the slots of evaluated blocks (the most frequent assembly: every
/// iteration with a reused Jacobian): add_cell's operations written out on the slot arrays, in
/// the same order, so the values are the same bit for bit.
inline void add_residuals_2d(const P1Elements<2>& el, const CellBlocks<2>& b, bool with_v, Vector& R) {
    double* r = R.data();
    const int ncells = static_cast<int>(el.measure.size());
    for (int c = 0; c < ncells; ++c) {
        const int s = b.cell_slot[c];
        const double* F = &b.F[4 * s];
        const double* S = &b.S[3 * s];  // S_xx, S_yy, S_xy
        // P = F S, P_iJ = F_i0 S_0J + F_i1 S_1J (first_piola<2>)
        const double P00 = F[0] * S[0] + F[1] * S[2], P01 = F[0] * S[2] + F[1] * S[1];
        const double P10 = F[2] * S[0] + F[3] * S[2], P11 = F[2] * S[2] + F[3] * S[1];
        const auto& g = el.grad[c];
        const double A = el.measure[c];
        double f[6];
        for (int a = 0; a < 3; ++a) {
            const double gx = g[a].x(), gy = g[a].y();
            f[2 * a] = A * (P00 * gx + P01 * gy);
            f[2 * a + 1] = A * (P10 * gx + P11 * gy);
        }
        if (with_v && b.cell_viscous[c]) {
            const double* V = &b.Sv[3 * s];
            for (int a = 0; a < 3; ++a) {
                const double gx = g[a].x(), gy = g[a].y();
                f[2 * a] += A * (V[0] * gx + V[2] * gy);
                f[2 * a + 1] += A * (V[2] * gx + V[1] * gy);
            }
        }
        const auto& dof = el.cell_dof[c];
        for (int p = 0; p < 6; ++p) r[dof[p]] += f[p];
    }
}

/// The same terms with the laws evaluated in blocks (fem/cell_blocks.hpp); the cells are then
/// added in mesh order from their slots. A law that refuses a state sends the whole assembly
/// to assemble_per_cell, so the message names the cell exactly as before.
template <int Dim>
AssemblyStatus assemble(const P1Elements<Dim>& el, CellBlocks<Dim>& blocks, const std::vector<Region>& regions,
                        const std::vector<int>& cell_region, const std::vector<const Material*>& cell_material,
                        const History& history, const AssemblyRequest& q, Vector& R, double* K) {
    if (!blocks.enabled() ||
        !evaluate_blocks<Dim>(el, blocks, history.committed, history.trial, *q.u, q.v, q.load, K != nullptr))
        return assemble_per_cell<Dim>(el, regions, cell_region, cell_material, history, q, R, K);
    if constexpr (Dim == 2)
        if (!K) {
            add_residuals_2d(el, blocks, q.v != nullptr, R);
            return {};
        }
    constexpr int nv = CellBlocks<Dim>::nv, nf = CellBlocks<Dim>::nf;
    using VoigtMap = Eigen::Map<const Eigen::Matrix<double, nv, nv, Eigen::RowMajor>>;
    CellResponse<Dim> x;
    const int ncells = static_cast<int>(el.measure.size());
    for (int c = 0; c < ncells; ++c) {
        const int s = blocks.cell_slot[c];
        const bool viscous = regions[cell_region[c]].viscosity && q.v;
        for (int i = 0; i < Dim; ++i)
            for (int J = 0; J < Dim; ++J) x.F(i, J) = blocks.F[nf * s + Dim * i + J];
        from_voigt<Dim>(&blocks.S[nv * s], x.S);
        if (viscous) from_voigt<Dim>(&blocks.Sv[nv * s], x.Sv);
        if (K) {
            x.D = VoigtMap(&blocks.C[nv * nv * s]);
            if (viscous) x.Dv = VoigtMap(&blocks.Dv[nv * nv * s]);
        }
        add_cell<Dim>(el, c, x, viscous, q, R, K);
    }
    return {};
}

}  // namespace vfsim::cells
