// Tests of the glottal-width measures (physics-spec §7.2–7.3, window W_A of
// shared/reference/README.md) on synthetic signals with known answers.
//
// Tolerances: signals whose peaks fall on samples give exact periods, so f0 is compared to
// round-off (1e-12); an incommensurate sine has peak positions quantised to ±Δt/2, which
// bounds the f0 error by about one sample over the window (< 0.1 %).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <numbers>

#include <vfsim/error.hpp>

#include "../../../tests/support/mock_step_view.hpp"
#include "glottal_width.hpp"

using vfsim::post::estimate_f0;
using vfsim::post::find_peaks;
using vfsim::post::GlottalWidth;
using vfsim::testing::MockStepView;
using vfsim::testing::play;

namespace {
constexpr double pi = std::numbers::pi;
}

TEST_CASE("glottal_width: find_peaks follows scipy semantics", "[glottal_width]") {
    // strict rise, plateau midpoint, a shoulder (plateau followed by a rise) is not a peak
    CHECK(find_peaks({0, 1, 0, 2, 2, 2, 0, 3, 3, 4, 0, 1}) == std::vector<int>{1, 4, 9});
    CHECK(find_peaks({0, 2, 2, 0}) == std::vector<int>{1});        // even plateau: ⌊(1+2)/2⌋
    CHECK(find_peaks({0, 2, 2, 2, 2, 0}) == std::vector<int>{2});  // ⌊(1+4)/2⌋
    CHECK(find_peaks({0, 1, 1, 2, 0}) == std::vector<int>{3});
    CHECK(find_peaks({3, 1, 0}).empty());  // the first sample never qualifies
    CHECK(find_peaks({0, 1, 2}).empty());  // nor the last
    CHECK(find_peaks({0, 2, 2}).empty());  // a plateau running into the end
    CHECK(find_peaks({2, 2, 1}).empty());  // a plateau starting at the first sample
    CHECK(find_peaks({1, 1, 1, 1}).empty());
    CHECK(find_peaks({}).empty());
    CHECK(find_peaks({1}).empty());
    CHECK(find_peaks({0, 1}).empty());
}

TEST_CASE("glottal_width: sine with peaks on samples, window = second half", "[glottal_width]") {
    // 10 000 steps of 5e-5 s; W_A = samples 5000 … 10 000. Second half: 100 Hz (200 samples a
    // period, peaks at 50 + 200k), amplitude 2·0.4 mm. First half: 300 Hz and a spike at
    // sample 4999 (the last sample outside the window) that must not count.
    GlottalWidth gw(0.8);
    MockStepView v;
    const double dt = 5e-5, g0 = 0.5e-3, a = 0.4e-3;
    auto r = play(gw, v, 10000, dt, [&](MockStepView& s, int n) {
        const double t = n * dt;
        if (n < 5000)
            s.width = g0 + 2 * a * std::sin(2 * pi * 300 * t) + (n == 4999 ? 1.0 : 0.0);
        else
            s.width = g0 + a * std::sin(2 * pi * 100 * t);
    });
    CHECK(r.at("f0_hz") == Approx(100.0).epsilon(1e-12));
    CHECK(r.at("f0_std_hz") == Approx(0.0).margin(1e-9));
    CHECK(r.at("glottal_width_amplitude_m") == Approx(2 * a).epsilon(1e-12));
    CHECK(r.scalars.size() == 3);
    CHECK(r.fields.empty());
}

TEST_CASE("glottal_width: incommensurate sine gives f0 to 0.1 %", "[glottal_width]") {
    for (const double f : {97.3, 146.343, 211.7}) {
        GlottalWidth gw(0.8);
        MockStepView v;
        const double dt = 5e-5;
        auto r = play(gw, v, 10000, dt,
                      [&](MockStepView& s, int n) { s.width = 3e-4 + 5e-4 * std::sin(2 * pi * f * n * dt + 0.3); });
        CAPTURE(f);
        CHECK(std::abs(r.at("f0_hz") / f - 1) < 1e-3);
        CHECK(r.at("f0_std_hz") < 0.01 * f);  // periods differ by at most one sample
        // sampled max − min is within a (π f Δt)² fraction of 2a
        CHECK(r.at("glottal_width_amplitude_m") == Approx(1e-3).epsilon(std::pow(pi * f * dt, 2)));
    }
}

