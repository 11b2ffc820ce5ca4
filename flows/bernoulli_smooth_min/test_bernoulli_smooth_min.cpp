// Tests of the smooth-minimum Bernoulli flow (models spec §2.2 with its corrections): the
// uniform channel's closed form, p → p_sup downstream for p_sup ≠ 0 (correction b), ζ_sep used
// for the cut-off (correction a), a closed channel staying finite (correction c), the
// convergence to the hard-minimum model (bernoulli_separation, r_sep = 1) as ζ → 0, and
// smoothness (central differences of q converge at second order).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

#include <vfsim/error.hpp>

#include "../bernoulli_separation/bernoulli_separation.hpp"
#include "../common/test_support.hpp"
#include "bernoulli_smooth_min.hpp"

using vfsim::Status;
using vfsim::Vec2;
using vfsim::laws::BernoulliSeparation;
using vfsim::laws::BernoulliSeparationParameters;
using vfsim::laws::BernoulliSmoothMin;
using vfsim::laws::BernoulliSmoothMinParameters;
using vfsim::laws::FlowSolution;
using vfsim::laws::testing::NullResults;
using vfsim::laws::testing::surface;
using vfsim::laws::testing::to3;
using vfsim::laws::testing::y_mid;

namespace {

constexpr double A_lb = 6e-5, p_sub = 300.0, rho = 1.2;

BernoulliSmoothMinParameters smooth(double zeta_min, double zeta_sep, double psup = 0.0) {
    BernoulliSmoothMinParameters p;
    p.p_sub = p_sub, p.p_sup = psup, p.rho_air = rho, p.zeta_min = zeta_min, p.zeta_sep = zeta_sep;
    p.channel.half_gap = vfsim::laws::testing::half_gap;
    p.channel.contact_offset = 0.5 * A_lb;
    return p;
}

/// Nodes along x (spacing 0.1 mm) at heights giving the widths A (m): the surface is not
/// straight, so s is the arc length, not x.
std::vector<Vec2> channel(const std::vector<double>& A) {
    std::vector<Vec2> x;
    for (std::size_t i = 0; i < A.size(); ++i) x.emplace_back(1e-4 * double(i), y_mid - 0.5 * A[i]);
    return x;
}

/// A converging–diverging glottis of n nodes, minimum 0.1 mm at ξ = 0.4 (off the node grid).
std::vector<double> glottis(int n) {
    std::vector<double> A;
    for (int i = 0; i < n; ++i) {
        const double xi = double(i) / (n - 1), d = (xi - 0.4) / 0.4;
        A.push_back(1e-4 + (xi < 0.4 ? 8e-4 : 4e-4) * d * d);
    }
    return A;
}

template <class Flow, class Par>
FlowSolution run(const Par& p, const std::vector<Vec2>& x) {
    Flow flow(p);
    NullResults sink;
    flow.setup(surface(x), sink);
    FlowSolution r;
    REQUIRE(flow.solve(to3(x), r) == Status::ok);
    return r;
}

FlowSolution hard(const std::vector<Vec2>& x, double psup = 0.0) {
    BernoulliSeparationParameters p;
    p.p_sub = p_sub, p.p_sup = psup, p.rho_air = rho, p.r_sep = 1.0;
    p.channel.half_gap = vfsim::laws::testing::half_gap;
    p.channel.contact_offset = 0.5 * A_lb;
    return run<BernoulliSeparation>(p, x);
}

}  // namespace

TEST_CASE("bernoulli_smooth_min: a uniform channel gives Ã = A0, s̃ at its middle, q = sqrt(2Δp/ρ)A0, p = 0",
          "[bernoulli_smooth_min]") {
    const std::vector<double> A(21, 3e-4);
    const std::vector<Vec2> x = channel(A);
    const FlowSolution r = run<BernoulliSmoothMin>(smooth(1e-5, 1e-5), x);
    CHECK(r.q == Approx(std::sqrt(2 * p_sub / rho) * 3e-4).epsilon(1e-12));
    for (double p : r.p) CHECK(std::abs(p) <= 1e-12 * p_sub);
    const vfsim::laws::SmoothMinimum m = vfsim::laws::smooth_minimum(
        A, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20}, 1e-5);
    CHECK(m.area == Approx(3e-4).epsilon(1e-14));
    CHECK(m.position == Approx(10.0).epsilon(1e-14));
    CHECK(r.i_sep == 10);
}

