// Tests of the Bernoulli flow with separation at an area ratio (physics-spec §4, Appendix B).
//
// Channels are synthetic: node i sits at x_i = i·Δx and y_i = Y_mid − A_i/2 for a chosen width
// A_i, so the law's widths 2(Y_mid − y_i) equal A_i up to the round-off of that subtraction.
// Tolerances: exact rules (indices, the separation value p_sup, clamping) are compared
// exactly; Bernoulli identities to 1e-12 of p_sub — all terms are ≤ 1.44 p_sub, so this is
// ~10⁴ ε_mach; values quoted in the spec to their quoted digits.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <vfsim/error.hpp>

#include "../common/test_support.hpp"
#include "bernoulli_separation.hpp"

using vfsim::Status;
using vfsim::Vec2;
using vfsim::laws::BernoulliSeparation;
using vfsim::laws::BernoulliSeparationParameters;
using vfsim::laws::FlowSolution;
using vfsim::laws::testing::NullResults;
using vfsim::laws::testing::surface;
using vfsim::laws::testing::to3;
using vfsim::laws::testing::y_mid;

namespace {

constexpr double A_lb = 6e-5;    // m
constexpr double p_sub = 300.0;  // Pa
constexpr double rho = 1.2;      // kg/m³

BernoulliSeparationParameters study(double r_sep = 1.2, double psub = p_sub, double psup = 0.0) {
    BernoulliSeparationParameters p;
    p.p_sub = psub;
    p.p_sup = psup;
    p.r_sep = r_sep;
    p.rho_air = rho;
    p.channel.half_gap = vfsim::laws::testing::half_gap;
    p.channel.contact_offset = 0.5 * A_lb;
    return p;
}

/// Node coordinates of a channel with widths A (m), streamwise spacing 0.4 mm, shifted by x0.
std::vector<Vec2> channel(const std::vector<double>& A, double x0 = 0.0) {
    std::vector<Vec2> x;
    for (std::size_t i = 0; i < A.size(); ++i) x.emplace_back(x0 + 4e-4 * double(i), y_mid - 0.5 * A[i]);
    return x;
}

FlowSolution run(BernoulliSeparationParameters p, const std::vector<Vec2>& x, double area_floor = A_lb) {
    p.channel.contact_offset = 0.5 * area_floor;
    BernoulliSeparation flow(p);
    NullResults sink;
    flow.setup(surface(x), sink);
    FlowSolution r;
    REQUIRE(flow.solve(to3(x), r) == Status::ok);
    REQUIRE(r.p.size() == x.size());
    REQUIRE(r.area.size() == x.size());
    return r;
}

/// A converging–diverging glottis (widths in m). The minimum 1.0e-4 is node 6; downstream the
/// width closest to A_sep = 1.2e-4 is node 9 (1.19e-4); node 4 upstream has exactly 1.2e-4
/// and must be ignored by the separation search (i ≥ i_min only).
const std::vector<double> glottis = {10e-4,  8e-4,    6e-4,   4e-4,   1.2e-4, 1.5e-4, 1.0e-4, 1.05e-4,
                                     1.1e-4, 1.19e-4, 1.3e-4, 1.5e-4, 2e-4,   3e-4,   5e-4,   8e-4};

}  // namespace

TEST_CASE("bernoulli_separation: minimum, separation and flow rate on a glottis", "[bernoulli_separation]") {
    const FlowSolution r = run(study(), channel(glottis));
    CHECK(r.i_min == 6);
    CHECK(r.i_sep == 9);
    const double A_min = r.area[6];
    CHECK(A_min == Approx(1.0e-4).epsilon(1e-12));
    // q = sqrt(2Δp/ρ)·r_sep·A_min; Appendix B: sqrt(2·300/1.2) = 22.3607 m/s (2236.07 cm/s)
    CHECK(r.q / (1.2 * A_min) == Approx(22.3607).margin(5e-5));
    CHECK(r.q == Approx(std::sqrt(2 * p_sub / rho) * 1.2 * A_min).epsilon(1e-14));
    // p at the minimum = (1 − r_sep²) p_sub = −0.44 p_sub = −132 Pa
    CHECK(r.p[6] == Approx((1 - 1.2 * 1.2) * p_sub).margin(1e-12 * p_sub));
    // suction between the minimum and the separation point
    CHECK(r.p[7] < 0);
    CHECK(r.p[8] < 0);
}

TEST_CASE("bernoulli_separation: p = p_sup at and after separation", "[bernoulli_separation]") {
    for (const double psup : {0.0, 40.0}) {
        CAPTURE(psup);
        const FlowSolution r = run(study(1.2, p_sub, psup), channel(glottis));
        REQUIRE(r.i_sep == 9);
        for (std::size_t i = 9; i < glottis.size(); ++i) CHECK(r.p[i] == psup);
        // upstream of separation the pressure follows Bernoulli (the next test), the inlet
        // node is close to p_sub
        CHECK(r.p[0] > 0.9 * p_sub);
        CHECK(r.p[8] < psup);
    }
}

