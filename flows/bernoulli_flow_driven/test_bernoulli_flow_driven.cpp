// Tests of the flow-driven Bernoulli flow (models spec §2.3): the prescribed q comes back
// unchanged, the pressures are p_i − p_sup = ½ρq²(A_sep⁻² − A_i⁻²) upstream of separation and
// p_sup after (spec test 2), the pressure-driven bernoulli_separation at the implied p_sub
// gives back the same q and p, the signals through the Coupling interface, and refusals.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <vfsim/error.hpp>

#include "../bernoulli_separation/bernoulli_separation.hpp"
#include "../common/test_support.hpp"
#include "bernoulli_flow_driven.hpp"

using vfsim::Status;
using vfsim::Vec2;
using vfsim::Vec3;
using vfsim::laws::BernoulliFlowDriven;
using vfsim::laws::BernoulliFlowDrivenParameters;
using vfsim::laws::BernoulliSeparation;
using vfsim::laws::BernoulliSeparationParameters;
using vfsim::laws::FlowSolution;
using vfsim::laws::testing::NullResults;
using vfsim::laws::testing::surface;
using vfsim::laws::testing::to3;
using vfsim::laws::testing::y_mid;

namespace {

constexpr double A_lb = 6e-5, rho = 1.2;

BernoulliFlowDrivenParameters driven(double q, double psup = 0.0) {
    BernoulliFlowDrivenParameters p;
    p.q_sub = q, p.p_sup = psup, p.r_sep = 1.2, p.rho_air = rho;
    p.channel.half_gap = vfsim::laws::testing::half_gap;
    p.channel.contact_offset = 0.5 * A_lb;
    return p;
}

/// The converging–diverging glottis of test_bernoulli_separation (widths in m, min at node 6).
const std::vector<double> glottis = {10e-4,  8e-4,    6e-4,   4e-4,   1.2e-4, 1.5e-4, 1.0e-4, 1.05e-4,
                                     1.1e-4, 1.19e-4, 1.3e-4, 1.5e-4, 2e-4,   3e-4,   5e-4,   8e-4};

std::vector<Vec2> channel(const std::vector<double>& A) {
    std::vector<Vec2> x;
    for (std::size_t i = 0; i < A.size(); ++i) x.emplace_back(4e-4 * double(i), y_mid - 0.5 * A[i]);
    return x;
}

}  // namespace

TEST_CASE("bernoulli_flow_driven: q is the prescribed one, p follows ½ρq²(A_sep⁻² − A_i⁻²)", "[flow_driven]") {
    const std::vector<Vec2> x = channel(glottis);
    for (double psup : {0.0, 120.0}) {
        const double q = 2.7e-3;
        BernoulliFlowDriven flow(driven(q, psup));
        NullResults sink;
        flow.setup(surface(x), sink);
        FlowSolution r;
        REQUIRE(flow.solve(to3(x), r) == Status::ok);
        CHECK(r.q == q);
        CHECK(r.i_min == 6);
        CHECK(r.i_sep == 9);  // as bernoulli_separation: closest to 1.2 A_min downstream of the minimum
        const double A_sep = 1.2 * r.area[6];
        const double scale = 0.5 * rho * q * q / (r.area[6] * r.area[6]);  // the largest |p − p_sup|
        for (std::size_t i = 0; i < x.size(); ++i) {
            const double expected =
                i < 9 ? psup + 0.5 * rho * q * q * (1 / (A_sep * A_sep) - 1 / (r.area[i] * r.area[i])) : psup;
            CHECK(std::abs(r.p[i] - expected) <= 1e-12 * scale);
        }
        CHECK(flow.subglottal_pressure(r, psup) == Approx(psup + 0.5 * rho * q * q / (A_sep * A_sep)).epsilon(1e-14));
    }
}