TEST_CASE("bernoulli_smooth_min: downstream the pressure tends to p_sup, not 0 (correction b)",
          "[bernoulli_smooth_min]") {
    const std::vector<Vec2> x = channel(glottis(41));
    const double psup = 80.0;
    const FlowSolution r = run<BernoulliSmoothMin>(smooth(1e-7, 1e-7, psup), x);
    REQUIRE(r.i_sep > 0);
    for (std::size_t i = static_cast<std::size_t>(r.i_sep) + 1; i < r.p.size(); ++i)
        CHECK(r.p[i] == Approx(psup).epsilon(1e-12));
    CHECK(r.p.front() > psup);
    CHECK(r.p.front() < p_sub);
}

TEST_CASE("bernoulli_smooth_min: the cut-off width is zeta_sep, not zeta_min (correction a)",
          "[bernoulli_smooth_min]") {
    const std::vector<Vec2> x = channel(glottis(41));
    // Same ζ_min (same Ã, s̃, q); a wide cut-off leaks Bernoulli pressure downstream, a narrow one does not.
    const FlowSolution narrow = run<BernoulliSmoothMin>(smooth(1e-6, 1e-8), x);
    const FlowSolution wide = run<BernoulliSmoothMin>(smooth(1e-6, 3e-4), x);
    CHECK(narrow.q == wide.q);
    const std::size_t k = static_cast<std::size_t>(narrow.i_sep) + 2;
    CHECK(std::abs(narrow.p[k]) < 1e-12 * p_sub);
    CHECK(std::abs(wide.p[k]) > 1e-3 * p_sub);
}

TEST_CASE("bernoulli_smooth_min: a closed channel stays finite through the area floor (correction c)",
          "[bernoulli_smooth_min]") {
    std::vector<double> A = glottis(41);
    A[16] = -2e-4;  // the fold through the symmetry plane at one node
    const FlowSolution r = run<BernoulliSmoothMin>(smooth(1e-6, 1e-6), channel(A));
    CHECK(std::isfinite(r.q));
    CHECK(r.q > 0);
    CHECK(r.q <= std::sqrt(2 * p_sub / rho) * (A_lb + 1e-6) * 1.0001);
    for (double p : r.p) CHECK(std::isfinite(p));
}

TEST_CASE("bernoulli_smooth_min: tends to the hard minimum (bernoulli_separation, r_sep = 1) as zeta -> 0",
          "[bernoulli_smooth_min]") {
    const std::vector<Vec2> x = channel(glottis(61));
    const FlowSolution h = hard(x);
    double previous = INFINITY;
    std::printf("smooth-min -> hard-min (61-node glottis, min A = 0.1 mm):\n");
    for (double zeta : {1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8}) {
        const FlowSolution s = run<BernoulliSmoothMin>(smooth(zeta, zeta), x);
        double p_err = 0;
        for (std::size_t i = 0; i < x.size(); ++i) p_err = std::max(p_err, std::abs(s.p[i] - h.p[i]) / p_sub);
        const double q_err = std::abs(s.q - h.q) / h.q;
        std::printf("  zeta = %.0e m: |q - q_hard|/q_hard = %.3e, max|p - p_hard|/p_sub = %.3e\n", zeta, q_err, p_err);
        const double err = std::max(q_err, p_err);
        CHECK(err < previous);
        previous = err;
        if (zeta <= 1e-7) CHECK(s.i_sep == h.i_sep);
    }
    CHECK(previous < 1e-12);
}

TEST_CASE("bernoulli_smooth_min: q is smooth in the node heights (central differences converge at order 2)",
          "[bernoulli_smooth_min]") {
    std::vector<Vec2> x = channel(glottis(41));
    BernoulliSmoothMin flow(smooth(2e-5, 2e-5));
    NullResults sink;
    flow.setup(surface(x), sink);
    const auto q_at = [&](int k, double dy) {
        std::vector<Vec2> y = x;
        y[k].y() += dy;
        FlowSolution r;
        REQUIRE(flow.solve(to3(y), r) == Status::ok);
        return r.q;
    };
    for (int k : {15, 16, 17}) {
        const double h = 4e-6;
        const double d1 = (q_at(k, h) - q_at(k, -h)) / (2 * h), d2 = (q_at(k, h / 2) - q_at(k, -h / 2)) / h,
                     d4 = (q_at(k, h / 4) - q_at(k, -h / 4)) / (h / 2);
        const double order = std::log2(std::abs(d1 - d2) / std::abs(d2 - d4));
        INFO("node " << k << ": dq/dy " << d4 << ", FD order " << order);
        CHECK(std::abs(d4) > 0);
        CHECK(order > 1.7);
    }
}

TEST_CASE("bernoulli_smooth_min: bad parameters are refused", "[bernoulli_smooth_min]") {
    CHECK_THROWS_AS(BernoulliSmoothMin(smooth(0.0, 1e-6)), vfsim::Error);
    CHECK_THROWS_AS(BernoulliSmoothMin(smooth(1e-6, -1.0)), vfsim::Error);
}
