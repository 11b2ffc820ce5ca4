// Tests of the Kelvin–Voigt viscous stress (physics-spec §3.2(c)).
//
// Tolerances: exact arithmetic is compared exactly; D uses the criteria of
// tests/support/fd.hpp (σ_v is linear in ε̇, so the central difference is exact to round-off).
#include <catch2/catch.hpp>

#include <limits>
#include <random>

#include <vfsim/error.hpp>

#include "../../tests/support/fd.hpp"
#include "kelvin_voigt.hpp"

using vfsim::Mat3;
using vfsim::Status;
using vfsim::Tensor4;
using vfsim::laws::KelvinVoigt;

namespace {

/// Random symmetric strain rates, plane strain (zero z row/column) and full 3D (1/s).
std::vector<Mat3> random_rates(int n, bool plane_strain, unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-50.0, 50.0);
    std::vector<Mat3> r;
    for (int k = 0; k < n; ++k) {
        Mat3 a = Mat3::Zero();
        const int d = plane_strain ? 2 : 3;
        for (int i = 0; i < d; ++i)
            for (int j = 0; j < d; ++j) a(i, j) = u(gen);
        r.push_back(0.5 * (a + a.transpose()));
    }
    return r;
}

Mat3 contract(const Tensor4& D, const Mat3& A) {
    Mat3 R = Mat3::Zero();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) R(i, j) += D(3 * i + j, 3 * k + l) * A(k, l);
    return R;
}

}  // namespace

TEST_CASE("kelvin_voigt: zero rate gives zero stress", "[kelvin_voigt]") {
    const KelvinVoigt law(0.5);
    Mat3 s = Mat3::Constant(NAN);
    REQUIRE(law.stress(Mat3::Zero(), s, nullptr) == Status::ok);
    CHECK(s.cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("kelvin_voigt: value sigma_v = eta * rate (no factor 2)", "[kelvin_voigt]") {
    const KelvinVoigt law(0.5);  // paper: 5 P = 0.5 Pa·s
    Mat3 rate;
    rate << 2.0, 8.0, 0.0, 8.0, -4.0, 0.0, 0.0, 0.0, 0.0;  // 1/s
    Mat3 s;
    REQUIRE(law.stress(rate, s, nullptr) == Status::ok);
    CHECK(s(0, 0) == 1.0);
    CHECK(s(1, 1) == -2.0);
    CHECK(s(0, 1) == 4.0);  // shear: η ε̇_xy, not 2η ε̇_xy
    CHECK(s(1, 0) == 4.0);
    CHECK(s(2, 2) == 0.0);
    CHECK(s(0, 2) == 0.0);
    // The weak form's pairing ε̇:ε(δu) = ε̇_xx δε_xx + ε̇_yy δε_yy + 2ε̇_xy δε_xy (§3.2(c)):
    Mat3 de;
    de << 0.1, 0.3, 0, 0.3, 0.2, 0, 0, 0, 0;
    CHECK((s.array() * de.array()).sum() == Approx(0.5 * (2.0 * 0.1 + (-4.0) * 0.2 + 2 * 8.0 * 0.3)).epsilon(1e-15));
    // η = 0 is allowed and gives no stress
    REQUIRE(KelvinVoigt(0.0).stress(rate, s, nullptr) == Status::ok);
    CHECK(s.cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("kelvin_voigt: dissipation sigma_v : rate >= 0", "[kelvin_voigt]") {
    const KelvinVoigt law(0.5);
    for (const bool ps : {true, false})
        for (const Mat3& rate : random_rates(200, ps, ps ? 7u : 11u)) {
            Mat3 s;
            REQUIRE(law.stress(rate, s, nullptr) == Status::ok);
            const double w = (s.array() * rate.array()).sum();
            CHECK(w >= 0.0);
            CHECK(w == Approx(0.5 * rate.squaredNorm()).epsilon(1e-14));  // η|ε̇|²
        }
}

TEST_CASE("kelvin_voigt: D = eta * symmetric identity, against central differences", "[kelvin_voigt]") {
    const KelvinVoigt law(0.5);
    Mat3 s;
    Tensor4 D = Tensor4::Constant(NAN);
    REQUIRE(law.stress(Mat3::Zero(), s, &D) == Status::ok);
    // D(3i+j, 3k+l) = η/2 (δ_ik δ_jl + δ_il δ_jk)
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) {
                    CAPTURE(i, j, k, l);
                    CHECK(D(3 * i + j, 3 * k + l) == 0.25 * ((i == k && j == l) + (i == l && j == k)));
                }
    const auto base = random_rates(3, false, 3u);
    const auto dirs = random_rates(4, true, 5u);
    for (const Mat3& rate : base)
        for (const Mat3& d : dirs) {
            Tensor4 Dr;
            REQUIRE(law.stress(rate, s, &Dr) == Status::ok);
            const auto g = [&](double h) {
                Mat3 sh;
                REQUIRE(law.stress(rate + h * d, sh, nullptr) == Status::ok);
                return sh;
            };
            const auto study = vfsim::fd::central_difference(g, contract(Dr, d), rate.norm());
            INFO(study.table());
            CHECK(study.best_relative_error() <= vfsim::fd::kTolerance);
            CHECK(study.second_order());
        }
}

TEST_CASE("kelvin_voigt: non-finite input and bad eta are refused", "[kelvin_voigt]") {
    const KelvinVoigt law(0.5);
    Mat3 s;
    Tensor4 D;
    Mat3 rate = Mat3::Zero();
    rate(0, 1) = NAN;
    CHECK(law.stress(rate, s, &D) == Status::inadmissible);
    rate(0, 1) = -INFINITY;
    CHECK(law.stress(rate, s, &D) == Status::inadmissible);
    CHECK_THROWS_AS(KelvinVoigt(-1e-3), vfsim::Error);
    CHECK_THROWS_AS(KelvinVoigt(NAN), vfsim::Error);
}
