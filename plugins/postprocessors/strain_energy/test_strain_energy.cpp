// Tests of the strain_energy postprocessor: S:E against the SVK closed form, the velocity
// gradient of a linear velocity field recovered exactly, 2 S:Ĕ equal to the reference's
// S(E):Ĕ + S(Ĕ):E for the swelling SVK at v = 1, window means and maxima, restart equivalence.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "../../../materials/swelling_svk/swelling_svk.hpp"
#include "../../../tests/support/mock_step_view.hpp"
#include "strain_energy.hpp"

using namespace vfsim;
using vfsim::post::StrainEnergy;
using vfsim::testing::MockStepView;
using vfsim::testing::play;

namespace {

Mat3 cauchy(const Material& m, const Mat3& F) {
    Mat3 S;
    REQUIRE(m.stress({F, 1.0}, S, nullptr) == Status::ok);
    return F * S * F.transpose() / F.determinant();
}

Mat3 green(const Mat3& F) { return 0.5 * (F.transpose() * F - Mat3::Identity()); }

// Three cells on four nodes of a 2D model.
MockStepView three_cells() {
    MockStepView v;
    v.ref = {Vec3(0, 0, 0), Vec3(1e-3, 0, 0), Vec3(0, 2e-3, 0), Vec3(1e-3, 1e-3, 0)};
    v.vel.assign(4, Vec3::Zero());
    v.cells.resize(3);
    v.cells[0].nodes = {0, 1, 2}, v.cells[1].nodes = {1, 3, 2}, v.cells[2].nodes = {0, 1, 3};
    for (auto& c : v.cells) c.area = 1e-6;
    v.cells[2].region = "body";
    return v;
}

}  // namespace

TEST_CASE("strain_energy: S:E of the SVK law and 2 S:Ĕ as the reference's rate at v = 1", "[strain_energy]") {
    laws::SwellingSVKParameters p;
    p.E = 2.5e3, p.nu = 0.45, p.v = 1.0, p.stiffness_law = laws::StiffnessLaw::power;
    const laws::SwellingSVK law(p);
    Mat3 F = Mat3::Identity();
    F(0, 0) = 1.05, F(0, 1) = 0.03, F(1, 1) = 0.96, F(2, 2) = 1.02, F(1, 2) = 0.01;
    const Mat3 E = green(F);
    Mat3 S;
    REQUIRE(law.stress({F, 1.0}, S, nullptr) == Status::ok);
    CHECK(post::strain_energy_density(F, cauchy(law, F)) == Approx((S.array() * E.array()).sum()).epsilon(1e-12));
    // SVK: S = λ tr E I + 2μ E, so S:E = λ (tr E)² + 2μ E:E.
    const double lam = law.lambda(), mu = law.mu();
    CHECK(post::strain_energy_density(F, cauchy(law, F)) ==
          Approx(lam * E.trace() * E.trace() + 2 * mu * (E.array() * E.array()).sum()).epsilon(1e-12));
    // The reference's ẇ = S(E):Ĕ + S(Ĕ):E with S(X) = λ tr X I + 2μ X (v = 1).
    Mat3 L;
    L << 3.0, -1.0, 0.5, 2.0, 1.0, 0.0, -0.5, 0.2, 4.0;
    const Mat3 Eb = 0.5 * (L + L.transpose() + L.transpose() * L);
    auto S_of = [&](const Mat3& X) { return (lam * X.trace() * Mat3::Identity() + 2 * mu * X).eval(); };
    const double ref = (S_of(E).array() * Eb.array()).sum() + (S_of(Eb).array() * E.array()).sum();
    CHECK(post::strain_energy_rate(F, cauchy(law, F), L) == Approx(ref).epsilon(1e-12));
}

TEST_CASE("strain_energy: the velocity gradient of a linear field, in 2D and 3D", "[strain_energy]") {
    MockStepView v = three_cells();
    Mat3 G = Mat3::Zero();
    G.topLeftCorner<2, 2>() << 3.0, -2.0, 0.5, 7.0;
    for (size_t n = 0; n < v.ref.size(); ++n) v.vel[n] = G * v.ref[n] + Vec3(0.1, -0.2, 0);
    for (int c = 0; c < 3; ++c) CHECK((post::velocity_gradient(v, c) - G).norm() < 1e-9 * G.norm());
}

TEST_CASE("strain_energy: window means and maxima per cell, and a restart", "[strain_energy]") {
    MockStepView v = three_cells();
    // σ_el and F chosen per step: w = S:E known from a SVK law; outside W_A they must not count.
    laws::SwellingSVKParameters p;
    p.E = 2.5e3, p.nu = 0.4, p.v = 1.0;
    const laws::SwellingSVK law(p);
    auto F_of = [](int n, int c) {
        Mat3 F = Mat3::Identity();
        F(0, 0) = 1.0 + 0.01 * std::sin(0.7 * n + c);
        F(1, 0) = 0.02 * std::cos(0.3 * n);
        return F;
    };
    auto fill = [&](MockStepView& s, int n) {
        for (int c = 0; c < 3; ++c) {
            s.cells[c].F = n < 5 ? Mat3(1.5 * Mat3::Identity()) : F_of(n, c);
            s.cells[c].sigma_el = cauchy(law, s.cells[c].F);
        }
        for (size_t k = 0; k < s.vel.size(); ++k) s.vel[k] = Vec3(std::sin(0.5 * n + k), 0.3 * k, 0);
    };
    StrainEnergy se("cover");
    const auto r = play(se, v, 10, 1e-3, fill);  // W_A = n = 5 … 10
    for (int c = 0; c < 3; ++c) {
        double sum = 0, top = -1;
        for (int n = 5; n <= 10; ++n) {
            Mat3 S;
            const Mat3 F = F_of(n, c);
            REQUIRE(law.stress({F, 1.0}, S, nullptr) == Status::ok);
            const double w = (S.array() * green(F).array()).sum();
            sum += w, top = std::max(top, w);
        }
        CHECK(r.fields.at("strain_energy_mean_j_m3")[c] == Approx(sum / 6).epsilon(1e-10));
        CHECK(r.fields.at("strain_energy_max_j_m3")[c] == Approx(top).epsilon(1e-10));
        CHECK(r.fields.at("pos_strain_energy_rate_mean_w_m3")[c] >= 0.0);
    }
    const auto& m = r.fields.at("strain_energy_mean_j_m3");
    CHECK(r.at("strain_energy_cover_mean_j_m3") == Approx((m[0] + m[1]) / 2).epsilon(1e-12));

    auto make = [] { return std::make_unique<StrainEnergy>("cover"); };
    for (const int k : {0, 4, 5, 8}) {
        CAPTURE(k);
        CHECK(vfsim::testing::identical(vfsim::testing::play_with_restart(make, v, 10, 1e-3, fill, k), r));
    }
}
