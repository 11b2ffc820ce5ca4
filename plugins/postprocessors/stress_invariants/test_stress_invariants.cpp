// Tests of the stress_invariants postprocessor (models spec §5) on known 3×3 stress states and a
// mock run with known per-cell histories. Tolerances: round-off only (1e-12 relative).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include <vfsim/error.hpp>

#include "../../../tests/support/mock_step_view.hpp"
#include "../common/stress.hpp"
#include "stress_invariants.hpp"

using vfsim::Mat3;
using vfsim::post::hydrostatic_pressure;
using vfsim::post::stress_invariants;
using vfsim::post::StressInvariantsMeasure;
using vfsim::testing::MockStepView;
using vfsim::testing::play;

namespace {

Mat3 sym(double xx, double yy, double zz, double xy, double yz = 0, double zx = 0) {
    Mat3 s;
    s << xx, xy, zx, xy, yy, yz, zx, yz, zz;
    return s;
}

}  // namespace

TEST_CASE("stress_invariants: known stress states", "[stress_invariants]") {
    SECTION("principal axes: I1 = Σσ_i, I2 = σ1σ2 + σ2σ3 + σ3σ1, I3 = σ1σ2σ3") {
        const auto inv = stress_invariants(sym(300.0, -100.0, 50.0, 0));
        CHECK(inv.i1 == Approx(250.0).epsilon(1e-14));
        CHECK(inv.i2 == Approx(300.0 * -100 + -100.0 * 50 + 50.0 * 300).epsilon(1e-14));
        CHECK(inv.i3 == Approx(300.0 * -100 * 50).epsilon(1e-14));
        CHECK(hydrostatic_pressure(sym(300.0, -100.0, 50.0, 0)) == Approx(-250.0 / 3).epsilon(1e-14));
    }
    SECTION("invariant under a rotation of the axes") {
        const Mat3 s = sym(400.0, -120.0, 90.0, 75.0, -30.0, 20.0);
        const double a = 0.7, b = -0.4;
        const Mat3 Rz = (Mat3() << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1).finished();
        const Mat3 Rx = (Mat3() << 1, 0, 0, 0, std::cos(b), -std::sin(b), 0, std::sin(b), std::cos(b)).finished();
        const Mat3 Q = Rz * Rx;
        const auto p = stress_invariants(s), q = stress_invariants(Q * s * Q.transpose());
        CHECK(q.i1 == Approx(p.i1).epsilon(1e-12));
        CHECK(q.i2 == Approx(p.i2).epsilon(1e-12));
        CHECK(q.i3 == Approx(p.i3).epsilon(1e-12));
        // and they are the characteristic polynomial's coefficients: det(σ − λI) = −λ³ + I1λ² − I2λ + I3
        for (const double lambda : {-200.0, 13.0, 350.0}) {
            const double det = (s - lambda * Mat3::Identity()).determinant();
            CHECK(det ==
                  Approx(-lambda * lambda * lambda + p.i1 * lambda * lambda - p.i2 * lambda + p.i3).epsilon(1e-11));
        }
    }
    SECTION("pure shear: I1 = I3 = 0, I2 = −τ², no hydrostatic pressure") {
        const auto inv = stress_invariants(sym(0, 0, 0, 120.0));
        CHECK(inv.i1 == 0.0);
        CHECK(inv.i2 == Approx(-14400.0).epsilon(1e-14));
        CHECK(inv.i3 == Approx(0.0).margin(1e-9));
    }
    SECTION("compression is a positive hydrostatic pressure") {
        CHECK(hydrostatic_pressure(sym(-3e3, -3e3, -3e3, 500.0)) == Approx(3e3).epsilon(1e-14));
    }
}