TEST_CASE("bernoulli_separation: Bernoulli invariant upstream of separation", "[bernoulli_separation]") {
    for (const double psup : {0.0, 40.0}) {
        CAPTURE(psup);
        const FlowSolution r = run(study(1.2, p_sub, psup), channel(glottis));
        for (int i = 0; i < r.i_sep; ++i) {
            CAPTURE(i);
            const double u = r.q / r.area[i];
            CHECK(r.p[i] + 0.5 * rho * u * u == Approx(p_sub).margin(1e-12 * p_sub));
            // equivalently p_i = p_sub − Δp r_sep² A_min²/A_i²
            const double ratio = 1.2 * r.area[r.i_min] / r.area[i];
            CHECK(r.p[i] == Approx(p_sub - (p_sub - psup) * ratio * ratio).margin(1e-12 * p_sub));
        }
    }
}

TEST_CASE("bernoulli_separation: closure clamps at the area floor", "[bernoulli_separation]") {
    // Nodes 5–8 are closed (A_raw ≤ A_lb, nodes 6 and 7 beyond the symmetry plane: A_raw < 0);
    // node 10 has 7.0e-5, the closest to A_sep = 1.2 A_lb = 7.2e-5 downstream.
    const std::vector<double> A = {10e-4,   6e-4,   3e-4,   1.5e-4,  0.8e-4, 0.5e-4, -0.4e-4,
                                   -0.1e-4, 0.2e-4, 0.9e-4, 0.70e-4, 1.6e-4, 4e-4};
    const FlowSolution r = run(study(), channel(A));
    for (std::size_t i = 0; i < A.size(); ++i) {
        CAPTURE(i);
        CHECK(std::isfinite(r.p[i]));
        CHECK(r.area[i] >= A_lb);
        if (i >= 5 && i <= 8) CHECK(r.area[i] == A_lb);
    }
    CHECK(r.i_min == 5);  // the first clamped node
    CHECK(r.i_sep == 10);
    // leak flow q = sqrt(2Δp/ρ) r_sep A_lb; Appendix B: 26.8328 m/s · A_lb ≈ 16.1 cm²/s
    CHECK(r.q == Approx(std::sqrt(2 * p_sub / rho) * 1.2 * A_lb).epsilon(1e-14));
    CHECK(r.q / A_lb == Approx(26.8328).margin(5e-5));
    CHECK(r.q == Approx(16.1e-4).margin(0.05e-4));  // m²/s
    // every clamped node upstream of separation sees −0.44 p_sub
    for (int i = 5; i <= 8; ++i) CHECK(r.p[i] == Approx(-0.44 * p_sub).margin(1e-12 * p_sub));
}

TEST_CASE("bernoulli_separation: first-index tie rules", "[bernoulli_separation]") {
    SECTION("two equal minima: i_min is the first") {
        const std::vector<double> A = {5e-4, 3e-4, 1.0e-4, 2e-4, 1.0e-4, 1.25e-4, 3e-4};
        const FlowSolution r = run(study(), channel(A));
        REQUIRE(r.area[2] == r.area[4]);  // the same y gives the same width, bit for bit
        CHECK(r.i_min == 2);
        CHECK(r.i_sep == 5);
        // the second minimum is upstream of separation and sees the minimum's suction
        CHECK(r.p[4] == r.p[2]);
        CHECK(r.p[4] == Approx(-0.44 * p_sub).margin(1e-12 * p_sub));
    }
    SECTION("two equally close separation candidates: i_sep is the first") {
        const std::vector<double> A = {5e-4, 3e-4, 1.0e-4, 1.25e-4, 1.25e-4, 3e-4};
        const FlowSolution r = run(study(), channel(A));
        CHECK(r.i_min == 2);
        CHECK(r.i_sep == 3);
        CHECK(r.p[3] == 0.0);
        CHECK(r.p[2] < 0.0);
    }
    SECTION("the minimum itself is a candidate (r_sep = 1 separates at i_min)") {
        const std::vector<double> A = {5e-4, 3e-4, 1.0e-4, 2e-4, 1.0e-4, 3e-4};
        const FlowSolution r = run(study(1.0), channel(A));
        CHECK(r.i_min == 2);
        CHECK(r.i_sep == 2);
        CHECK(r.p[2] == 0.0);
        CHECK(r.p[1] > 0.0);
    }
}

TEST_CASE("bernoulli_separation: invariant under a shift of the channel along x", "[bernoulli_separation]") {
    const FlowSolution a = run(study(), channel(glottis));
    const FlowSolution b = run(study(), channel(glottis, 0.37));
    CHECK(a.q == b.q);
    CHECK(a.p == b.p);
    CHECK(a.area == b.area);
    CHECK(a.i_min == b.i_min);
    CHECK(a.i_sep == b.i_sep);
}

