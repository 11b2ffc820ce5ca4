// Conformance checks of a SurfaceLaw (per-facet internal force and tangent).
//
// Facets: 6 random straight facets of length L ∈ [0.1, 1] mm (the M5 surface has 0.12–0.45 mm
// facets) at random orientations, with nodal displacements up to 5 % of L. Scale: K0 = max|K|
// at u = 0 (N/m²), so forces compare to K0·L (N/m).
#include "conform/checks.hpp"

namespace vfsim::conform {

namespace {

struct Sample {
    Facet f;
    Vec2 ua, ub;
};

std::vector<Sample> samples() {
    auto g = sample_generator();
    g.discard(7000);
    std::uniform_real_distribution<double> u(-1.0, 1.0), len(1e-4, 1e-3);
    std::vector<Sample> out;
    for (int k = 0; k < 6; ++k) {
        Sample s;
        const double L = len(g), a = 3.14159 * u(g);
        s.f.Xa = Vec2(5e-3 * u(g), 5e-3 * u(g));
        s.f.Xb = s.f.Xa + L * Vec2(std::cos(a), std::sin(a));
        s.f.normal = Vec2(std::sin(a), -std::cos(a));
        s.ua = 0.05 * L * Vec2(u(g), u(g));
        s.ub = 0.05 * L * Vec2(u(g), u(g));
        out.push_back(s);
    }
    return out;
}

}  // namespace

void check_surface_law(const TypeEntry& entry, const ParamValues& v, TypeReport& r) {
    const auto law = make_instance<SurfaceLaw>(entry, v);
    const SurfaceLaw& m = *law;
    auto& out = r.checks;
    const std::vector<Sample> all = samples();

    Vec4 r0;
    Mat4 K0 = Mat4::Constant(NAN);
    const Status s0 = m.facet_force(all[0].f, Vec2::Zero(), Vec2::Zero(), r0, &K0);
    double K = s0 == Status::ok ? K0.cwiseAbs().maxCoeff() : NAN;
    if (!std::isfinite(K) || K < 0) {
        out.push_back(row("tangent at u = 0 (scale)", "finite", s0 == Status::ok ? sci(K) : status_name(s0), false));
        return;
    }
    if (K == 0) K = 1.0;
    r.scale = "K0 = max|K(u = 0)| = " + sci(K) + " N/m^2, facets L = 0.1..1 mm";

    FdSummary fd;
    double translation = 0, invariance = 0, balance = 0;
    int bad = 0;
    auto g = sample_generator();
    g.discard(9000);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const Sample& s : all) {
        const double L = (s.f.Xb - s.f.Xa).norm();
        const double F = K * L;  // force scale (N/m)
        Vec4 res;
        Mat4 Kt;
        if (m.facet_force(s.f, s.ua, s.ub, res, &Kt) != Status::ok) {
            ++bad;
            continue;
        }
        for (int d = 0; d < 2; ++d) {
            Vec4 du(u(g), u(g), u(g), u(g));
            du *= 0.05 * L / du.norm();
            const auto f = [&](double h) -> Eigen::VectorXd {
                Vec4 rh;
                if (m.facet_force(s.f, s.ua + h * du.head<2>(), s.ub + h * du.tail<2>(), rh, nullptr) != Status::ok)
                    return Eigen::VectorXd::Constant(4, NAN);
                return rh;
            };
            fd.add(central_study(f, Kt * du, 1e-2, 1e-6), 1e-3 * K * 0.05 * L);
        }
        // rigid translation of both nodes: no force; and the force does not change under one
        const Vec2 c = 0.1 * L * Vec2(u(g), u(g));
        Vec4 rt, rs;
        const Status st = m.facet_force(s.f, c, c, rt, nullptr);
        translation = std::max(translation, st == Status::ok ? rt.cwiseAbs().maxCoeff() / F : INFINITY);
        const Status ss = m.facet_force(s.f, s.ua + c, s.ub + c, rs, nullptr);
        invariance = std::max(invariance, ss == Status::ok ? (rs - res).cwiseAbs().maxCoeff() / F : INFINITY);
        balance = std::max(balance, (res.head<2>() + res.tail<2>()).cwiseAbs().maxCoeff() / F);
    }
    if (bad) out.push_back(row("finite displacements evaluate", "Status::ok", std::to_string(bad) + " refused", false));
    fd.rows("tangent dr/du", out);
    out.push_back(row("rigid translation: zero force", "max|r| <= 1e-12 K0 L", sci(translation), translation <= 1e-12));
    out.push_back(row("force unchanged by a translation", "max|dr| <= 1e-10 K0 L", sci(invariance), invariance <= 1e-10));
    out.push_back(row("nodal forces balance (r_a + r_b = 0)", "<= 1e-12 K0 L", sci(balance), balance <= 1e-12));

    {
        Vec4 res;
        Mat4 Kt;
        const Vec2 nan2(NAN, 0.0);
        const int ok = (m.facet_force(all[0].f, nan2, Vec2::Zero(), res, &Kt) == Status::inadmissible) +
                       (m.facet_force(all[0].f, Vec2::Zero(), nan2, res, nullptr) == Status::inadmissible);
        out.push_back(row("NaN displacement -> Status::inadmissible", "all", std::to_string(ok) + "/2", ok == 2));
    }

    out.push_back(reentrancy_row([&] {
        std::vector<double> res;
        for (const Sample& s : all) {
            Vec4 rr = Vec4::Constant(NAN);
            Mat4 Kt = Mat4::Constant(NAN);
            res.push_back(static_cast<double>(m.facet_force(s.f, s.ua, s.ub, rr, &Kt)));
            res.insert(res.end(), rr.data(), rr.data() + 4);
            res.insert(res.end(), Kt.data(), Kt.data() + 16);
        }
        return res;
    }));
}

}  // namespace vfsim::conform