TEST_CASE("stress_invariants: region and cell means over the window, elastic + viscous", "[stress_invariants]") {
    // Two cover cells and a body cell; the stresses scale with n. W_A of 10 steps = n = 5 … 10.
    //   cell 0 (A = 1e-6): σ_el = diag(−100, −40, −60) n, σ_v = 0
    //   cell 1 (A = 3e-6): σ_el = 0, σ_v = diag(30, 0, 0) n + shear 20 n
    //   cell 2 (body):     σ_el = diag(10, 20, 30) n
    // Before the window the stresses are 1e7 times larger, which must not count.
    MockStepView v;
    v.cells.resize(3);
    v.cells[0].area = 1e-6;
    v.cells[1].area = 3e-6;
    v.cells[2].area = 2e-6;
    v.cells[2].region = "body";
    auto fill = [](MockStepView& s, int n) {
        const double g = n < 5 ? 1e7 : n;
        s.cells[0].sigma_el = sym(-100 * g, -40 * g, -60 * g, 0);
        s.cells[0].sigma_v = Mat3::Zero();
        s.cells[1].sigma_el = Mat3::Zero();
        s.cells[1].sigma_v = sym(30 * g, 0, 0, 20 * g);
        s.cells[2].sigma_el = sym(10 * g, 20 * g, 30 * g, 0);
        s.cells[2].sigma_v = Mat3::Zero();
    };
    // means over n = 5 … 10 of n, n², n³
    const double m1 = 7.5, m2 = (25 + 36 + 49 + 64 + 81 + 100) / 6.0, m3 = (125 + 216 + 343 + 512 + 729 + 1000) / 6.0;
    StressInvariantsMeasure si("cover");
    auto r = play(si, v, 10, 1e-3, fill);
    // cell 0: I1 = −200 n, I2 = (4000 + 2400 + 6000) n², I3 = −240000 n³, p_h = 200/3 n
    // cell 1: I1 = 30 n, I2 = −400 n², I3 = 0, p_h = −10 n
    const auto& f1 = r.fields.at("stress_i1_mean_pa");
    const auto& f2 = r.fields.at("stress_i2_mean_pa2");
    const auto& f3 = r.fields.at("stress_i3_mean_pa3");
    const auto& fp = r.fields.at("hydrostatic_pressure_mean_pa");
    REQUIRE(f1.size() == 3);
    CHECK(f1[0] == Approx(-200 * m1).epsilon(1e-12));
    CHECK(f2[0] == Approx(12400 * m2).epsilon(1e-12));
    CHECK(f3[0] == Approx(-240000 * m3).epsilon(1e-12));
    CHECK(fp[0] == Approx(200.0 / 3 * m1).epsilon(1e-12));
    CHECK(f1[1] == Approx(30 * m1).epsilon(1e-12));
    CHECK(f2[1] == Approx(-400 * m2).epsilon(1e-12));
    CHECK(f3[1] == Approx(0.0).margin(1e-6));
    CHECK(f1[2] == Approx(60 * m1).epsilon(1e-12));
    CHECK(f3[2] == Approx(6000 * m3).epsilon(1e-12));
    CHECK(r.at("stress_i1_cover_mean_pa") == Approx((1e-6 * f1[0] + 3e-6 * f1[1]) / 4e-6).epsilon(1e-12));
    CHECK(r.at("stress_i2_cover_mean_pa2") == Approx((1e-6 * f2[0] + 3e-6 * f2[1]) / 4e-6).epsilon(1e-12));
    CHECK(r.at("stress_i3_cover_mean_pa3") == Approx((1e-6 * f3[0] + 3e-6 * f3[1]) / 4e-6).epsilon(1e-12));
    CHECK(r.at("hydrostatic_cover_mean_pa") == Approx((1e-6 * fp[0] + 3e-6 * fp[1]) / 4e-6).epsilon(1e-12));
    // the largest compression in the cover over W_A: cell 0 at n = 10
    CHECK(r.at("hydrostatic_cover_max_pa") == Approx(2000.0 / 3).epsilon(1e-12));
    CHECK(r.scalars.size() == 5);
    CHECK_THROWS_AS(play(*std::make_unique<StressInvariantsMeasure>("epithelium"), v, 10, 1e-3, fill), vfsim::Error);
    CHECK_THROWS_AS(StressInvariantsMeasure(""), vfsim::Error);
}

TEST_CASE("stress_invariants: a restarted run reports exactly what an uninterrupted one does", "[stress_invariants]") {
    MockStepView v;
    v.cells.resize(3);
    v.cells[0].area = 1e-6, v.cells[1].area = 3e-6, v.cells[2].area = 2e-6;
    v.cells[2].region = "body";
    auto fill = [](MockStepView& s, int n) {
        for (int c = 0; c < 3; ++c) {
            s.cells[c].sigma_el = sym(100 * std::sin(0.3 * n + c), -40.0 * c, 17 * std::cos(0.1 * n), 9.0 * n);
            s.cells[c].sigma_v = sym(0, 0, 0, 3 * std::sin(0.7 * n));
        }
    };
    auto make = [] { return std::make_unique<StressInvariantsMeasure>("cover"); };
    auto whole = make();
    const auto ref = play(*whole, v, 40, 1e-3, fill);
    for (const int k : {0, 19, 20, 33, 39}) {
        CAPTURE(k);
        CHECK(vfsim::testing::identical(vfsim::testing::play_with_restart(make, v, 40, 1e-3, fill, k), ref));
    }
    StressInvariantsMeasure other("cover");
    CHECK_THROWS_AS(other.load_state(""), vfsim::Error);
}

TEST_CASE("stress_invariants: the view's bulk stresses give what the per-cell calls give", "[stress_invariants]") {
    const MockStepView v = vfsim::testing::cover_and_body(3);
    const auto fill = vfsim::testing::full_stresses;
    vfsim::testing::MockResults b;
    CHECK(vfsim::testing::same_with_bulk_store([] { return std::make_unique<StressInvariantsMeasure>("cover"); }, v, 30,
                                               1e-3, fill, b));
    const auto& field = b.fields.at("stress_i3_mean_pa3");  // I₃ = det σ reads all six slots
    REQUIRE(field.size() == 3);
    for (int c = 0; c < 3; ++c)
        CHECK(field[c] == Approx(vfsim::testing::window_mean(v, 30, fill, c, [](const vfsim::testing::MockCell& m) {
                              return (m.sigma_el + m.sigma_v).determinant();
                          })).epsilon(1e-12));
}
