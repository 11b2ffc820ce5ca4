// Tests of the collision postprocessor (physics-spec §7.7, window W_A) on a hand-built contact
// history whose answers are worked out below. Tolerances: round-off only (1e-12 relative).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

#include <vfsim/error.hpp>

#include "../../../tests/support/mock_step_view.hpp"
#include "collision.hpp"

using vfsim::ContactFacet;
using vfsim::post::Collision;
using vfsim::testing::MockStepView;
using vfsim::testing::play;

namespace {

ContactFacet facet(int cell, double length) {
    ContactFacet f;
    f.cell = cell;
    f.length = length;
    return f;
}

/// Four cells; contact facets f0 (cell 0, 0.1 mm), f1 (cell 0, 0.2 mm), f2 (cell 1, 0.1 mm),
/// f3 (cell 2, 0.3 mm); cell 3 has none.
MockStepView contact_mesh() {
    MockStepView v;
    v.cells.resize(4);
    for (auto& c : v.cells) c.area = 1e-6;
    v.facets = {facet(0, 1e-4), facet(0, 2e-4), facet(1, 1e-4), facet(2, 3e-4)};
    return v;
}

void set(MockStepView& v, int i, double pa, double pb) {
    v.facets[i].pressure_a = pa;
    v.facets[i].pressure_b = pb;
}

}  // namespace

TEST_CASE("collision: hand-built contact history", "[collision]") {
    // 9 steps of 1 ms: N_t = 10, W_A = n = 5 … 9.
    //   n = 2 (outside W_A): f3 (1000, 0)          → counts for cq_all only
    //   n = 6: f0 (200, 400), f1 (400, 0)          → F = 0.03 + 0.04 = 0.07 N/m, A_c = 3e-4 m,
    //                                                 P = 233.3 Pa; p_c(0) = 0.07/3e-4
    //   n = 7: f0 (100, 100), f2 (0, 600)          → F = 0.01 + 0.03 = 0.04, A_c = 2e-4, P = 200;
    //                                                 p_c(0) = 0.01/3e-4, p_c(1) = 0.03/1e-4 = 300
    //   n = 9: f3 (50, 0)                          → F = 0.0075, A_c = 3e-4, P = 25; p_c(2) = 25
    MockStepView v = contact_mesh();
    auto fill = [](MockStepView& s, int n) {
        for (int i = 0; i < 4; ++i) set(s, i, 0, 0);
        if (n == 2) set(s, 3, 1000, 0);
        if (n == 6) set(s, 0, 200, 400), set(s, 1, 400, 0);
        if (n == 7) set(s, 0, 100, 100), set(s, 2, 0, 600);
        if (n == 9) set(s, 3, 50, 0);
    };
    Collision c;
    auto r = play(c, v, 9, 1e-3, fill);

    const double h = 1e-3;
    const double P[5] = {0, 0.07 / 3e-4, 0.04 / 2e-4, 0, 0.0075 / 3e-4};  // n = 5 … 9
    const double cq = 3.0 / 5;
    const double trapz = h * (P[0] / 2 + P[1] + P[2] + P[3] + P[4] / 2);
    CHECK(r.at("closed_quotient") == Approx(cq).epsilon(1e-15));
    CHECK(r.at("collision_pressure_mean_pa") == Approx(trapz / (4 * h) / cq).epsilon(1e-12));
    CHECK(r.at("collision_pressure_max_pa") == Approx(300.0).epsilon(1e-12));
    CHECK(r.at("contact_length_mean_m") == Approx((3e-4 + 2e-4 + 3e-4) / 5 / cq).epsilon(1e-12));
    CHECK(r.scalars.size() == 4);

    // cq_all = #{n = 2, 6, 7, 9} / 10 = 0.4; the field is the window mean of p_c over cq_all
    const auto& f = r.fields.at("contact_pressure_mean_pa");
    REQUIRE(f.size() == 4);
    CHECK(f[0] == Approx((0.07 / 3e-4 + 0.01 / 3e-4) / 5 / 0.4).epsilon(1e-12));
    CHECK(f[1] == Approx(300.0 / 5 / 0.4).epsilon(1e-12));
    CHECK(f[2] == Approx(25.0 / 5 / 0.4).epsilon(1e-12));  // the n = 2 contact is outside W_A
    CHECK(f[3] == 0.0);
}

TEST_CASE("collision: a facet counts in the length once one node penetrates", "[collision]") {
    // Every window sample: f1 with one node at 500 Pa → A_c = 2e-4 m, F = 2e-4 · 250, P = 250.
    MockStepView v = contact_mesh();
    Collision c;
    auto r = play(c, v, 20, 1e-4, [](MockStepView& s, int) { set(s, 1, 0, 500); });
    CHECK(r.at("closed_quotient") == 1.0);
    CHECK(r.at("collision_pressure_mean_pa") == Approx(250.0).epsilon(1e-12));
    CHECK(r.at("contact_length_mean_m") == Approx(2e-4).epsilon(1e-12));
    CHECK(r.at("collision_pressure_max_pa") == Approx(2e-4 * 250 / 3e-4).epsilon(1e-12));  // cell 0: f0 + f1
    CHECK(r.fields.at("contact_pressure_mean_pa")[0] == Approx(2e-4 * 250 / 3e-4).epsilon(1e-12));
}

TEST_CASE("collision: no contact in the window gives NaN", "[collision]") {
    MockStepView v = contact_mesh();
    Collision c;
    auto r = play(c, v, 9, 1e-3, [](MockStepView& s, int n) {
        for (int i = 0; i < 4; ++i) set(s, i, 0, 0);
        if (n == 1) set(s, 0, 10, 10);  // before the window only
    });
    CHECK(r.at("closed_quotient") == 0.0);
    CHECK(std::isnan(r.at("collision_pressure_mean_pa")));
    CHECK(std::isnan(r.at("collision_pressure_max_pa")));
    CHECK(std::isnan(r.at("contact_length_mean_m")));
    for (double x : r.fields.at("contact_pressure_mean_pa")) CHECK(x == 0.0);
}

TEST_CASE("collision: a run without contact facets is refused", "[collision]") {
    MockStepView v;
    v.cells.resize(1);
    Collision c;
    std::vector<double> row;
    CHECK_THROWS_AS(c.observe(v, row.data()), vfsim::Error);
}

TEST_CASE("collision: a restarted run reports exactly what an uninterrupted one does", "[collision]") {
    MockStepView v = contact_mesh();
    auto fill = [](MockStepView& s, int n) {
        for (int i = 0; i < 4; ++i)
            set(s, i, std::max(0.0, 300 * std::sin(0.4 * n + i)), std::max(0.0, 200 * std::cos(0.3 * n - i)));
    };
    auto make = [] { return std::make_unique<Collision>(); };
    auto whole = make();
    const auto ref = play(*whole, v, 60, 1e-3, fill);
    for (const int k : {0, 29, 30, 47, 59}) {
        CAPTURE(k);
        CHECK(vfsim::testing::identical(vfsim::testing::play_with_restart(make, v, 60, 1e-3, fill, k), ref));
    }
    Collision other;
    CHECK_THROWS_AS(other.load_state("collision/1"), vfsim::Error);
}