TEST_CASE("bernoulli_flow_driven agrees with bernoulli_separation at the matching p_sub", "[flow_driven]") {
    const std::vector<Vec2> x = channel(glottis);
    NullResults sink;
    for (double psup : {0.0, 80.0}) {
        // pressure-driven first: its q, fed to the flow-driven model, must give back p_sub and p
        BernoulliSeparationParameters ps;
        ps.p_sub = 300.0, ps.p_sup = psup, ps.r_sep = 1.2, ps.rho_air = rho;
        ps.channel.half_gap = vfsim::laws::testing::half_gap;
        ps.channel.contact_offset = 0.5 * A_lb;
        BernoulliSeparation pressure_driven(ps);
        pressure_driven.setup(surface(x), sink);
        FlowSolution a;
        REQUIRE(pressure_driven.solve(to3(x), a) == Status::ok);

        BernoulliFlowDriven flow_driven(driven(a.q, psup));
        flow_driven.setup(surface(x), sink);
        FlowSolution b;
        REQUIRE(flow_driven.solve(to3(x), b) == Status::ok);
        CHECK(b.q == a.q);
        CHECK(b.i_sep == a.i_sep);
        CHECK(flow_driven.subglottal_pressure(b, psup) == Approx(300.0).epsilon(1e-13));
        for (std::size_t i = 0; i < x.size(); ++i) CHECK(std::abs(b.p[i] - a.p[i]) <= 1e-12 * 300.0);
    }
}

TEST_CASE("bernoulli_flow_driven: signals through the Coupling interface", "[flow_driven]") {
    const std::vector<Vec2> x = channel(glottis);
    const double q = 4e-3;
    BernoulliFlowDriven flow(driven(q, 10.0));
    NullResults sink;
    flow.setup(surface(x), sink);
    const vfsim::SignalList s = flow.signals();
    REQUIRE(s.size() == 3);
    CHECK(s[1].name == "flow_rate_m2_s");
    CHECK(s[2].name == "subglottal_pressure_pa");
    const std::vector<Vec3> x3 = to3(x);
    vfsim::CouplingStep in;
    in.x = &x3;
    vfsim::CouplingOutput out;
    out.pressure.assign(x.size(), NAN);
    std::vector<double> sig(3, NAN);
    out.signals = sig.data();
    REQUIRE(flow.start(in, out) == Status::ok);
    CHECK(sig[1] == 0.0);
    CHECK(sig[2] == 10.0);  // no flow at the static level: p_sub = p_sup
    in.step = 1;
    REQUIRE(flow.evaluate(in, out) == Status::ok);
    CHECK(sig[1] == q);
    CHECK(sig[0] == Approx(1.0e-4).epsilon(1e-9));
    FlowSolution r;
    REQUIRE(flow.solve(x3, r) == Status::ok);
    CHECK(sig[2] == flow.subglottal_pressure(r, 10.0));
    for (std::size_t i = 0; i < x.size(); ++i) CHECK(out.pressure[i] == r.p[i]);
}

TEST_CASE("bernoulli_flow_driven: a closing glottis raises p_sub like ½ρq²/(r_sep A_lb)²", "[flow_driven]") {
    std::vector<double> A = glottis;
    A[6] = -1e-4;  // through the symmetry plane: clamped at A_lb
    const std::vector<Vec2> x = channel(A);
    const double q = 1e-3;
    BernoulliFlowDriven flow(driven(q));
    NullResults sink;
    flow.setup(surface(x), sink);
    FlowSolution r;
    REQUIRE(flow.solve(to3(x), r) == Status::ok);
    CHECK(flow.subglottal_pressure(r, 0.0) == Approx(0.5 * rho * q * q / std::pow(1.2 * A_lb, 2)).epsilon(1e-12));
}

TEST_CASE("bernoulli_flow_driven: bad parameters are refused", "[flow_driven]") {
    BernoulliFlowDrivenParameters p = driven(1e-3);
    p.r_sep = 0.9;
    CHECK_THROWS_AS(BernoulliFlowDriven(p), vfsim::Error);
    p = driven(NAN);
    CHECK_THROWS_AS(BernoulliFlowDriven(p), vfsim::Error);
}
