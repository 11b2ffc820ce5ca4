// Tests of the cover volume / mass postprocessor (physics-spec §7.8) on a known homogeneous
// deformation of the static state. Tolerances: round-off only (1e-12 relative).
#include <catch2/catch.hpp>

#include <memory>
#include <vfsim/error.hpp>

#include "../../../tests/support/mock_step_view.hpp"
#include "cover_volume.hpp"

using vfsim::Mat3;
using vfsim::post::CoverVolume;
using vfsim::testing::MockStepView;
using vfsim::testing::play;

namespace {

/// Cover: cells of 2e-6 and 1e-6 m² stretched by F = diag(1.1, 1.2) (J = 1.32), ρ = 1000;
/// body: one cell of 5e-6 m², F = I, ρ = 1100.
MockStepView swollen() {
    MockStepView v;
    v.cells.resize(3);
    v.cells[0].area = 2e-6;
    v.cells[1].area = 1e-6;
    v.cells[2].area = 5e-6;
    v.cells[2].region = "body";
    v.cells[2].density = 1100;
    for (int c : {0, 1}) {
        v.cells[c].F = Mat3::Identity();
        v.cells[c].F(0, 0) = 1.1;
        v.cells[c].F(1, 1) = 1.2;
    }
    return v;
}

}  // namespace

TEST_CASE("cover_volume: homogeneous deformation F = diag(1.1, 1.2) of the static state", "[cover_volume]") {
    MockStepView v = swollen();
    CoverVolume cv("cover");
    // later levels deform the cover differently: only step 0 counts
    auto r = play(cv, v, 5, 1e-3, [](MockStepView& s, int n) {
        if (n > 0) s.cells[0].F(0, 0) = 3.0;
    });
    const double vol = 3e-6 * 1.1 * 1.2;
    CHECK(r.at("cover_volume_m2") == Approx(vol).epsilon(1e-12));
    CHECK(r.at("cover_volume_change_percent") == Approx(32.0).epsilon(1e-12));
    CHECK(r.at("cover_volume_fraction_percent") == Approx(100 * vol / (vol + 5e-6)).epsilon(1e-12));
    CHECK(r.at("cover_mass_kg_per_m") == Approx(1000 * 3e-6).epsilon(1e-12));
    CHECK(r.at("total_mass_kg_per_m") == Approx(1000 * 3e-6 + 1100 * 5e-6).epsilon(1e-12));
    CHECK(r.scalars.size() == 5);
    CHECK(r.fields.empty());
}

TEST_CASE("cover_volume: J is the in-plane determinant; other regions; bad region", "[cover_volume]") {
    MockStepView v = swollen();
    for (auto& c : v.cells) c.F(2, 2) = 1.05;  // not part of the 2D area
    v.cells[2].F(0, 1) = 0.3;                  // simple shear of the body: J = 1
    SECTION("cover") {
        CoverVolume cv("cover");
        auto r = play(cv, v, 0, 1e-3, [](MockStepView&, int) {});
        CHECK(r.at("cover_volume_m2") == Approx(3e-6 * 1.32).epsilon(1e-12));
    }
    SECTION("body") {
        CoverVolume cv("body");
        auto r = play(cv, v, 0, 1e-3, [](MockStepView&, int) {});
        CHECK(r.at("body_volume_m2") == Approx(5e-6).epsilon(1e-12));
        CHECK(r.at("body_volume_change_percent") == Approx(0.0).margin(1e-10));
        CHECK(r.at("body_volume_fraction_percent") == Approx(100 * 5e-6 / (5e-6 + 3.96e-6)).epsilon(1e-12));
        CHECK(r.at("body_mass_kg_per_m") == Approx(1100 * 5e-6).epsilon(1e-12));
    }
    SECTION("a region without cells is refused") {
        CoverVolume cv("ligament");
        CHECK_THROWS_AS(play(cv, v, 0, 1e-3, [](MockStepView&, int) {}), vfsim::Error);
        CHECK_THROWS_AS(CoverVolume(""), vfsim::Error);
    }
}

TEST_CASE("cover_volume: a restarted run reports exactly what an uninterrupted one does", "[cover_volume]") {
    MockStepView v = swollen();
    auto fill = [](MockStepView& s, int n) { s.cells[0].F(0, 0) = 1.1 + 0.01 * n; };
    auto make = [] { return std::make_unique<CoverVolume>("cover"); };
    auto whole = make();
    const auto ref = play(*whole, v, 10, 1e-3, fill);
    for (const int k : {0, 4, 9}) {
        CAPTURE(k);
        CHECK(vfsim::testing::identical(vfsim::testing::play_with_restart(make, v, 10, 1e-3, fill, k), ref));
    }
    CoverVolume other("cover");
    CHECK_THROWS_AS(other.load_state(whole->save_state() + std::string(1, '\0')), vfsim::Error);
}

TEST_CASE("cover_volume: in 3D J = det F of the full 3×3 F (the keys then hold volumes, m³)", "[cover_volume]") {
    MockStepView v = swollen();
    v.dimension = 3;                           // the measures are tet volumes
    for (auto& c : v.cells) c.F(2, 2) = 1.05;  // now part of the volume
    CoverVolume cv("cover");
    auto r = play(cv, v, 1, 1e-3, [](MockStepView&, int) {});
    const double vol = 3e-6 * 1.1 * 1.2 * 1.05;
    CHECK(r.at("cover_volume_m2") == Approx(vol).epsilon(1e-12));
    CHECK(r.at("cover_volume_change_percent") == Approx(100 * (1.1 * 1.2 * 1.05 - 1)).epsilon(1e-12));
    CHECK(r.at("cover_volume_fraction_percent") == Approx(100 * vol / (vol + 5e-6 * 1.05)).epsilon(1e-12));
}
