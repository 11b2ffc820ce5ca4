// Tests of the von Mises postprocessor (physics-spec §7.5) on known 3×3 stress states and a
// mock run with known per-cell histories. Tolerances: round-off only (1e-12 relative).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include <vfsim/error.hpp>

#include "../../../tests/support/mock_step_view.hpp"
#include "von_mises.hpp"

using vfsim::Mat3;
using vfsim::post::von_mises;
using vfsim::post::VonMises;
using vfsim::testing::MockCell;
using vfsim::testing::MockStepView;
using vfsim::testing::play;

namespace {

Mat3 sym(double xx, double yy, double zz, double xy, double yz = 0, double zx = 0) {
    Mat3 s;
    s << xx, xy, zx, xy, yy, yz, zx, yz, zz;
    return s;
}

/// The textbook form sqrt(½[(σ1−σ2)² + (σ2−σ3)² + (σ3−σ1)²] + 3(τxy² + τyz² + τzx²)).
double textbook(const Mat3& s) {
    const double d = std::pow(s(0, 0) - s(1, 1), 2) + std::pow(s(1, 1) - s(2, 2), 2) + std::pow(s(2, 2) - s(0, 0), 2);
    return std::sqrt(0.5 * d + 3 * (s(0, 1) * s(0, 1) + s(1, 2) * s(1, 2) + s(0, 2) * s(0, 2)));
}

}  // namespace

TEST_CASE("von_mises: known stress states", "[von_mises]") {
    SECTION("uniaxial: σ_vm = |σ|") {
        CHECK(von_mises(sym(250.0, 0, 0, 0)) == Approx(250.0).epsilon(1e-14));
        CHECK(von_mises(sym(0, -300.0, 0, 0)) == Approx(300.0).epsilon(1e-14));
    }
    SECTION("pure shear: σ_vm = √3 |τ|") {
        CHECK(von_mises(sym(0, 0, 0, 120.0)) == Approx(std::sqrt(3.0) * 120).epsilon(1e-14));
        CHECK(von_mises(sym(0, 0, 0, 0, -40.0)) == Approx(std::sqrt(3.0) * 40).epsilon(1e-14));
        // the same state in principal axes: σ1 = τ, σ2 = −τ
        CHECK(von_mises(sym(120.0, -120.0, 0, 0)) == Approx(std::sqrt(3.0) * 120).epsilon(1e-14));
    }
    SECTION("hydrostatic: σ_vm = 0") {
        CHECK(von_mises(sym(-1e4, -1e4, -1e4, 0)) == Approx(0.0).margin(1e-10));
        // a hydrostatic part does not change σ_vm
        CHECK(von_mises(sym(250.0 - 7e3, -7e3, -7e3, 0)) == Approx(250.0).epsilon(1e-11));
    }
    SECTION("plane strain with σ_zz = ν(σ_xx + σ_yy)") {
        const double xx = 400, yy = -100, nu = 0.45, xy = 80;
        const Mat3 s = sym(xx, yy, nu * (xx + yy), xy);
        CHECK(von_mises(s) == Approx(textbook(s)).epsilon(1e-14));
        // without σ_zz the value is different: σ_zz matters
        CHECK(std::abs(von_mises(sym(xx, yy, 0, xy)) - von_mises(s)) > 10.0);
        // hand value: ½[(500)² + (−100 − 135)² + (135 − 400)²] + 3·80²
        CHECK(von_mises(s) == Approx(std::sqrt(0.5 * (250000.0 + 55225.0 + 70225.0) + 19200.0)).epsilon(1e-14));
    }
}

