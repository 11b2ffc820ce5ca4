// Tests of the Bernoulli flow separating at a fixed named mesh point.
//
// Channels are synthetic: node i sits at x_i = i·0.4 mm and y_i = Y_mid − A_i/2 for a chosen
// width A_i. Tolerances: exact rules (indices, p_sup from the separation node on, clamping)
// are compared exactly; Bernoulli identities to 1e-12 of p_sub (all terms are a few p_sub, so
// this is ~10⁴ ε_mach).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <vfsim/error.hpp>

#include "../common/test_support.hpp"
#include "bernoulli_fixed_separation.hpp"

using vfsim::Status;
using vfsim::Vec2;
using vfsim::laws::BernoulliFixedSeparation;
using vfsim::laws::BernoulliFixedSeparationParameters;
using vfsim::laws::FlowSolution;
using vfsim::laws::testing::NullResults;
using vfsim::laws::testing::to3;
using vfsim::laws::testing::y_mid;

namespace {

constexpr double A_lb = 6e-5;    // m
constexpr double p_sub = 300.0;  // Pa
constexpr double rho = 1.2;      // kg/m³

BernoulliFixedSeparationParameters study(double psub = p_sub, double psup = 0.0,
                                         const std::string& point = "separation-sup") {
    BernoulliFixedSeparationParameters p;
    p.p_sub = psub;
    p.p_sup = psup;
    p.rho_air = rho;
    p.separation_point = point;
    return p;
}

std::vector<Vec2> channel(const std::vector<double>& A, double x0 = 0.0) {
    std::vector<Vec2> x;
    for (std::size_t i = 0; i < A.size(); ++i) x.emplace_back(x0 + 4e-4 * double(i), y_mid - 0.5 * A[i]);
    return x;
}

vfsim::CouplingSurface geometry(const std::vector<Vec2>& x, int i_sep = 9) {
    return vfsim::laws::testing::surface(x, {{"separation-inf", 4}, {"separation-sup", i_sep}});
}

FlowSolution run(const BernoulliFixedSeparationParameters& p, const std::vector<Vec2>& x, int i_sep = 9) {
    BernoulliFixedSeparation flow(p);
    NullResults sink;
    flow.setup(geometry(x, i_sep), sink);
    FlowSolution r;
    REQUIRE(flow.solve(to3(x), r) == Status::ok);
    REQUIRE(r.p.size() == x.size());
    return r;
}

/// Converging–diverging widths (m): minimum 1.0e-4 at node 6, upstream of the named
/// separation point, node 9 (1.19e-4): the channel diverges before the point.
const std::vector<double> glottis = {10e-4,  8e-4,    6e-4,   4e-4,   1.2e-4, 1.5e-4, 1.0e-4, 1.05e-4,
                                     1.1e-4, 1.19e-4, 1.3e-4, 1.5e-4, 2e-4,   3e-4,   5e-4,   8e-4};

}  // namespace

/// Convergent up to the separation point (node 9) and divergent after it: minimum at node 9.
const std::vector<double> convergent = {10e-4,  8e-4,    6e-4,   4e-4,   3e-4, 2.5e-4, 2e-4, 1.6e-4,
                                        1.3e-4, 1.19e-4, 1.3e-4, 1.5e-4, 2e-4, 3e-4,   5e-4, 8e-4};

TEST_CASE("bernoulli_fixed_separation: convergent channel, separation at the named point",
          "[bernoulli_fixed_separation]") {
    for (const double psup : {0.0, 50.0}) {
        const FlowSolution r = run(study(p_sub, psup), channel(convergent));
        CAPTURE(psup);
        CHECK(r.i_sep == 9);
        CHECK(r.i_min == 9);
        CHECK(r.area[9] == Approx(1.19e-4).epsilon(1e-12));
        CHECK(r.q == Approx(std::sqrt(2 * (p_sub - psup) / rho) * r.area[9]).epsilon(1e-14));
        for (std::size_t i = 0; i < convergent.size(); ++i) {
            CAPTURE(i);
            if (i < 9) {
                const double u = r.q / r.area[i];
                CHECK(std::abs(r.p[i] + 0.5 * rho * u * u - p_sub) <= 1e-12 * p_sub);
                const double ratio = r.area[9] / r.area[i];  // p_i = p_sub − Δp A_sep²/A_i²
                CHECK(r.p[i] == Approx(p_sub - (p_sub - psup) * ratio * ratio).margin(1e-12 * p_sub));
                CHECK(r.p[i] > psup);
                CHECK(r.p[i] < p_sub);
            } else {
                CHECK(r.p[i] == psup);
            }
        }
    }
}

