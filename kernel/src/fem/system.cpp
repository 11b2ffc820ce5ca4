// Assembly of the residual and the exact tangent of every term (see system.hpp).
#include "fem/system.hpp"

#include <algorithm>
#include <map>

#include <vfsim/error.hpp>

namespace vfsim {

namespace {

// In-plane Voigt order (xx, yy, 2xy) → index into the 9×9 tensor storage (3*I+J).
constexpr int voigt_index[3] = {0, 4, 1};

Eigen::Matrix3d voigt_tangent(const Tensor4& C) {
    Eigen::Matrix3d D;
    for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) D(p, q) = C(voigt_index[p], voigt_index[q]);
    return D;
}

}  // namespace

System::System(Mesh mesh) : mesh_(std::move(mesh)) {
    const int nc = static_cast<int>(mesh_.triangles.size());
    cell_region_.assign(nc, -1);
    cell_area_.resize(nc);
    grad_.resize(nc);
    for (int c = 0; c < nc; ++c) {
        const auto& t = mesh_.triangles[c];
        const Vec2& x0 = mesh_.nodes[t[0]];
        const Vec2& x1 = mesh_.nodes[t[1]];
        const Vec2& x2 = mesh_.nodes[t[2]];
        const double A2 = (x1 - x0).x() * (x2 - x0).y() - (x1 - x0).y() * (x2 - x0).x();
        cell_area_[c] = 0.5 * A2;
        // ∇N_a = (rotated opposite edge) / 2A
        grad_[c][0] = Vec2(x1.y() - x2.y(), x2.x() - x1.x()) / A2;
        grad_[c][1] = Vec2(x2.y() - x0.y(), x0.x() - x2.x()) / A2;
        grad_[c][2] = Vec2(x0.y() - x1.y(), x1.x() - x0.x()) / A2;
    }
    constrained_.assign(num_dofs(), 0);
    build_facets();
}

void System::build_facets() {
    // Every boundary line of the file becomes a facet oriented with the solid on its left:
    // in a counter-clockwise triangle each edge i→i+1 has the interior on its left.
    std::map<std::pair<int, int>, std::pair<int, int>> edge_owner;  // (i→j) → (cell, local)
    for (int c = 0; c < static_cast<int>(mesh_.triangles.size()); ++c)
        for (int k = 0; k < 3; ++k)
            edge_owner[{mesh_.triangles[c][k], mesh_.triangles[c][(k + 1) % 3]}] = {c, k};
    facets_.resize(mesh_.lines.size());
    for (int f = 0; f < static_cast<int>(mesh_.lines.size()); ++f) {
        int p = mesh_.lines[f][0], q = mesh_.lines[f][1];
        OrientedFacet of;
        if (auto it = edge_owner.find({p, q}); it != edge_owner.end()) {
            of.a = p, of.b = q, of.cell = it->second.first;
        } else if (auto jt = edge_owner.find({q, p}); jt != edge_owner.end()) {
            of.a = q, of.b = p, of.cell = jt->second.first;
        } else {
            throw Error("mesh " + mesh_.source + ": line " + std::to_string(f + 1) + " (nodes " +
                        std::to_string(p + 1) + ", " + std::to_string(q + 1) +
                        ") is not an edge of any triangle");
        }
        Vec2 d = mesh_.nodes[of.b] - mesh_.nodes[of.a];
        of.length = d.norm();
        of.tangent = d / of.length;
        of.normal = Vec2(of.tangent.y(), -of.tangent.x());  // right of a→b = outward
        facets_[f] = of;
    }
}