TEST_CASE("bernoulli_separation: no pressure drop, no flow", "[bernoulli_separation]") {
    for (const double p : {0.0, 150.0}) {
        CAPTURE(p);
        const FlowSolution r = run(study(1.2, p, p), channel(glottis));
        CHECK(r.q == 0.0);
        for (const double pi : r.p) CHECK(pi == p);
    }
}

TEST_CASE("bernoulli_separation: reverse pressure drop reverses q", "[bernoulli_separation]") {
    const FlowSolution r = run(study(1.2, 100.0, 300.0), channel(glottis));
    CHECK(r.q == Approx(-std::sqrt(2 * 200.0 / rho) * 1.2 * 1.0e-4).epsilon(1e-12));
}

TEST_CASE("bernoulli_separation: guards", "[bernoulli_separation]") {
    const std::vector<double> closed = {5e-4, 2e-4, 0.0, -1e-4, 3e-4};
    const std::vector<Vec2> x_closed = channel(closed);
    NullResults sink;
    FlowSolution r;
    SECTION("A_lb = 0 and a closed channel: failed, no division by zero") {
        BernoulliSeparationParameters p = study();
        p.channel.contact_offset = 0.0;
        BernoulliSeparation flow(p);
        flow.setup(surface(x_closed), sink);
        CHECK(flow.solve(to3(x_closed), r) == Status::failed);
    }
    SECTION("A_lb = 0 and an open channel: fine") {
        BernoulliSeparationParameters p = study();
        p.channel.contact_offset = 0.0;
        BernoulliSeparation flow(p);
        flow.setup(surface(channel(glottis)), sink);
        CHECK(flow.solve(to3(channel(glottis)), r) == Status::ok);
    }
    SECTION("non-finite coordinates") {
        BernoulliSeparation flow(study());
        flow.setup(surface(x_closed), sink);
        std::vector<Vec2> x = x_closed;
        x[3].y() = NAN;
        CHECK(flow.solve(to3(x), r) == Status::inadmissible);
        x[3].y() = INFINITY;
        CHECK(flow.solve(to3(x), r) == Status::inadmissible);
    }
    SECTION("coordinate count differs from setup, or no setup") {
        BernoulliSeparation flow(study());
        CHECK(flow.solve(to3(x_closed), r) == Status::failed);  // before setup()
        flow.setup(surface(x_closed), sink);
        std::vector<Vec2> x = x_closed;
        x.pop_back();
        CHECK(flow.solve(to3(x), r) == Status::failed);
    }
    SECTION("bad configuration is an error") {
        BernoulliSeparationParameters p = study();
        p.channel.contact_offset = NAN;
        BernoulliSeparation bad_floor(p);
        CHECK_THROWS_AS(bad_floor.setup(surface(x_closed), sink), vfsim::Error);
        BernoulliSeparation flow(study());
        CHECK_THROWS_AS(flow.setup(surface({}), sink), vfsim::Error);
        CHECK_THROWS_AS(BernoulliSeparation(study(0.9)), vfsim::Error);
        p = study();
        p.rho_air = 0;
        CHECK_THROWS_AS(BernoulliSeparation(p), vfsim::Error);
    }
}

TEST_CASE("bernoulli_separation: as a coupling, signals and the channel's constants", "[bernoulli_separation]") {
    BernoulliSeparation flow(study());
    struct Capture final : vfsim::Results {
        std::vector<std::pair<std::string, double>> v;
        void scalar(const std::string& k, double x) override { v.emplace_back(k, x); }
        void cell_field(const std::string&, const std::vector<double>&) override {}
    } sc;
    const std::vector<Vec2> x = channel(glottis);
    flow.setup(surface(x), sc);
    REQUIRE(sc.v.size() == 4);
    CHECK(sc.v[0].first == "y_mid_m");
    CHECK(sc.v[0].second == y_mid);
    CHECK(sc.v[1].first == "y_contact_m");
    CHECK(sc.v[1].second == y_mid - 0.5 * A_lb);
    CHECK(sc.v[2].second == A_lb);
    CHECK(sc.v[3].first == "prephonatory_gap_m");
    CHECK(sc.v[3].second == Approx(1.0e-4).epsilon(1e-10));  // the narrowest width of the glottis
    const std::vector<vfsim::Vec3> x3 = to3(x);
    std::vector<double> signals(2, NAN);
    vfsim::CouplingOutput out;
    out.pressure.assign(x.size(), 0.0);
    out.signals = signals.data();
    vfsim::CouplingStep in;
    in.x = &x3;
    REQUIRE(flow.start(in, out) == Status::ok);
    CHECK(signals[1] == 0.0);                       // q⁰ = 0
    for (double p : out.pressure) CHECK(p == 0.0);  // no load from the static level
    in.step = 1;
    REQUIRE(flow.evaluate(in, out) == Status::ok);
    FlowSolution direct;
    REQUIRE(flow.solve(x3, direct) == Status::ok);
    CHECK(signals[0] == Approx(1.0e-4).epsilon(1e-10));
    CHECK(signals[1] == direct.q);
    CHECK(out.pressure == direct.p);
}