TEST_CASE("bernoulli_fixed_separation: minimum upstream of the point, separation at the minimum",
          "[bernoulli_fixed_separation]") {
    // glottis: divergent between the minimum (node 6, 1.0e-4) and the named point (node 9)
    for (const double psup : {0.0, 50.0}) {
        const FlowSolution r = run(study(p_sub, psup), channel(glottis));
        CAPTURE(psup);
        CHECK(r.i_min == 6);
        CHECK(r.i_sep == 6);
        CHECK(r.area[6] == Approx(1.0e-4).epsilon(1e-12));
        CHECK(r.q == Approx(std::sqrt(2 * (p_sub - psup) / rho) * r.area[6]).epsilon(1e-14));
        for (std::size_t i = 0; i < glottis.size(); ++i) {
            CAPTURE(i);
            if (i < 6) {
                const double u = r.q / r.area[i];
                CHECK(std::abs(r.p[i] + 0.5 * rho * u * u - p_sub) <= 1e-12 * p_sub);
                const double ratio = r.area[6] / r.area[i];  // p_i = p_sub − Δp A_min²/A_i²
                CHECK(r.p[i] == Approx(p_sub - (p_sub - psup) * ratio * ratio).margin(1e-12 * p_sub));
                CHECK(r.p[i] >= psup);  // no suction upstream of the minimum
            } else {
                CHECK(r.p[i] == psup);  // at and after the minimum, including up to the named point
            }
        }
    }
    // ties: a plateau at the minimum separates at its first node
    std::vector<double> A = glottis;
    A[7] = A[6];
    CHECK(run(study(), channel(A)).i_sep == 6);
    // a minimum equal to the width at the point keeps the named point
    A = glottis;
    A[6] = A[9];
    A[4] = A[5] = A[7] = A[8] = 1.3e-4;
    CHECK(run(study(), channel(A)).i_sep == 9);
}

TEST_CASE("bernoulli_fixed_separation: the separation point does not move with the geometry",
          "[bernoulli_fixed_separation]") {
    std::vector<double> A = convergent;
    A[12] = 0.9e-4;  // a new, downstream minimum: bernoulli_separation would separate after it
    const FlowSolution r = run(study(), channel(A));
    CHECK(r.i_min == 12);
    CHECK(r.i_sep == 9);  // only the channel up to the named point decides
    for (std::size_t i = 9; i < A.size(); ++i) CHECK(r.p[i] == 0.0);
}

TEST_CASE("bernoulli_fixed_separation: closure, no pressure drop, shift invariance", "[bernoulli_fixed_separation]") {
    std::vector<double> A = glottis;
    for (int i = 5; i <= 10; ++i) A[i] = -2e-4;  // folds overlapping: clamped at A_lb
    const FlowSolution closed = run(study(), channel(A));
    CHECK(std::isfinite(closed.q));
    CHECK(closed.q == Approx(std::sqrt(2 * p_sub / rho) * A_lb).epsilon(1e-14));
    for (double p : closed.p) CHECK(std::isfinite(p));
    for (int i = 5; i < 9; ++i) CHECK(closed.p[i] == Approx(0.0).margin(1e-12 * p_sub));  // A_i = A_sep

    const FlowSolution still = run(study(100.0, 100.0), channel(glottis));
    CHECK(still.q == 0.0);
    for (double p : still.p) CHECK(p == 100.0);

    const FlowSolution a = run(study(), channel(glottis)), b = run(study(), channel(glottis, 0.0123));
    CHECK(a.q == b.q);
    CHECK(a.p == b.p);
}

TEST_CASE("bernoulli_fixed_separation: bad set-up and input", "[bernoulli_fixed_separation]") {
    BernoulliFixedSeparation flow(study(p_sub, 0.0, "separation-mid"));
    try {
        NullResults sink;
        flow.setup(geometry(channel(glottis)), sink);
        FAIL("expected an error");
    } catch (const vfsim::Error& e) {
        const std::string m = e.what();
        CHECK(m.find("'separation-mid'") != std::string::npos);
        CHECK(m.find("separation-inf, separation-sup") != std::string::npos);
    }
    BernoulliFixedSeparation ok(study());
    FlowSolution r;
    NullResults sink;
    CHECK(ok.solve(to3(channel(glottis)), r) == Status::failed);  // before setup
    ok.setup(geometry(channel(glottis)), sink);
    std::vector<Vec2> x = channel(glottis);
    CHECK(ok.solve(to3(std::vector<Vec2>(x.begin(), x.begin() + 3)), r) == Status::failed);
    x[2].y() = NAN;
    CHECK(ok.solve(to3(x), r) == Status::inadmissible);
    BernoulliFixedSeparationParameters bad = study();
    bad.rho_air = 0;
    CHECK_THROWS_AS(BernoulliFixedSeparation(bad), vfsim::Error);
    CHECK_THROWS_AS(BernoulliFixedSeparation(study(p_sub, 0.0, "")), vfsim::Error);
}
