// Tests of the cubic penalty contact law (physics-spec §3.2(f), Appendix A1/A6, Appendix B).
//
// Tolerances: exact zeros are compared exactly; values to 1e-14 relative (a few roundings of
// k·δ³); the tangent uses the criteria of tests/support/fd.hpp; fitted exponents of exact
// power laws to 1e-6 (round-off moves a least-squares log-slope over six decades by ~1e-16).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <vfsim/error.hpp>

#include "../../tests/support/fd.hpp"
#include "cubic_penalty.hpp"

using vfsim::laws::CubicPenalty;

namespace {

constexpr double k_ref = 1e20;  // Pa/m³: the reference's 1e15 dyn/cm² per cm³ in SI

double p_of(const CubicPenalty& c, double d) {
    double p = NAN, dp = NAN;
    c.pressure(d, p, dp);
    return p;
}
double dp_of(const CubicPenalty& c, double d) {
    double p = NAN, dp = NAN;
    c.pressure(d, p, dp);
    return dp;
}

}  // namespace

TEST_CASE("cubic_penalty: zero for penetration <= 0", "[cubic_penalty]") {
    const CubicPenalty c(k_ref);
    for (const double d : {0.0, -0.0, -1e-12, -1e-6, -1e-3, -1.0, -HUGE_VAL}) {
        CAPTURE(d);
        double p = NAN, dp = NAN;
        c.pressure(d, p, dp);
        CHECK(p == 0.0);
        CHECK(dp == 0.0);
    }
}

TEST_CASE("cubic_penalty: value and derivative (no factor 1/2)", "[cubic_penalty]") {
    const CubicPenalty c(k_ref);
    // Appendix B: 1 µm → 1e3 dyn/cm² = 100 Pa; 10 µm → 1e6 dyn/cm² = 100 kPa
    CHECK(p_of(c, 1e-6) == Approx(100.0).epsilon(1e-14));
    CHECK(p_of(c, 1e-5) == Approx(1e5).epsilon(1e-14));
    CHECK(dp_of(c, 1e-6) == Approx(3e8).epsilon(1e-14));  // 3kδ² (Pa/m)
    CHECK(dp_of(c, 1e-5) == Approx(3e10).epsilon(1e-14));
    // the paper's k(δ/2)³ would be 8× smaller
    CHECK(p_of(c, 2e-6) == Approx(8 * p_of(c, 1e-6)).epsilon(1e-14));
    CHECK(p_of(CubicPenalty(2.5), 2.0) == 20.0);
    CHECK(dp_of(CubicPenalty(2.5), 2.0) == 30.0);
}

TEST_CASE("cubic_penalty: dp/d(penetration) against central differences", "[cubic_penalty]") {
    const CubicPenalty c(k_ref);
    for (const double d : {1e-7, 1e-6, 3e-6, 1e-5}) {
        CAPTURE(d);
        // h from 1e-2 δ down to 1e-6 δ stays on the smooth side δ − h > 0; the central
        // difference of kδ³ has the exact error k h², so it is genuinely second order.
        const auto study = vfsim::fd::central_difference([&](double h) { return p_of(c, d + h); }, dp_of(c, d), d);
        INFO(study.table());
        CHECK(study.best_relative_error() <= vfsim::fd::kTolerance);
        CHECK(study.truncation_ratios().size() >= 3);  // the order check is not vacuous
        CHECK(study.second_order());
    }
}

TEST_CASE("cubic_penalty: C2 continuity at zero penetration", "[cubic_penalty]") {
    const CubicPenalty c(k_ref);
    // At 0: p, p′ and (from the left, everything is 0) p″ vanish exactly.
    CHECK(p_of(c, 0.0) == 0.0);
    CHECK(dp_of(c, 0.0) == 0.0);
    // From the positive side p, p′, p″ → 0 as δ³, δ², δ¹. p″ is measured as the central
    // difference of the law's p′ with h = δ/4 (exact for the quadratic p′, stays at δ − h > 0).
    std::vector<double> d, p, dp, ddp;
    for (double x = 1e-6; x > 1e-12; x *= 0.5) {
        const double h = 0.25 * x;
        d.push_back(x);
        p.push_back(p_of(c, x));
        dp.push_back(dp_of(c, x));
        ddp.push_back((dp_of(c, x + h) - dp_of(c, x - h)) / (2 * h));
    }
    CHECK(vfsim::fd::fitted_exponent(d, p) == Approx(3.0).margin(1e-6));
    CHECK(vfsim::fd::fitted_exponent(d, dp) == Approx(2.0).margin(1e-6));
    CHECK(vfsim::fd::fitted_exponent(d, ddp) == Approx(1.0).margin(1e-6));
    // p″ = 6kδ
    CHECK(ddp.front() == Approx(6 * k_ref * d.front()).epsilon(1e-12));
    CHECK(ddp.back() == Approx(6 * k_ref * d.back()).epsilon(1e-12));
    // and the same from the negative side: identically zero
    for (double x = -1e-6; x < -1e-12; x *= 0.5) {
        const double h = -0.25 * x;
        CHECK((dp_of(c, x + h) - dp_of(c, x - h)) / (2 * h) == 0.0);
    }
}

TEST_CASE("cubic_penalty: NaN propagates, bad k is refused", "[cubic_penalty]") {
    const CubicPenalty c(k_ref);
    double p = 0, dp = 0;
    c.pressure(NAN, p, dp);
    CHECK(std::isnan(p));
    CHECK(std::isnan(dp));
    CHECK_THROWS_AS(CubicPenalty(0.0), vfsim::Error);
    CHECK_THROWS_AS(CubicPenalty(-1e20), vfsim::Error);
    CHECK_THROWS_AS(CubicPenalty(INFINITY), vfsim::Error);
}
