// Conformance checks of a SurfaceLaw (per-facet internal force and tangent), in each space
// dimension the law handles (SurfaceLaw::handles_dimension).
//
// 2D facets: 6 random straight lines of length L ∈ [0.1, 1] mm (the M5 surface has 0.12–0.45 mm
// facets) at random orientations. 3D facets: 6 random triangles with two edges of length
// L ∈ [0.1, 1] mm, at random orientations and shapes. Nodal displacements up to 5 % of L.
// Scale: K0 = max|K| at u = 0 (N/m² in 2D, N/m in 3D), so forces compare to K0·L. The rows of
// the 3D checks start with "3D facets: ".
#include "conform/checks.hpp"

#include <Eigen/Geometry>

namespace vfsim::conform {

namespace {

struct Sample {
    Facet f;
    FacetVector u = FacetVector::Zero();
    double L = 0;  ///< size of the facet (m)
};

std::vector<Sample> samples_2d() {
    auto g = sample_generator();
    g.discard(7000);
    std::uniform_real_distribution<double> u(-1.0, 1.0), len(1e-4, 1e-3);
    std::vector<Sample> out;
    for (int k = 0; k < 6; ++k) {
        Sample s;
        const double L = len(g), a = 3.14159 * u(g);
        const Vec2 Xa = Vec2(5e-3 * u(g), 5e-3 * u(g));
        const Vec2 Xb = Xa + L * Vec2(std::cos(a), std::sin(a));
        s.f.dim = 2;
        s.f.X[0] = Vec3(Xa.x(), Xa.y(), 0.0);
        s.f.X[1] = Vec3(Xb.x(), Xb.y(), 0.0);
        s.f.normal = Vec3(std::sin(a), -std::cos(a), 0.0);
        const Vec2 ua = 0.05 * L * Vec2(u(g), u(g));
        const Vec2 ub = 0.05 * L * Vec2(u(g), u(g));
        s.u.head<4>() << ua, ub;
        s.L = L;
        out.push_back(s);
    }
    return out;
}

std::vector<Sample> samples_3d() {
    auto g = sample_generator();
    g.discard(8000);
    std::uniform_real_distribution<double> u(-1.0, 1.0), len(1e-4, 1e-3), angle(0.5, 2.5);
    std::vector<Sample> out;
    for (int k = 0; k < 6; ++k) {
        Sample s;
        const double L = len(g), Lc = len(g), opening = angle(g);
        // A random rotation of a triangle in the xy plane (edges L and Lc, angle `opening`).
        Vec3 axis;
        for (int i = 0; i < 3; ++i) axis[i] = u(g);
        const Mat3 Q = Eigen::AngleAxisd(3.14159 * u(g), axis.normalized()).toRotationMatrix();
        Vec3 X0;
        for (int i = 0; i < 3; ++i) X0[i] = 5e-3 * u(g);
        s.f.dim = 3;
        s.f.X[0] = X0;
        s.f.X[1] = X0 + Q * Vec3(L, 0, 0);
        s.f.X[2] = X0 + Q * Vec3(Lc * std::cos(opening), Lc * std::sin(opening), 0);
        s.f.normal = Q * Vec3(0, 0, 1);
        for (int i = 0; i < 9; ++i) s.u[i] = 0.05 * L * u(g);
        s.L = L;
        out.push_back(s);
    }
    return out;
}

/// The block interface (ABI 2.5) against facet_force() on the samples, bit for bit, with and
/// without tangents, and a NaN displacement in the last facet refused.
void check_block(const SurfaceLaw& m, const SurfaceBlock& block, const std::vector<Sample>& all,
                 const std::string& prefix, std::vector<CheckResult>& out) {
    const int n = all[0].f.size(), count = static_cast<int>(all.size());
    std::vector<Facet> f;
    std::vector<double> u, r(static_cast<size_t>(count) * n, NAN), r_only(r.size(), NAN), K(r.size() * n, NAN);
    for (const Sample& s : all) {
        f.push_back(s.f);
        u.insert(u.end(), s.u.data(), s.u.data() + n);
    }
    const Status st = block.facet_forces(count, f.data(), u.data(), r.data(), K.data());
    const Status st_r = block.facet_forces(count, f.data(), u.data(), r_only.data(), nullptr);
    int differ = 0;
    for (int k = 0; k < count; ++k) {
        FacetVector rk;
        FacetMatrix Kk;
        if (m.facet_force(all[k].f, all[k].u, rk, &Kk) != Status::ok) {
            ++differ;
            continue;
        }
        for (int p = 0; p < n; ++p) {
            differ += rk[p] != r[n * k + p] || rk[p] != r_only[n * k + p];
            for (int q = 0; q < n; ++q) differ += Kk(p, q) != K[n * n * k + n * p + q];
        }
    }
    out.push_back(row(prefix + "block facet_forces() = facet_force() per facet, bit for bit (r, K; r alone)",
                      "Status::ok, 0 entries differ",
                      st != Status::ok || st_r != Status::ok ? status_name(st != Status::ok ? st : st_r)
                                                             : std::to_string(differ) + " differ",
                      st == Status::ok && st_r == Status::ok && differ == 0));
    u[static_cast<size_t>(n) * (count - 1)] = NAN;
    const Status bad = block.facet_forces(count, f.data(), u.data(), r.data(), nullptr);
    out.push_back(row(prefix + "block: NaN displacement in the last facet -> Status::inadmissible", "inadmissible",
                      status_name(bad), bad == Status::inadmissible));
}

void check_dimension(const SurfaceLaw& m, const std::vector<Sample>& all, const std::string& prefix, TypeReport& r) {
    auto& out = r.checks;
    const int n = all[0].f.size();
    const int nodes = all[0].f.nodes();
    const int dim = all[0].f.dim;

    FacetVector r0;
    FacetMatrix K0 = FacetMatrix::Constant(NAN);
    const Status s0 = m.facet_force(all[0].f, FacetVector::Zero(), r0, &K0);
    double K = s0 == Status::ok ? K0.topLeftCorner(n, n).cwiseAbs().maxCoeff() : NAN;
    if (!std::isfinite(K) || K < 0) {
        out.push_back(
            row(prefix + "tangent at u = 0 (scale)", "finite", s0 == Status::ok ? sci(K) : status_name(s0), false));
        return;
    }
    if (K == 0) K = 1.0;
    const std::string scale = prefix.empty() ? "K0 = max|K(u = 0)| = " + sci(K) + " N/m^2, facets L = 0.1..1 mm"
                                             : "3D: K0 = " + sci(K) + " N/m, triangles of sides 0.1..1 mm";
    r.scale = r.scale.empty() ? scale : r.scale + "; " + scale;

    FdSummary fd;
    double translation = 0, invariance = 0, balance = 0;
    int bad = 0;
    auto g = sample_generator();
    g.discard(dim == 2 ? 9000 : 10000);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const Sample& s : all) {
        const double L = s.L;
        const double F = K * L;  // force scale (N/m in 2D, N in 3D)
        FacetVector res;
        FacetMatrix Kt;
        if (m.facet_force(s.f, s.u, res, &Kt) != Status::ok) {
            ++bad;
            continue;
        }
        for (int d = 0; d < 2; ++d) {
            FacetVector du = FacetVector::Zero();
            for (int i = 0; i < n; ++i) du[i] = u(g);
            du *= 0.05 * L / du.norm();
            const auto f = [&](double h) -> Eigen::VectorXd {
                FacetVector rh;
                if (m.facet_force(s.f, s.u + h * du, rh, nullptr) != Status::ok)
                    return Eigen::VectorXd::Constant(n, NAN);
                return rh.head(n);
            };
            const Eigen::VectorXd Kdu = Kt.topLeftCorner(n, n) * du.head(n);
            fd.add(central_study(f, Kdu, 1e-2, 1e-6), 1e-3 * K * 0.05 * L);
        }
        // rigid translation of every node: no force; and the force does not change under one
        Vec3 c = Vec3::Zero();
        for (int i = 0; i < dim; ++i) c[i] = 0.1 * L * u(g);
        FacetVector shift = FacetVector::Zero();
        for (int a = 0; a < nodes; ++a) shift.segment(dim * a, dim) = c.head(dim);
        FacetVector rt, rs;
        const Status st = m.facet_force(s.f, shift, rt, nullptr);
        translation = std::max(translation, st == Status::ok ? rt.head(n).cwiseAbs().maxCoeff() / F : INFINITY);
        const Status ss = m.facet_force(s.f, s.u + shift, rs, nullptr);
        invariance =
            std::max(invariance, ss == Status::ok ? (rs.head(n) - res.head(n)).cwiseAbs().maxCoeff() / F : INFINITY);
        Eigen::VectorXd sum = Eigen::VectorXd::Zero(dim);
        for (int a = 0; a < nodes; ++a) sum += res.segment(dim * a, dim);
        balance = std::max(balance, sum.cwiseAbs().maxCoeff() / F);
    }
    const std::string all_nodes = dim == 2 ? "r_a + r_b = 0" : "r_a + r_b + r_c = 0";
    if (bad)
        out.push_back(
            row(prefix + "finite displacements evaluate", "Status::ok", std::to_string(bad) + " refused", false));
    fd.rows(prefix + "tangent dr/du", out);
    out.push_back(
        row(prefix + "rigid translation: zero force", "max|r| <= 1e-12 K0 L", sci(translation), translation <= 1e-12));
    out.push_back(row(prefix + "force unchanged by a translation", "max|dr| <= 1e-10 K0 L", sci(invariance),
                      invariance <= 1e-10));
    out.push_back(
        row(prefix + "nodal forces balance (" + all_nodes + ")", "<= 1e-12 K0 L", sci(balance), balance <= 1e-12));