void System::add_region(Region r) {
    for (int c : r.cells) {
        if (cell_region_[c] >= 0)
            throw Error("cell " + std::to_string(c + 1) + " belongs to region '" + regions_[cell_region_[c]].name +
                        "' and to region '" + r.name + "'");
        cell_region_[c] = static_cast<int>(regions_.size());
    }
    regions_.push_back(std::move(r));
}
void System::add_surface(SurfaceTerm s) { surfaces_.push_back(std::move(s)); }
void System::add_pressure(PressureTerm p) {
    p.nodal_pressure.resize(mesh_.nodes.size(), 0.0);
    pressures_.push_back(std::move(p));
}
void System::add_traction(TractionTerm t) {
    t.nodal_traction.resize(mesh_.nodes.size(), Vec2::Zero());
    tractions_.push_back(std::move(t));
}
void System::add_contact(ContactTerm c) {
    for (int f : c.facets) {
        c.nodes.push_back(facets_[f].a);
        c.nodes.push_back(facets_[f].b);
    }
    std::sort(c.nodes.begin(), c.nodes.end());
    c.nodes.erase(std::unique(c.nodes.begin(), c.nodes.end()), c.nodes.end());
    c.nodal_pressure.assign(mesh_.nodes.size(), 0.0);
    c.nodal_dp.assign(mesh_.nodes.size(), 0.0);
    contacts_.push_back(std::move(c));
}

void System::constrain(const std::vector<int>& nodes, std::array<bool, 2> comp) {
    for (int n : nodes)
        for (int i = 0; i < 2; ++i)
            if (comp[i]) constrained_[2 * n + i] = 1;
}

std::vector<int> System::facet_group(const std::string& name) const { return mesh_.facets_of(name); }

Mat3 System::deformation_gradient(int c, const Vector& u) const {
    Mat3 F = Mat3::Identity();
    const auto& t = mesh_.triangles[c];
    for (int a = 0; a < 3; ++a)
        for (int i = 0; i < 2; ++i)
            for (int J = 0; J < 2; ++J) F(i, J) += u[2 * t[a] + i] * grad_[c][a][J];
    return F;
}

Mat3 System::strain_rate(int c, const Vector& v) const {
    Mat3 L = Mat3::Zero();
    const auto& t = mesh_.triangles[c];
    for (int a = 0; a < 3; ++a)
        for (int i = 0; i < 2; ++i)
            for (int J = 0; J < 2; ++J) L(i, J) += v[2 * t[a] + i] * grad_[c][a][J];
    return 0.5 * (L + L.transpose());
}

void System::finalize() {
    for (int c = 0; c < static_cast<int>(cell_region_.size()); ++c)
        if (cell_region_[c] < 0)
            throw Error("mesh " + mesh_.source + ": triangle " + std::to_string(c + 1) +
                        " belongs to no [[region]] of the deck; every cell needs a material");
    const int n = num_dofs();
    std::vector<Eigen::Triplet<double, int>> trip;
    trip.reserve(36 * mesh_.triangles.size() + n);
    for (const auto& t : mesh_.triangles)
        for (int a = 0; a < 3; ++a)
            for (int i = 0; i < 2; ++i)
                for (int b = 0; b < 3; ++b)
                    for (int k = 0; k < 2; ++k) trip.emplace_back(2 * t[a] + i, 2 * t[b] + k, 0.0);
    for (int d = 0; d < n; ++d) trip.emplace_back(d, d, 0.0);  // unused nodes keep a diagonal
    pattern_.resize(n, n);
    pattern_.setFromTriplets(trip.begin(), trip.end());
    pattern_.makeCompressed();

    auto nz = [&](int row, int col) {
        const int* begin = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[col];
        const int* end = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[col + 1];
        const int* it = std::lower_bound(begin, end, row);
        return static_cast<int>(it - pattern_.innerIndexPtr());
    };
    cell_nz_.resize(mesh_.triangles.size());
    for (size_t c = 0; c < mesh_.triangles.size(); ++c) {
        const auto& t = mesh_.triangles[c];
        for (int p = 0; p < 6; ++p)
            for (int q = 0; q < 6; ++q) cell_nz_[c][6 * p + q] = nz(2 * t[p / 2] + p % 2, 2 * t[q / 2] + q % 2);
    }
    facet_nz_.resize(facets_.size());
    for (size_t f = 0; f < facets_.size(); ++f) {
        const int nodes[2] = {facets_[f].a, facets_[f].b};
        for (int p = 0; p < 4; ++p)
            for (int q = 0; q < 4; ++q)
                facet_nz_[f][4 * p + q] = nz(2 * nodes[p / 2] + p % 2, 2 * nodes[q / 2] + q % 2);
    }
    constrained_dofs_.clear();
    constrained_row_nz_.clear();
    constrained_diag_nz_.clear();
    for (int d = 0; d < n; ++d)
        if (constrained_[d]) {
            constrained_dofs_.push_back(d);
            constrained_diag_nz_.push_back(nz(d, d));
        }
    for (int col = 0; col < n; ++col)
        for (int k = pattern_.outerIndexPtr()[col]; k < pattern_.outerIndexPtr()[col + 1]; ++k)
            if (constrained_[pattern_.innerIndexPtr()[k]]) constrained_row_nz_.push_back(k);

    // Consistent P1 mass: M_e = ρ A/12 [[2,1,1],[1,2,1],[1,1,2]] ⊗ I₂ (no lumping).
    mass_ = pattern_;
    double* m = mass_.valuePtr();
    for (size_t c = 0; c < mesh_.triangles.size(); ++c) {
        const double rhoA = regions_[cell_region_[c]].density * cell_area_[c] / 12.0;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                for (int i = 0; i < 2; ++i) m[cell_nz_[c][6 * (2 * a + i) + (2 * b + i)]] += rhoA * (a == b ? 2 : 1);
    }
    finalized_ = true;
}