TEST_CASE("von_mises: region and cell means over the window, elastic + viscous", "[von_mises]") {
    // Three cells; the stresses scale with the sample n. W_A of 10 steps = n = 5 … 10.
    //   cell 0 (cover, A = 1e-6): σ_el uniaxial 100 n                → σ_vm = 100 n
    //   cell 1 (cover, A = 3e-6): σ_el = 0, σ_v = η ε̇ shear 20 n    → σ_vm = √3 · 20 n
    //   cell 2 (body,  A = 2e-6): σ_el = diag(−50, −50, −20) n (with σ_zz), σ_v = diag(−30, 0, 0) n
    //                             → σ = diag(−80, −50, −20) n, σ_vm = √(½(30² + 30² + 60²)) n = 30√3 n
    // Before the window the stresses are 1e9 Pa, which must not count.
    MockStepView v;
    v.cells.resize(3);
    v.cells[0].area = 1e-6;
    v.cells[1].area = 3e-6;
    v.cells[2].area = 2e-6;
    v.cells[2].region = "body";
    auto fill = [](MockStepView& s, int n) {
        const double g = n < 5 ? 1e7 : n;
        s.cells[0].sigma_el = sym(100 * g, 0, 0, 0);
        s.cells[0].sigma_v = Mat3::Zero();
        s.cells[1].sigma_el = Mat3::Zero();
        s.cells[1].sigma_v = sym(0, 0, 0, 20 * g);
        s.cells[2].sigma_el = sym(-50 * g, -50 * g, -20 * g, 0);
        s.cells[2].sigma_v = sym(-30 * g, 0, 0, 0);
    };
    const double n_mean = 7.5;  // mean of 5 … 10
    SECTION("cover") {
        VonMises vm("cover");
        auto r = play(vm, v, 10, 1e-3, fill);
        const double cover = n_mean * (1e-6 * 100 + 3e-6 * std::sqrt(3.0) * 20) / 4e-6;
        CHECK(r.at("vm_cover_mean_pa") == Approx(cover).epsilon(1e-12));
        CHECK(r.scalars.size() == 1);
        const auto& f = r.fields.at("von_mises_mean_pa");
        REQUIRE(f.size() == 3);
        CHECK(f[0] == Approx(100 * n_mean).epsilon(1e-12));
        CHECK(f[1] == Approx(std::sqrt(3.0) * 20 * n_mean).epsilon(1e-12));
        CHECK(f[2] == Approx(30 * std::sqrt(3.0) * n_mean).epsilon(1e-12));
        // the scalar is the area average of the cell field
        CHECK(r.at("vm_cover_mean_pa") == Approx((1e-6 * f[0] + 3e-6 * f[1]) / 4e-6).epsilon(1e-12));
    }
    SECTION("body") {
        VonMises vm("body");
        auto r = play(vm, v, 10, 1e-3, fill);
        CHECK(r.at("vm_body_mean_pa") == Approx(30 * std::sqrt(3.0) * n_mean).epsilon(1e-12));
    }
    SECTION("a region without cells is refused") {
        VonMises vm("epithelium");
        CHECK_THROWS_AS(play(vm, v, 10, 1e-3, fill), vfsim::Error);
        CHECK_THROWS_AS(VonMises(""), vfsim::Error);
    }
}

TEST_CASE("von_mises: a restarted run reports exactly what an uninterrupted one does", "[von_mises]") {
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
    auto make = [] { return std::make_unique<VonMises>("cover"); };
    auto whole = make();
    const auto ref = play(*whole, v, 40, 1e-3, fill);
    for (const int k : {0, 19, 20, 33, 39}) {
        CAPTURE(k);
        CHECK(vfsim::testing::identical(vfsim::testing::play_with_restart(make, v, 40, 1e-3, fill, k), ref));
    }
    VonMises other("cover");
    CHECK_THROWS_AS(other.load_state(""), vfsim::Error);
}

TEST_CASE("von_mises: the view's bulk stresses give what the per-cell calls give", "[von_mises]") {
    // Full symmetric stresses (all six components), so every Voigt slot is read.
    const MockStepView v = vfsim::testing::cover_and_body(4);
    const auto fill = vfsim::testing::full_stresses;
    vfsim::testing::MockResults b;
    CHECK(
        vfsim::testing::same_with_bulk_store([] { return std::make_unique<VonMises>("cover"); }, v, 30, 1e-3, fill, b));
    const auto& field = b.fields.at("von_mises_mean_pa");  // against the textbook formula
    REQUIRE(field.size() == 4);
    for (int c = 0; c < 4; ++c)
        CHECK(field[c] == Approx(vfsim::testing::window_mean(v, 30, fill, c, [](const MockCell& m) {
                              return textbook(m.sigma_el + m.sigma_v);
                          })).epsilon(1e-13));
    // and the Voigt formula is the textbook one: sqrt(3/2 σ_dev : σ_dev)
    const Mat3 s = sym(120.0, -35.0, 60.0, 42.0, -17.0, 8.0);
    const Mat3 dev = s - (s.trace() / 3.0) * Mat3::Identity();
    CHECK(von_mises(s) == Approx(std::sqrt(1.5 * (dev.array() * dev.array()).sum())).epsilon(1e-14));
}