    {
        FacetVector res;
        FacetMatrix Kt;
        int ok = 0;
        for (int a = 0; a < nodes; ++a) {
            FacetVector bad_u = FacetVector::Zero();
            bad_u[dim * a] = NAN;
            ok += m.facet_force(all[0].f, bad_u, res, a == 0 ? &Kt : nullptr) == Status::inadmissible;
        }
        out.push_back(row(prefix + "NaN displacement -> Status::inadmissible", "all",
                          std::to_string(ok) + "/" + std::to_string(nodes), ok == nodes));
    }

    CheckResult reentrant = reentrancy_row([&] {
        std::vector<double> res;
        for (const Sample& s : all) {
            FacetVector rr = FacetVector::Constant(NAN);
            FacetMatrix Kt = FacetMatrix::Constant(NAN);
            res.push_back(static_cast<double>(m.facet_force(s.f, s.u, rr, &Kt)));
            res.insert(res.end(), rr.data(), rr.data() + n);
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) res.push_back(Kt(i, j));
        }
        return res;
    });
    reentrant.name = prefix + reentrant.name;
    out.push_back(reentrant);
    if (const auto* block = dynamic_cast<const SurfaceBlock*>(&m)) check_block(m, *block, all, prefix, out);
}

}  // namespace

void check_surface_law(const TypeEntry& entry, const ParamValues& v, TypeReport& r) {
    const auto law = make_instance<SurfaceLaw>(entry, v);
    const SurfaceLaw& m = *law;
    const bool two = m.handles_dimension(2), three = m.handles_dimension(3);
    if (!two && !three) {
        r.checks.push_back(row("handles 2D or 3D facets", "handles_dimension(2) or (3)", "neither", false));
        return;
    }
    if (two) check_dimension(m, samples_2d(), "", r);
    if (three) check_dimension(m, samples_3d(), "3D facets: ", r);
}

}  // namespace vfsim::conform