TEST_CASE("glottal_width: flat-topped peaks use the plateau midpoint", "[glottal_width]") {
    // Period of 100 samples; in period j the top is a plateau of 4 samples (j even) or 5
    // samples (j odd) starting at offset 10, so the peaks sit at 100j + 11 and 100j + 12:
    // the periods alternate between 101 Δt and 99 Δt.
    const double dt = 1e-4;
    const int total = 2000;  // W_A = 1000 … 2000: periods j = 10 … 19
    GlottalWidth gw(0.8);
    MockStepView v;
    auto r = play(gw, v, total, dt, [&](MockStepView& s, int n) {
        const int j = n / 100, k = n % 100;
        const int len = j % 2 == 0 ? 4 : 5;
        if (k >= 10 && k < 10 + len)
            s.width = 1e-3;  // the flat top: exactly equal samples
        else if (k < 10)
            s.width = 1e-4 * k;  // rising flank
        else
            s.width = std::max(0.0, 1e-3 - 2e-5 * (k - 9 - len));  // falling flank
    });
    // kept peaks: 1011, 1112, 1211, …, 1912 → 9 periods: 101, 99, 101, … (5 × 101, 4 × 99)
    const double f_a = 1 / (101 * dt), f_b = 1 / (99 * dt);
    const double mean = (5 * f_a + 4 * f_b) / 9;
    const double var = (5 * (f_a - mean) * (f_a - mean) + 4 * (f_b - mean) * (f_b - mean)) / 9;
    CHECK(r.at("f0_hz") == Approx(mean).epsilon(1e-12));
    CHECK(r.at("f0_std_hz") == Approx(std::sqrt(var)).epsilon(1e-9));
    CHECK(r.at("glottal_width_amplitude_m") == Approx(1e-3).epsilon(1e-12));
}

TEST_CASE("glottal_width: peaks below 0.8 max are dropped, 0.8 max is kept", "[glottal_width]") {
    // Big peaks (1.0) every 40 samples at 20 + 40k; between them small peaks at 40k: 0.79
    // (dropped) or, in the second signal, 0.8 (kept, ≥ threshold).
    for (const double small : {0.79, 0.8}) {
        std::vector<double> x(401, 0.0);
        for (int k = 0; k < 10; ++k) x[20 + 40 * k] = 1.0;
        for (int k = 1; k < 10; ++k) x[40 * k] = small;
        const auto e = estimate_f0(x, 1e-3, 0.8);
        CAPTURE(small);
        if (small < 0.8) {
            CHECK(e.peaks.size() == 10);
            CHECK(e.f0_hz == Approx(1 / 0.040).epsilon(1e-12));
        } else {
            CHECK(e.peaks.size() == 19);
            CHECK(e.f0_hz == Approx(1 / 0.020).epsilon(1e-12));
        }
        CHECK(e.f0_std_hz == Approx(0.0).margin(1e-9));
    }
}

TEST_CASE("glottal_width: fewer than two peaks give NaN f0", "[glottal_width]") {
    const double dt = 1e-4;
    SECTION("monotone signal: no peak") {
        GlottalWidth gw(0.8);
        MockStepView v;
        auto r = play(gw, v, 100, dt, [](MockStepView& s, int n) { s.width = 1e-3 - 1e-6 * n; });
        CHECK(std::isnan(r.at("f0_hz")));
        CHECK(std::isnan(r.at("f0_std_hz")));
        CHECK(r.at("glottal_width_amplitude_m") == Approx(50 * 1e-6).epsilon(1e-9));  // samples 50 … 100
    }
    SECTION("one peak in the window") {
        GlottalWidth gw(0.8);
        MockStepView v;
        auto r = play(gw, v, 100, dt, [](MockStepView& s, int n) { s.width = n == 70 ? 2e-3 : 1e-3; });
        CHECK(std::isnan(r.at("f0_hz")));
        CHECK(r.at("glottal_width_amplitude_m") == Approx(1e-3).epsilon(1e-12));
    }
    SECTION("a static run: one sample") {
        GlottalWidth gw(0.8);
        MockStepView v;
        auto r = play(gw, v, 0, dt, [](MockStepView& s, int) { s.width = 6e-4; });
        CHECK(std::isnan(r.at("f0_hz")));
        CHECK(r.at("glottal_width_amplitude_m") == 0.0);
    }
}

TEST_CASE("glottal_width: no glottis and bad parameters are refused", "[glottal_width]") {
    GlottalWidth gw(0.8);
    MockStepView v;
    v.glottis = false;
    std::vector<double> row;
    CHECK_THROWS_AS(gw.observe(v, row.data()), vfsim::Error);
    CHECK_THROWS_AS(GlottalWidth(0.0), vfsim::Error);
    CHECK_THROWS_AS(GlottalWidth(1.5), vfsim::Error);
    CHECK_THROWS_AS(GlottalWidth(NAN), vfsim::Error);
}

TEST_CASE("glottal_width: a restarted run reports exactly what an uninterrupted one does", "[glottal_width]") {
    const double dt = 5e-5;
    auto fill = [&](MockStepView& s, int n) { s.width = 3e-4 + 5e-4 * std::sin(2 * pi * 146.3 * n * dt); };
    auto make = [] { return std::make_unique<GlottalWidth>(0.8); };
    MockStepView v;
    auto whole = make();
    const auto ref = play(*whole, v, 4000, dt, fill);
    for (const int k : {0, 1999, 2000, 3137, 3999}) {
        CAPTURE(k);
        CHECK(vfsim::testing::identical(vfsim::testing::play_with_restart(make, v, 4000, dt, fill, k), ref));
    }
    GlottalWidth g(0.8);
    CHECK_THROWS_AS(g.load_state(""), vfsim::Error);
    CHECK_THROWS_AS(g.load_state(whole->save_state().substr(0, 30)), vfsim::Error);
    CHECK_THROWS_AS(g.load_state(whole->save_state() + "x"), vfsim::Error);
}
