// Tests of the flow_work postprocessor (models spec §5) on a mock run with analytic flow power,
// dissipation and flow rate: the per-cycle integrals against their closed forms, the cycle
// marking, the restart. The balance on a coupled run is tests/tract/ (flow_work_balance).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include <vfsim/error.hpp>

#include "../../../tests/support/mock_step_view.hpp"
#include "flow_work.hpp"

using vfsim::Mat3;
using vfsim::post::FlowWork;
using vfsim::post::integrate_whole_cycles;
using vfsim::testing::MockStepView;
using vfsim::testing::play;

namespace {

constexpr double f = 123.0, w = 2 * M_PI * f;  // not a divisor of the sampling rate: crossings fall between samples
constexpr double A = 2e-3, B = 5e-4;           // flow power A sin²(ωt + 0.4) + B (W/m)
constexpr double area = 3e-6, eta = 0.8, r0 = 40.0;  // D = area · η r0² sin²(ωt) (W/m)

void fill(MockStepView& v, int n) {
    const double t = n * v.dt_;
    v.power = A * std::pow(std::sin(w * t + 0.4), 2) + B;
    v.q = 2e-2 + 1e-2 * std::sin(w * t + 1.1);
    const double r = r0 * std::sin(w * t);
    v.cells[0].rate = Mat3::Zero();
    v.cells[0].rate(0, 0) = r;
    v.cells[0].sigma_v = eta * v.cells[0].rate;
}

MockStepView two_cells() {
    MockStepView v;
    v.cells.resize(2);
    v.cells[0].area = area;
    v.cells[1].area = 1e-6;  // no viscous stress: dissipates nothing
    v.cells[1].region = "body";
    return v;
}

}  // namespace

TEST_CASE("flow_work: per-cycle work and dissipation against closed forms", "[flow_work]") {
    MockStepView v = two_cells();
    const int steps = 20000;
    const double dt =
        5e-6;  // 0.1 s, W_A = 0.05 … 0.1 s: 6 upward crossings (ωt + 1.1 = 2πk, k = 7 … 12), 5 whole cycles
    FlowWork fw("flow_rate_m2_s");
    auto r = play(fw, v, steps, dt, fill);
    const double T = 1 / f;
    CHECK(r.at("flow_work_cycles") == 5);
    // over whole periods the mean of sin² is ½, whatever the phase
    CHECK(r.at("flow_work_per_cycle_j_m") == Approx((A / 2 + B) * T).epsilon(1e-6));
    CHECK(r.at("viscous_dissipation_per_cycle_j_m") == Approx(area * eta * r0 * r0 / 2 * T).epsilon(1e-6));
    CHECK(r.at("flow_work_dissipated_fraction") == Approx(area * eta * r0 * r0 / 2 / (A / 2 + B)).epsilon(1e-6));
    // the mean over W_A (not whole cycles) against the exact integral: the trapezoid rule errs by O((ωΔt)²/12) ≈ 1e-6
    const double t0 = 0.05, t1 = 0.1;
    const auto sin2_integral = [](double t, double phase) { return t / 2 - std::sin(2 * (w * t + phase)) / (4 * w); };
    const double exact = (A * (sin2_integral(t1, 0.4) - sin2_integral(t0, 0.4)) + B * (t1 - t0)) / (t1 - t0);
    CHECK(r.at("flow_power_mean_w_m") == Approx(exact).epsilon(1e-6));
}

TEST_CASE("flow_work: columns are the level's power and dissipation", "[flow_work]") {
    MockStepView v = two_cells();
    FlowWork fw("flow_rate_m2_s");
    vfsim::testing::MockSetup setup;
    fw.setup(setup);
    REQUIRE(fw.columns().size() == 2);
    double row[2];
    v.total_ = 10, v.step_ = 3, v.t_ = 3e-3;
    fill(v, 3);
    v.t_ = 3 * v.dt_;
    fw.observe(v, row);
    CHECK(row[0] == v.power);
    CHECK(row[1] == Approx(area * eta * std::pow(v.cells[0].rate(0, 0), 2)).epsilon(1e-14));
}

TEST_CASE("flow_work: cycle marking", "[flow_work]") {
    // a marker with 3 upward mean crossings at known times: 2 whole cycles; a rate of 1 integrates to t_K − t_1
    std::vector<double> t, q, one, lin;
    for (int i = 0; i <= 3000; ++i) {
        t.push_back(i * 1e-4);
        q.push_back(std::sin(2 * M_PI * 10 * t.back() - 0.3));
        one.push_back(1.0);
        lin.push_back(t.back());
    }
    const auto c = integrate_whole_cycles(t, q, one, lin);
    REQUIRE(c.cycles == 2);
    // sin(2π 10 t − 0.3) crosses its (near-zero) mean upwards at t = (0.3/2π + k)/10
    CHECK(c.t_first == Approx(0.3 / (2 * M_PI) / 10).margin(2e-5));
    CHECK(c.a == Approx(c.t_last - c.t_first).epsilon(1e-12));
    CHECK(c.b == Approx(0.5 * (c.t_last * c.t_last - c.t_first * c.t_first)).epsilon(1e-12));
    // a constant marker has no crossing: the per-cycle keys are undefined
    MockStepView v = two_cells();
    FlowWork fw("flow_rate_m2_s");
    auto r = play(fw, v, 200, 1e-4, [](MockStepView& s, int n) {
        s.q = 1e-2;
        s.power = 1e-3 * n;
    });
    CHECK(r.at("flow_work_cycles") == 0);
    CHECK(std::isnan(r.at("flow_work_per_cycle_j_m")));
    CHECK(std::isnan(r.at("flow_work_dissipated_fraction")));
    CHECK(r.at("flow_power_mean_w_m") == Approx(1e-3 * 150).epsilon(1e-12));
    CHECK_THROWS_AS(FlowWork(""), vfsim::Error);
}

TEST_CASE("flow_work: a restarted run reports exactly what an uninterrupted one does", "[flow_work]") {
    MockStepView v = two_cells();
    auto make = [] { return std::make_unique<FlowWork>("flow_rate_m2_s"); };
    auto whole = make();
    const auto ref = play(*whole, v, 4000, 5e-6, fill);
    for (const int k : {0, 1999, 2000, 3333, 3999}) {
        CAPTURE(k);
        CHECK(vfsim::testing::identical(vfsim::testing::play_with_restart(make, v, 4000, 5e-6, fill, k), ref));
    }
    FlowWork other("flow_rate_m2_s");
    CHECK_THROWS_AS(other.load_state(""), vfsim::Error);
}
