// Conformance checks of a Viscosity (viscous Cauchy stress from the small strain rate ε̇).
//
// Scale: M_v = max|D(0)| (Pa·s), the largest entry of the rate tangent at zero rate, and the
// rate scale r0 = 100 1/s (vocal-fold strain rates are 10–1000 1/s), so stresses compare to
// M_v·r0 (Pa) and dissipation densities to M_v·r0² (W/m³). Rates: 100 random symmetric
// in-plane rates (zero z row and column, as the kernel passes them) and 100 full 3×3 ones,
// of magnitude up to 3·r0.
#include "conform/checks.hpp"

namespace vfsim::conform {

namespace {

Eigen::VectorXd flat(const Mat3& A) { return Eigen::Map<const Eigen::VectorXd>(A.data(), 9); }

Mat3 contract(const Tensor4& C, const Mat3& A) {
    Mat3 R = Mat3::Zero();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) R(i, j) += C(3 * i + j, 3 * k + l) * A(k, l);
    return R;
}

std::vector<Mat3> rates(double r0) {
    auto g = sample_generator();
    g.discard(3000);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Mat3> out;
    for (int k = 0; k < 200; ++k) {
        Mat3 a = Mat3::Zero();
        const int n = k < 100 ? 2 : 3;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) a(i, j) = u(g);
        out.push_back(3.0 * r0 * std::abs(u(g)) * 0.5 * (a + a.transpose()));
    }
    return out;
}

}  // namespace

void check_viscosity(const TypeEntry& entry, const ParamValues& v, TypeReport& r) {
    const auto law = make_instance<Viscosity>(entry, v);
    const Viscosity& m = *law;
    auto& out = r.checks;
    constexpr double r0 = 100.0;  // 1/s

    Mat3 sigma0 = Mat3::Constant(NAN);
    Tensor4 D0 = Tensor4::Constant(NAN);
    const Status s0 = m.stress(Mat3::Zero(), sigma0, &D0);
    double M = s0 == Status::ok ? D0.cwiseAbs().maxCoeff() : NAN;
    if (!std::isfinite(M) || M < 0) {
        out.push_back(
            row("rate tangent at zero rate (scale)", "finite", s0 == Status::ok ? sci(M) : status_name(s0), false));
        return;
    }
    const bool inviscid = M == 0;
    if (inviscid) M = 1.0;  // η = 0: compare with 1 Pa·s so the checks still mean something
    r.scale = "M_v = max|D(0)| = " + (inviscid ? std::string("0 (using 1)") : sci(M)) + " Pa*s, r0 = 100 1/s";

    const double zero = sigma0.cwiseAbs().maxCoeff();
    out.push_back(row("sigma_v = 0 at zero rate", "max|sigma| <= 1e-12 M_v r0", sci(zero / (M * r0)) + " M_v r0",
                      s0 == Status::ok && zero <= 1e-12 * M * r0));

    const std::vector<Mat3> all = rates(r0);
    double asym = 0, min_dissipation = INFINITY;
    int bad = 0;
    FdSummary fd;
    auto g = sample_generator();
    g.discard(5000);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t k = 0; k < all.size(); ++k) {
        const Mat3& rate = all[k];
        Mat3 sigma;
        Tensor4 D;
        if (m.stress(rate, sigma, &D) != Status::ok) {
            ++bad;
            continue;
        }
        asym = std::max(asym, (sigma - sigma.transpose()).cwiseAbs().maxCoeff() / (M * r0));
        min_dissipation = std::min(min_dissipation, (sigma.cwiseProduct(rate)).sum() / (M * r0 * r0));
        if (k % 20 == 0) {  // 10 tangent studies along random symmetric directions
            Mat3 d = Mat3::Zero();
            const int n = k < 100 ? 2 : 3;
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) d(i, j) = u(g);
            d = (0.5 * (d + d.transpose())).normalized() * r0;
            const auto f = [&](double h) -> Eigen::VectorXd {
                Mat3 s;
                if (m.stress(rate + h * d, s, nullptr) != Status::ok) return Eigen::VectorXd::Constant(9, NAN);
                return flat(s);
            };
            fd.add(central_study(f, flat(contract(D, d)), 1e-2, 1e-6), 1e-3 * M * r0);
        }
    }
    if (bad) out.push_back(row("finite rates evaluate", "Status::ok", std::to_string(bad) + " refused", false));
    out.push_back(row("sigma_v symmetric", "max|sigma - sigma^T| <= 1e-12 M_v r0", sci(asym), asym <= 1e-12));
    out.push_back(row("dissipation sigma_v : rate >= 0", "min >= -1e-12 M_v r0^2 (200 rates)", sci(min_dissipation),
                      min_dissipation >= -1e-12));
    fd.rows("rate tangent d(sigma_v)/d(rate)", out);

    check_viscosity_block(m, all, M, r0, out);

    {
        Mat3 nan_rate = Mat3::Zero();
        nan_rate(0, 1) = nan_rate(1, 0) = NAN;
        Mat3 s;
        Tensor4 D;
        const int ok = (m.stress(nan_rate, s, &D) == Status::inadmissible) +
                       (m.stress(nan_rate, s, nullptr) == Status::inadmissible);
        out.push_back(row("NaN rate -> Status::inadmissible", "all", std::to_string(ok) + "/2", ok == 2));
    }

    out.push_back(reentrancy_row([&] {
        std::vector<double> res;
        for (std::size_t k = 0; k < all.size(); k += 10) {
            Mat3 s = Mat3::Constant(NAN);
            Tensor4 D = Tensor4::Constant(NAN);
            res.push_back(static_cast<double>(m.stress(all[k], s, &D)));
            res.insert(res.end(), s.data(), s.data() + 9);
            res.insert(res.end(), D.data(), D.data() + 81);
        }
        return res;
    }));
}

}  // namespace vfsim::conform
