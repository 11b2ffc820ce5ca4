// Tests of the viscous dissipation postprocessor (physics-spec §7.6) with known strain rates.
//
// Closed form of the trapezoid time average: for w̄(t) = C t² on a uniform grid of spacing h
// over [t0, t1] the trapezoid rule overestimates ∫ by (t1 − t0) h² C/6, so
//     ∫_trapz w̄ dt / (t1 − t0) = C [ (t1³ − t0³) / (3(t1 − t0)) + h²/6 ],
// which differs from the arithmetic mean C·mean(t_n²): the test tells the two apart.
// Tolerances: round-off only (1e-12 relative).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include <vfsim/error.hpp>

#include "../../../tests/support/mock_step_view.hpp"
#include "viscous_dissipation.hpp"

using vfsim::Mat3;
using vfsim::post::dissipation_rate;
using vfsim::post::ViscousDissipation;
using vfsim::testing::MockStepView;
using vfsim::testing::play;

namespace {

Mat3 sym2(double xx, double yy, double xy) {
    Mat3 s = Mat3::Zero();
    s(0, 0) = xx, s(1, 1) = yy, s(0, 1) = s(1, 0) = xy;
    return s;
}

}  // namespace

TEST_CASE("viscous_dissipation: σ_v : ε̇ of Kelvin–Voigt is η ε̇:ε̇", "[viscous_dissipation]") {
    const double eta = 0.5;                  // Pa·s
    const Mat3 rate = sym2(3.0, -1.0, 2.0);  // 1/s
    // η(ε̇_xx² + ε̇_yy² + 2ε̇_xy²) = 0.5 (9 + 1 + 8) = 9 W/m³
    CHECK(dissipation_rate(eta * rate, rate) == Approx(9.0).epsilon(1e-15));
    // a general viscous stress: the double contraction, not η|ε̇|²
    CHECK(dissipation_rate(sym2(10.0, 0.0, 1.0), sym2(2.0, 5.0, 3.0)) == Approx(10 * 2 + 2 * 1 * 3).epsilon(1e-15));
}

TEST_CASE("viscous_dissipation: trapezoid region mean and per-cell arithmetic means", "[viscous_dissipation]") {
    // 10 steps of h = 1 ms: W_A = n = 5 … 10, t = 5 … 10 ms. Kelvin–Voigt η = 0.5 Pa·s:
    //   cell 0 (cover, A = 1e-6): ε̇ = diag(a, −a) n  → w = η 2a² n²
    //   cell 1 (cover, A = 3e-6): ε̇_xy = b n        → w = η 2b² n²
    //   cell 2 (body,  A = 2e-6): ε̇ = diag(e, 0) n  → w = η e² n²
    // Outside the window the rates are huge and must not count.
    const double eta = 0.5, a = 40.0, b = 10.0, e = 7.0, h = 1e-3;
    MockStepView v;
    v.cells.resize(3);
    v.cells[0].area = 1e-6;
    v.cells[1].area = 3e-6;
    v.cells[2].area = 2e-6;
    v.cells[2].region = "body";
    auto fill = [&](MockStepView& s, int n) {
        const double g = n < 5 ? 1e6 : n;
        s.cells[0].rate = sym2(a * g, -a * g, 0);
        s.cells[1].rate = sym2(0, 0, b * g);
        s.cells[2].rate = sym2(e * g, 0, 0);
        for (auto& c : s.cells) c.sigma_v = eta * c.rate;
    };
    const double t0 = 5 * h, t1 = 10 * h;
    auto trapz_mean = [&](double C) {  // of C t² (t in s)
        return C * ((t1 * t1 * t1 - t0 * t0 * t0) / (3 * (t1 - t0)) + h * h / 6);
    };
    const double mean_n2 = (25.0 + 36 + 49 + 64 + 81 + 100) / 6;
    SECTION("cover") {
        ViscousDissipation vd("cover");
        auto r = play(vd, v, 10, h, fill);
        // w̄ = η 2 n² (1e-6 a² + 3e-6 b²)/4e-6 = C t² with n = t/h
        const double C = eta * 2 * (a * a + 3 * b * b) / 4 / (h * h);
        CHECK(r.at("visc_diss_cover_mean_w_m3") == Approx(trapz_mean(C)).epsilon(1e-12));
        CHECK(std::abs(r.at("visc_diss_cover_mean_w_m3") / (C * h * h * mean_n2) - 1) > 1e-3);  // not arithmetic
        CHECK(r.scalars.size() == 1);
        const auto& f = r.fields.at("viscous_dissipation_mean_w_m3");
        REQUIRE(f.size() == 3);
        CHECK(f[0] == Approx(eta * 2 * a * a * mean_n2).epsilon(1e-12));
        CHECK(f[1] == Approx(eta * 2 * b * b * mean_n2).epsilon(1e-12));
        CHECK(f[2] == Approx(eta * e * e * mean_n2).epsilon(1e-12));
    }
    SECTION("body") {
        ViscousDissipation vd("body");
        auto r = play(vd, v, 10, h, fill);
        CHECK(r.at("visc_diss_body_mean_w_m3") == Approx(trapz_mean(eta * e * e / (h * h))).epsilon(1e-12));
    }
    SECTION("constant rate: both means are that rate") {
        ViscousDissipation vd("cover");
        auto r = play(vd, v, 10, h, [&](MockStepView& s, int) {
            for (auto& c : s.cells) c.rate = sym2(2.0, 0, 1.0), c.sigma_v = eta * c.rate;
        });
        CHECK(r.at("visc_diss_cover_mean_w_m3") == Approx(eta * (4 + 2)).epsilon(1e-12));
        CHECK(r.fields.at("viscous_dissipation_mean_w_m3")[2] == Approx(eta * 6).epsilon(1e-12));
    }
    SECTION("a static run: the one sample") {
        ViscousDissipation vd("cover");
        auto r = play(vd, v, 0, h, [&](MockStepView& s, int) {
            for (auto& c : s.cells) c.rate = Mat3::Zero(), c.sigma_v = Mat3::Zero();
        });
        CHECK(r.at("visc_diss_cover_mean_w_m3") == 0.0);
    }
    SECTION("a region without cells is refused") {
        ViscousDissipation vd("nowhere");
        CHECK_THROWS_AS(play(vd, v, 10, h, fill), vfsim::Error);
    }
}