AssemblyStatus System::assemble(const AssemblyRequest& q, Vector& R, SparseMatrix* J) {
    if (!finalized_) throw Error("internal: System::assemble before finalize");
    const Vector& u = *q.u;
    R.setZero(num_dofs());
    double* K = nullptr;
    if (J) {
        J->coeffs().setZero();
        K = J->valuePtr();
    }
    AssemblyStatus st;

    // Inertia: the consistent mass matrix is constant.
    if (q.a) {
        // M is symmetric (bitwise: M_ij and M_ji sum the same element terms in the same order),
        // so Mᵀa is Ma; as a product with the transpose it is one dot product per row instead of
        // a scatter into R, which store-forwarding made the hottest loop of the assembly.
        R.noalias() += mass_.transpose() * (*q.a);
        if (K && q.c_a != 0) {
            const double* m = mass_.valuePtr();
            for (int k = 0; k < mass_.nonZeros(); ++k) K[k] += q.c_a * m[k];
        }
    }

    // Cells: elastic (total Lagrangian, P = F S) and viscous (small strain rate) stress.
    Eigen::Matrix<double, 6, 1> f;
    Eigen::Matrix<double, 6, 6> Ke;
    Eigen::Matrix<double, 3, 6> B, B0;
    Mat3 S, Sv;
    Tensor4 C, Dv;
    StressPoint sp;
    sp.eigen_load = q.load;
    for (int c = 0; c < static_cast<int>(mesh_.triangles.size()); ++c) {
        const Region& reg = regions_[cell_region_[c]];
        const auto& t = mesh_.triangles[c];
        const auto& g = grad_[c];
        const double A = cell_area_[c];
        sp.F = deformation_gradient(c, u);
        Status s = reg.material->stress(sp, S, K ? &C : nullptr);
        if (s != Status::ok || !S.allFinite()) {
            st.status = s != Status::ok ? s : Status::failed;
            st.where = "cell " + std::to_string(c + 1) + " (region " + reg.name + "): " + to_string(st.status);
            return st;
        }
        const Mat3 P = sp.F * S;
        for (int a = 0; a < 3; ++a)
            for (int i = 0; i < 2; ++i) f[2 * a + i] = A * (P(i, 0) * g[a].x() + P(i, 1) * g[a].y());
        const bool viscous = reg.viscosity && q.v;
        if (viscous) {
            s = reg.viscosity->stress(strain_rate(c, *q.v), Sv, K ? &Dv : nullptr);
            if (s != Status::ok) {
                st.status = s;
                st.where = "cell " + std::to_string(c + 1) + " (region " + reg.name + ", viscosity): " + to_string(s);
                return st;
            }
            for (int a = 0; a < 3; ++a)
                for (int i = 0; i < 2; ++i) f[2 * a + i] += A * (Sv(i, 0) * g[a].x() + Sv(i, 1) * g[a].y());
        }
        for (int p = 0; p < 6; ++p) R[2 * t[p / 2] + p % 2] += f[p];
        if (!K) continue;

        // Material stiffness A Bᵀ D B with B = ∂(E_xx, E_yy, 2E_xy)/∂u, plus geometric stiffness.
        const Mat3& F = sp.F;
        for (int a = 0; a < 3; ++a)
            for (int i = 0; i < 2; ++i) {
                const int col = 2 * a + i;
                B(0, col) = F(i, 0) * g[a].x();
                B(1, col) = F(i, 1) * g[a].y();
                B(2, col) = F(i, 0) * g[a].y() + F(i, 1) * g[a].x();
            }
        Ke.noalias() = A * B.transpose() * voigt_tangent(C) * B;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                const double sab = A * (g[a].x() * (S(0, 0) * g[b].x() + S(0, 1) * g[b].y()) +
                                        g[a].y() * (S(1, 0) * g[b].x() + S(1, 1) * g[b].y()));
                Ke(2 * a, 2 * b) += sab;
                Ke(2 * a + 1, 2 * b + 1) += sab;
            }
        if (viscous && q.c_v != 0) {
            B0.setZero();
            for (int a = 0; a < 3; ++a) {
                B0(0, 2 * a) = g[a].x();
                B0(1, 2 * a + 1) = g[a].y();
                B0(2, 2 * a) = g[a].y();
                B0(2, 2 * a + 1) = g[a].x();
            }
            Ke.noalias() += (q.c_v * A) * B0.transpose() * voigt_tangent(Dv) * B0;
        }
        const auto& map = cell_nz_[c];
        for (int k = 0; k < 36; ++k) K[map[k]] += Ke(k / 6, k % 6);
    }

    // Surface laws (e.g. a membrane) on facet groups.
    Vec4 rf;
    Mat4 Kf;
    for (const SurfaceTerm& term : surfaces_)
        for (int fi : term.facets) {
            const OrientedFacet& of = facets_[fi];
            Facet geo{mesh_.nodes[of.a], mesh_.nodes[of.b], of.normal};
            const Vec2 ua(u[2 * of.a], u[2 * of.a + 1]), ub(u[2 * of.b], u[2 * of.b + 1]);
            Status s = term.law->facet_force(geo, ua, ub, rf, K ? &Kf : nullptr);
            if (s != Status::ok) {
                st.status = s;
                st.where = "facet " + std::to_string(fi + 1) + " (surface " + term.name + "): " + to_string(s);
                return st;
            }
            R[2 * of.a] += rf[0], R[2 * of.a + 1] += rf[1], R[2 * of.b] += rf[2], R[2 * of.b + 1] += rf[3];
            if (K)
                for (int k = 0; k < 16; ++k) K[facet_nz_[fi][k]] += Kf(k / 4, k % 4);
        }

    // Follower pressure (Nanson): ∫ p J F⁻ᵀN dS over a straight facet = ℓ = (Δy, −Δx) in the
    // current configuration; nodal shares (2p_a + p_b)/6 and (p_a + 2p_b)/6.
    if (q.with_pressure)
        for (const PressureTerm& term : pressures_)
            for (int fi : term.facets) {
                const OrientedFacet& of = facets_[fi];
                const double pa = term.nodal_pressure[of.a], pb = term.nodal_pressure[of.b];
                if (pa == 0 && pb == 0) continue;
                const Vec2 d = mesh_.nodes[of.b] + Vec2(u[2 * of.b], u[2 * of.b + 1]) - mesh_.nodes[of.a] -
                               Vec2(u[2 * of.a], u[2 * of.a + 1]);
                const Vec2 ell(d.y(), -d.x());
                const double wa = (2 * pa + pb) / 6.0, wb = (pa + 2 * pb) / 6.0;
                R[2 * of.a] += wa * ell.x(), R[2 * of.a + 1] += wa * ell.y();
                R[2 * of.b] += wb * ell.x(), R[2 * of.b + 1] += wb * ell.y();
                if (!K) continue;
                // ∂ℓ/∂x_b = [[0, 1], [−1, 0]] = −∂ℓ/∂x_a
                const auto& map = facet_nz_[fi];
                const double w[2] = {wa, wb};
                for (int r = 0; r < 2; ++r)       // row node (a, b)
                    for (int s2 = 0; s2 < 2; ++s2) {  // column node (a, b)
                        const double sign = s2 == 1 ? 1.0 : -1.0;
                        K[map[4 * (2 * r + 0) + (2 * s2 + 1)]] += sign * w[r];
                        K[map[4 * (2 * r + 1) + (2 * s2 + 0)]] -= sign * w[r];
                    }
            }

    // Dead tractions: external, so they enter the residual with a minus sign.
    for (const TractionTerm& term : tractions_) {
        if (!term.active) continue;
        for (int fi : term.facets) {
            const OrientedFacet& of = facets_[fi];
            const Vec2& ta = term.nodal_traction[of.a];
            const Vec2& tb = term.nodal_traction[of.b];
            const Vec2 fa = q.load * of.length * (2 * ta + tb) / 6.0;
            const Vec2 fb = q.load * of.length * (ta + 2 * tb) / 6.0;
            R[2 * of.a] -= fa.x(), R[2 * of.a + 1] -= fa.y();
            R[2 * of.b] -= fb.x(), R[2 * of.b + 1] -= fb.y();
        }
    }

    // Contact against a rigid plane: the law's nodal pressures, P1 along facets, reference length.
    if (q.with_contact)
        for (ContactTerm& term : contacts_) {
            if (!std::isfinite(term.plane)) continue;
            for (int nd : term.nodes) {
                const double x_n = (mesh_.nodes[nd].x() + u[2 * nd]) * term.normal.x() +
                                   (mesh_.nodes[nd].y() + u[2 * nd + 1]) * term.normal.y();
                term.law->pressure(x_n - term.plane, term.nodal_pressure[nd], term.nodal_dp[nd]);
            }
            const Vec2& nc = term.normal;
            const Mat2 nn = nc * nc.transpose();
            for (int fi : term.facets) {
                const OrientedFacet& of = facets_[fi];
                const double pa = term.nodal_pressure[of.a], pb = term.nodal_pressure[of.b];
                if (pa == 0 && pb == 0 && term.nodal_dp[of.a] == 0 && term.nodal_dp[of.b] == 0) continue;
                const double L = of.length;
                const Vec2 fa = L * (2 * pa + pb) / 6.0 * nc, fb = L * (pa + 2 * pb) / 6.0 * nc;
                R[2 * of.a] += fa.x(), R[2 * of.a + 1] += fa.y();
                R[2 * of.b] += fb.x(), R[2 * of.b + 1] += fb.y();
                if (!K) continue;
                const double dp[2] = {term.nodal_dp[of.a], term.nodal_dp[of.b]};
                const auto& map = facet_nz_[fi];
                for (int r = 0; r < 2; ++r)
                    for (int s2 = 0; s2 < 2; ++s2) {
                        const double w = L * (r == s2 ? 1.0 / 3.0 : 1.0 / 6.0) * dp[s2];
                        for (int i = 0; i < 2; ++i)
                            for (int k = 0; k < 2; ++k) K[map[4 * (2 * r + i) + (2 * s2 + k)]] += w * nn(i, k);
                    }
            }
        }

    // Dirichlet u = 0: zero residual rows, identity rows in the tangent.
    for (int d : constrained_dofs_) R[d] = 0.0;
    if (K) {
        for (int k : constrained_row_nz_) K[k] = 0.0;
        for (int k : constrained_diag_nz_) K[k] = 1.0;
    }
    if (!R.allFinite()) {
        st.status = Status::failed;
        st.where = "the residual is not finite (NaN or Inf)";
    }
    return st;
}

}  // namespace vfsim
