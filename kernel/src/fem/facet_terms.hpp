#pragma once
// Facet terms of the residual and tangent on the boundary facets of a P1 mesh of dimension
// Dim (2: lines, 3: triangles). Nodal fields (pressure, traction, contact pressure) are P1 over
// a facet, so with the facet's measure A and its P1 mass ∫ N_a N_b = A (1 + δ_ab)/((Dim)(Dim+1)):
//
//   surface law   r, K from the plugin, scattered
//   pressure      f_a = Σ_b M_ab p_b · a(x),  a = current area vector: (Δy, −Δx) of a line,
//                 ½ (x_b − x_a) × (x_c − x_a) of a triangle; exact tangent ∂a/∂x
//   traction      f_a = −load · A0 Σ_b M_ab t_b (external: minus in the residual)
//   contact       f_a = A0 Σ_b M_ab p_c(δ_b) n,  δ = x·n − plane, K_ab = A0 M_ab p_c'(δ_b) n⊗n
//
// (M_ab here per unit measure). In 2D the operation order is that of the earlier line-only
// kernel, so 2D results are unchanged bit for bit. Included by fem/system.cpp only.
#include <cstdio>
#include <string>

#include "fem/system.hpp"

namespace vfsim::facets {

/// Node k's current position X_k + u_k of a facet (m).
template <int Dim>
inline Eigen::Matrix<double, Dim, 1> current(const Mesh& mesh, const DofMap& dofs, const Vector& u, int node) {
    return mesh.nodes[node].head<Dim>() + dofs.node_block<Dim>(u, node);
}

/// Surface laws on their facet groups: one block call per group when the law has the block
/// interface (vfsim::SurfaceBlock), else one call per facet; both scatter facet by facet in the
/// group's order, so the sums are the same. A block that refuses a facet sends its group to the
/// per-facet calls, which name the facet.
template <int Dim>
AssemblyStatus surfaces(const P1Elements<Dim>& el, const std::vector<SurfaceTerm>& terms,
                        const std::vector<Facet>& geometry, SurfaceScratch& w, const Vector& u, Vector& R, double* K) {
    constexpr int nd = P1Elements<Dim>::facet_dofs;
    AssemblyStatus st;
    FacetVector uf = FacetVector::Zero(), rf;
    FacetMatrix Kf;
    for (const SurfaceTerm& term : terms) {
        if (term.block) {
            const int n = static_cast<int>(term.facets.size());
            for (int k = 0; k < n; ++k) {
                const auto& dof = el.facet_dof[term.facets[k]];
                for (int p = 0; p < nd; ++p) w.u[nd * k + p] = u[dof[p]];
            }
            double* Kb = K ? w.K.data() : nullptr;
            if (term.block->facet_forces(n, term.geometry.data(), w.u.data(), w.r.data(), Kb) == Status::ok) {
                for (int k = 0; k < n; ++k) {
                    const int fi = term.facets[k];
                    const auto& dof = el.facet_dof[fi];
                    for (int p = 0; p < nd; ++p) R[dof[p]] += w.r[nd * k + p];
                    if (K)
                        for (int q = 0; q < nd * nd; ++q) K[el.facet_nz[fi][q]] += Kb[nd * nd * k + q];
                }
                continue;
            }
        }
        for (int fi : term.facets) {
            const auto& dof = el.facet_dof[fi];
            for (int k = 0; k < nd; ++k) uf[k] = u[dof[k]];
            Status s = term.law->facet_force(geometry[fi], uf, rf, K ? &Kf : nullptr);
            if (s != Status::ok) {
                st.status = s;
                st.where = "facet " + std::to_string(fi + 1) + " (surface " + term.name + ", law " +
                           (term.law_type.empty() ? std::string("?") : term.law_type) + "): " + to_string(s);
                return st;
            }
            for (int k = 0; k < nd; ++k) R[dof[k]] += rf[k];
            if (K)
                for (int k = 0; k < nd * nd; ++k) K[el.facet_nz[fi][k]] += Kf(k / nd, k % nd);
        }
    }
    return st;
}

/// ½ skew(v): the matrix of δ ↦ ½ v × δ.
inline Mat3 half_skew(const Vec3& v) {
    Mat3 W;
    W << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return 0.5 * W;
}

/// Follower pressure (Nanson): ∫ p J F⁻ᵀN dA over a flat facet is the current area vector
/// times the P1 shares of p.
template <int Dim>
void pressures(const P1Elements<Dim>& el, const std::vector<OrientedFacet>& facets, const Mesh& mesh,
               const DofMap& dofs, const std::vector<PressureTerm>& terms, const Vector& u, Vector& R, double* K) {
    for (const PressureTerm& term : terms)
        for (int fi : term.facets) {
            const OrientedFacet& of = facets[fi];
            const auto& dof = el.facet_dof[fi];
            const auto& map = el.facet_nz[fi];
            if constexpr (Dim == 2) {
                // ℓ = (Δy, −Δx) in the current configuration; nodal shares (2p_a + p_b)/6 and (p_a + 2p_b)/6.
                const double pa = term.nodal_pressure[of.a], pb = term.nodal_pressure[of.b];
                if (pa == 0 && pb == 0) continue;
                const Vec2 d =
                    current<2>(mesh, dofs, u, of.b) - mesh.nodes[of.a].head<2>() - dofs.node_block<2>(u, of.a);
                const Vec2 ell(d.y(), -d.x());
                const double wa = (2 * pa + pb) / 6.0, wb = (pa + 2 * pb) / 6.0;
                R[dof[0]] += wa * ell.x(), R[dof[1]] += wa * ell.y();
                R[dof[2]] += wb * ell.x(), R[dof[3]] += wb * ell.y();
                if (!K) continue;
                // ∂ℓ/∂x_b = [[0, 1], [−1, 0]] = −∂ℓ/∂x_a
                const double w[2] = {wa, wb};
                for (int r = 0; r < 2; ++r)           // row node (a, b)
                    for (int s2 = 0; s2 < 2; ++s2) {  // column node (a, b)
                        const double sign = s2 == 1 ? 1.0 : -1.0;
                        K[map[4 * (2 * r + 0) + (2 * s2 + 1)]] += sign * w[r];
                        K[map[4 * (2 * r + 1) + (2 * s2 + 0)]] -= sign * w[r];
                    }
            } else {
                const int n[3] = {of.a, of.b, of.c};
                const double p[3] = {term.nodal_pressure[n[0]], term.nodal_pressure[n[1]], term.nodal_pressure[n[2]]};
                if (p[0] == 0 && p[1] == 0 && p[2] == 0) continue;
                Vec3 x[3];
                for (int k = 0; k < 3; ++k) x[k] = current<3>(mesh, dofs, u, n[k]);
                const Vec3 area = 0.5 * (x[1] - x[0]).cross(x[2] - x[0]);  // current area vector (m²)
                const double psum = p[0] + p[1] + p[2];
                double w[3];
                for (int k = 0; k < 3; ++k) w[k] = (psum + p[k]) / 12.0;  // ∫ N_k p dA / area
                for (int r = 0; r < 3; ++r)
                    for (int i = 0; i < 3; ++i) R[dof[3 * r + i]] += w[r] * area[i];
                if (!K) continue;
                // ∂area/∂x_k = ½ skew(x_{k+2} − x_{k+1}) (indices mod 3)
                for (int s2 = 0; s2 < 3; ++s2) {
                    const Mat3 dA = half_skew(x[(s2 + 2) % 3] - x[(s2 + 1) % 3]);
                    for (int r = 0; r < 3; ++r)
                        for (int i = 0; i < 3; ++i)
                            for (int k = 0; k < 3; ++k) K[map[9 * (3 * r + i) + (3 * s2 + k)]] += w[r] * dA(i, k);
                }
            }
        }
}

/// Dead tractions: external, so they enter the residual with a minus sign.
template <int Dim>
void tractions(const P1Elements<Dim>& el, const std::vector<OrientedFacet>& facets,
               const std::vector<TractionTerm>& terms, double load, Vector& R) {
    for (const TractionTerm& term : terms) {
        if (!term.active) continue;
        for (int fi : term.facets) {
            const OrientedFacet& of = facets[fi];
            const auto& dof = el.facet_dof[fi];
            if constexpr (Dim == 2) {
                const Vec2 ta = term.nodal_traction[of.a].head<2>();
                const Vec2 tb = term.nodal_traction[of.b].head<2>();
                const Vec2 fa = load * of.measure * (2 * ta + tb) / 6.0;
                const Vec2 fb = load * of.measure * (ta + 2 * tb) / 6.0;
                R[dof[0]] -= fa.x(), R[dof[1]] -= fa.y();
                R[dof[2]] -= fb.x(), R[dof[3]] -= fb.y();
            } else {
                const Vec3& ta = term.nodal_traction[of.a];
                const Vec3& tb = term.nodal_traction[of.b];
                const Vec3& tc = term.nodal_traction[of.c];
                const Vec3 sum = ta + tb + tc;
                const Vec3 f[3] = {load * of.measure * (sum + ta) / 12.0, load * of.measure * (sum + tb) / 12.0,
                                   load * of.measure * (sum + tc) / 12.0};
                for (int r = 0; r < 3; ++r)
                    for (int i = 0; i < 3; ++i) R[dof[3 * r + i]] -= f[r][i];
            }
        }
    }
}

/// Contact against a rigid plane: the contact law's nodal pressures, P1 over the reference facets.
/// A law's p_c(δ) that is not finite or negative (the contract of contact.hpp) is reported with
/// the node, the block and the law, before it can reach the residual and be blamed elsewhere.
template <int Dim>
AssemblyStatus contacts(const P1Elements<Dim>& el, const std::vector<OrientedFacet>& facets, const Mesh& mesh,
                        const DofMap& dofs, std::vector<ContactTerm>& terms, const Vector& u, Vector& R, double* K) {
    AssemblyStatus st;
    for (ContactTerm& term : terms) {
        if (!std::isfinite(term.plane)) continue;
        const Vec3& nc = term.normal;
        for (int nd : term.nodes) {
            const Vec3& X = mesh.nodes[nd];
            double x_n = (X.x() + u[dofs.dof(nd, 0)]) * nc.x() + (X.y() + u[dofs.dof(nd, 1)]) * nc.y();
            if constexpr (Dim == 3) x_n += (X.z() + u[dofs.dof(nd, 2)]) * nc.z();
            const double delta = x_n - term.plane;
            double& p = term.nodal_pressure[nd];
            double& dp = term.nodal_dp[nd];
            term.law->pressure(delta, p, dp);
            if (!std::isfinite(p) || !std::isfinite(dp) || p < 0) {
                if (!std::isfinite(delta)) {
                    st.status = Status::inadmissible;
                    st.where = "node " + std::to_string(nd + 1) + " (" + term.block + " " + term.law_type +
                               " on facets " + term.name + "): the position is not finite";
                } else {
                    st.status = Status::failed;
                    char got[160];
                    std::snprintf(got, sizeof got, "p_c = %.6g Pa, dp_c/dδ = %.6g Pa/m at δ = %.6g m", p, dp, delta);
                    st.where = "node " + std::to_string(nd + 1) + " (" + term.block + " " + term.law_type +
                               " on facets " + term.name + "): the contact law returned " + got +
                               (p < 0 ? " (a contact pressure must be >= 0)" : " (not finite)");
                }
                p = dp = 0;
                return st;
            }
        }
        const Mat3 nn = nc * nc.transpose();
        for (int fi : term.facets) {
            const OrientedFacet& of = facets[fi];
            const auto& dof = el.facet_dof[fi];
            const auto& map = el.facet_nz[fi];
            if constexpr (Dim == 2) {
                const double pa = term.nodal_pressure[of.a], pb = term.nodal_pressure[of.b];
                if (pa == 0 && pb == 0 && term.nodal_dp[of.a] == 0 && term.nodal_dp[of.b] == 0) continue;
                const double L = of.measure;
                const Vec2 n2 = nc.head<2>();
                const Vec2 fa = L * (2 * pa + pb) / 6.0 * n2, fb = L * (pa + 2 * pb) / 6.0 * n2;
                R[dof[0]] += fa.x(), R[dof[1]] += fa.y();
                R[dof[2]] += fb.x(), R[dof[3]] += fb.y();
                if (!K) continue;
                const double dp[2] = {term.nodal_dp[of.a], term.nodal_dp[of.b]};
                for (int r = 0; r < 2; ++r)
                    for (int s2 = 0; s2 < 2; ++s2) {
                        const double w = L * (r == s2 ? 1.0 / 3.0 : 1.0 / 6.0) * dp[s2];
                        for (int i = 0; i < 2; ++i)
                            for (int k = 0; k < 2; ++k) K[map[4 * (2 * r + i) + (2 * s2 + k)]] += w * nn(i, k);
                    }
            } else {
                const int n[3] = {of.a, of.b, of.c};
                const double p[3] = {term.nodal_pressure[n[0]], term.nodal_pressure[n[1]], term.nodal_pressure[n[2]]};
                const double dp[3] = {term.nodal_dp[n[0]], term.nodal_dp[n[1]], term.nodal_dp[n[2]]};
                if (p[0] == 0 && p[1] == 0 && p[2] == 0 && dp[0] == 0 && dp[1] == 0 && dp[2] == 0) continue;
                const double A = of.measure;
                const double psum = p[0] + p[1] + p[2];
                for (int r = 0; r < 3; ++r) {
                    const double share = A * (psum + p[r]) / 12.0;
                    for (int i = 0; i < 3; ++i) R[dof[3 * r + i]] += share * nc[i];
                }
                if (!K) continue;
                for (int r = 0; r < 3; ++r)
                    for (int s2 = 0; s2 < 3; ++s2) {
                        const double w = A * (r == s2 ? 1.0 / 6.0 : 1.0 / 12.0) * dp[s2];
                        for (int i = 0; i < 3; ++i)
                            for (int k = 0; k < 3; ++k) K[map[9 * (3 * r + i) + (3 * s2 + k)]] += w * nn(i, k);
                    }
            }
        }
    }
    return st;
}

}  // namespace vfsim::facets