TEST_CASE("viscous_dissipation: a restarted run reports exactly what an uninterrupted one does",
          "[viscous_dissipation]") {
    MockStepView v;
    v.cells.resize(3);
    v.cells[0].area = 1e-6, v.cells[1].area = 3e-6, v.cells[2].area = 2e-6;
    v.cells[2].region = "body";
    auto fill = [](MockStepView& s, int n) {
        for (int c = 0; c < 3; ++c) {
            s.cells[c].rate = sym2(10 * std::sin(0.3 * n + c), -4.0 * c, std::cos(0.2 * n));
            s.cells[c].sigma_v = 0.5 * s.cells[c].rate;
        }
    };
    auto make = [] { return std::make_unique<ViscousDissipation>("cover"); };
    auto whole = make();
    const auto ref = play(*whole, v, 40, 1e-3, fill);
    for (const int k : {0, 19, 20, 21, 39}) {
        CAPTURE(k);
        CHECK(vfsim::testing::identical(vfsim::testing::play_with_restart(make, v, 40, 1e-3, fill, k), ref));
    }
    ViscousDissipation other("cover");
    CHECK_THROWS_AS(other.load_state(whole->save_state().substr(0, 12)), vfsim::Error);
}

TEST_CASE("viscous_dissipation: the view's bulk tensors give what the per-cell calls give", "[viscous_dissipation]") {
    // Full symmetric tensors (3D-like, all six components), so the doubled shears are checked.
    auto sym3 = [](double xx, double yy, double zz, double xy, double yz, double xz) {
        Mat3 m;
        m << xx, xy, xz, xy, yy, yz, xz, yz, zz;
        return m;
    };
    MockStepView v;
    v.cells.resize(3);
    v.cells[0].area = 1e-6, v.cells[1].area = 3e-6, v.cells[2].area = 2e-6;
    v.cells[2].region = "body";
    auto fill = [&](MockStepView& s, int n) {
        for (int c = 0; c < 3; ++c) {
            s.cells[c].rate = sym3(10 * std::sin(0.3 * n + c), -4.0 * c, 0.3 * n, std::cos(0.2 * n), 1.0 + c, -0.5 * n);
            s.cells[c].sigma_v = (0.5 + c) * s.cells[c].rate + Mat3::Identity() * (0.1 * n);
        }
    };
    vfsim::testing::MockResults b;
    CHECK(vfsim::testing::same_with_bulk_store([] { return std::make_unique<ViscousDissipation>("cover"); }, v, 30,
                                               1e-3, fill, b));
    const auto& field = b.fields.at("viscous_dissipation_mean_w_m3");  // against the full contraction
    REQUIRE(field.size() == 3);
    for (int c = 0; c < 3; ++c)
        CHECK(field[c] == Approx(vfsim::testing::window_mean(v, 30, fill, c, [](const vfsim::testing::MockCell& m) {
                              return (m.sigma_v.array() * m.rate.array()).sum();
                          })).epsilon(1e-13));
    // σ_v : ε̇ in Voigt form is the full double contraction
    const Mat3 s = sym3(1.0, 2.0, 3.0, 4.0, 5.0, 6.0), e = sym3(-2.0, 0.5, 7.0, 1.5, -3.0, 2.5);
    CHECK(dissipation_rate(s, e) == Approx((s.array() * e.array()).sum()).epsilon(1e-15));
}
