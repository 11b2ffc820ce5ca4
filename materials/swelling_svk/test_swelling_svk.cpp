// Tests of the swelling Saint Venant–Kirchhoff law (physics-spec §3.2(b), Appendix B).
//
// Tolerances: exact values are compared exactly; values quoted in the spec are compared to
// the number of digits quoted (margin = half a unit of the last digit); identities that only
// round-off can break are compared to 100 ε_mach times the stress scale of the law,
// c_v(3λ + 2μ)·max(1, |F|²) — the size of the terms that cancel; tangents use the criteria of
// tests/support/fd.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>

#include <vfsim/error.hpp>

#include "../../tests/support/fd.hpp"
#include "../common/isotropic.hpp"
#include "swelling_svk.hpp"

using vfsim::Mat3;
using vfsim::Status;
using vfsim::StressPoint;
using vfsim::Tensor4;
using vfsim::laws::StiffnessLaw;
using vfsim::laws::SwellingSVK;
using vfsim::laws::SwellingSVKParameters;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

/// The cover of the 2D study in SI (§1.3): E = 2.5 kPa, ρ0 = ρ_v = 1000 kg/m³.
SwellingSVKParameters cover(double v, double m_slope, StiffnessLaw law = StiffnessLaw::linear, double nu = 0.4) {
    SwellingSVKParameters p;
    p.E = 2.5e3;
    p.nu = nu;
    p.rho = 1000;
    p.rho_v = 1000;
    p.v = v;
    p.m_slope = m_slope;
    p.stiffness_law = law;
    return p;
}

Mat3 stress_of(const SwellingSVK& law, const Mat3& F, double load = 1.0) {
    Mat3 S = Mat3::Constant(NAN);
    const Status st = law.stress(StressPoint{F, load}, S, nullptr);
    REQUIRE(st == Status::ok);
    return S;
}

Tensor4 tangent_of(const SwellingSVK& law, const Mat3& F, double load = 1.0) {
    Mat3 S;
    Tensor4 C = Tensor4::Constant(NAN);
    REQUIRE(law.stress(StressPoint{F, load}, S, &C) == Status::ok);
    return C;
}

/// C : A in the 9×9 storage of types.hpp, (C : A)_ij = Σ_kl C(3i+j, 3k+l) A_kl.
Mat3 contract(const Tensor4& C, const Mat3& A) {
    Mat3 R = Mat3::Zero();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) R(i, j) += C(3 * i + j, 3 * k + l) * A(k, l);
    return R;
}

Mat3 sym(const Mat3& A) { return 0.5 * (A + A.transpose()); }

Mat3 rotation(double angle, const vfsim::Vec3& axis) {
    return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

/// Round-off scale of the stress: c_v(3λ+2μ)·max(1, |F|²) (Pa); c_v ≤ 1.2 in these tests.
double stress_scale(const SwellingSVK& law, const Mat3& F = Mat3::Identity()) {
    return 1.2 * (3 * law.lambda() + 2 * law.mu()) * std::max(1.0, F.squaredNorm());
}

double max_abs(const Mat3& A) { return A.cwiseAbs().maxCoeff(); }

/// Deformation states of the brief: reference, compressed, sheared, rotated (R·U).
struct State {
    const char* name;
    Mat3 F;
};

std::vector<State> states() {
    Mat3 compressed = Mat3::Identity();
    compressed.diagonal() << 0.8, 0.9, 1.0;
    Mat3 sheared;
    sheared << 1.0, 0.3, 0, 0.1, 1.05, 0, 0, 0, 1;
    Mat3 U;
    U << 1.1, 0.05, 0, 0.05, 0.95, 0, 0, 0, 1;
    const Mat3 rotated = rotation(0.6, vfsim::Vec3::UnitZ()) * U;
    Mat3 general3d;  // a full 3D state (the law is 3D even if the kernel is plane strain)
    general3d << 1.05, 0.2, -0.1, 0.05, 0.9, 0.15, 0.1, -0.05, 1.1;
    return {{"reference F = I", Mat3::Identity()},
            {"compressed F = diag(0.8, 0.9, 1)", compressed},
            {"sheared", sheared},
            {"rotated F = R U", rotated},
            {"general 3D", general3d}};
}

struct Case {
    const char* name;
    SwellingSVKParameters params;
    double load;
};

std::vector<Case> cases() {
    return {{"unswollen v = 1", cover(1.0, 0.0), 1.0},
            {"swollen linear v = 1.3, m = -0.8", cover(1.3, -0.8), 1.0},
            {"swollen power v = 1.3, m = -0.8", cover(1.3, -0.8, StiffnessLaw::power), 1.0},
            {"linear, eigen_load 0.5", cover(1.3, -0.8), 0.5},
            {"power, eigen_load 0.5", cover(1.3, -0.8, StiffnessLaw::power), 0.5},
            {"nu = 0.45, v = 1.2, m = -1.6", cover(1.2, -1.6, StiffnessLaw::linear, 0.45), 1.0}};
}

/// Random unit directions: in-plane (2×2 block, what the kernel varies) and full 3×3.
std::vector<Mat3> directions() {
    std::mt19937 gen(20240821);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Mat3> d;
    for (int k = 0; k < 3; ++k) {
        Mat3 a = Mat3::Zero();
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) a(i, j) = u(gen);
        d.push_back(a.normalized());
    }
    for (int k = 0; k < 3; ++k) {
        Mat3 a;
        for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = u(gen);
        d.push_back(a.normalized());
    }
    return d;
}

}  // namespace

TEST_CASE("swelling_svk: Lamé parameters match Appendix B", "[swelling_svk]") {
    // Appendix B (CGS, dyn/cm²) / 10 = Pa; margins are half a unit of the quoted last digit.
    SwellingSVK cover04(cover(1.0, 0.0, StiffnessLaw::linear, 0.4));
    CHECK(cover04.lambda() == Approx(3571.429).margin(5e-4));
    CHECK(cover04.mu() == Approx(892.857).margin(5e-4));
    SwellingSVK cover045(cover(1.0, 0.0, StiffnessLaw::linear, 0.45));
    CHECK(cover045.lambda() == Approx(7758.621).margin(5e-4));
    CHECK(cover045.mu() == Approx(862.069).margin(5e-4));
}

TEST_CASE("swelling_svk: zero stress at F = I when v = 1 or eigen_load = 0", "[swelling_svk]") {
    for (const double m : {0.0, -0.8, 1.5})
        for (const auto law : {StiffnessLaw::linear, StiffnessLaw::power}) {
            CAPTURE(m, vfsim::laws::to_string(law));
            CHECK(max_abs(stress_of(SwellingSVK(cover(1.0, m, law)), Mat3::Identity())) == 0.0);
            // ℓ = 0 removes the eigenstrain entirely (v_eff = 1 exactly)
            CHECK(max_abs(stress_of(SwellingSVK(cover(1.3, m, law)), Mat3::Identity(), 0.0)) == 0.0);
        }
}

TEST_CASE("swelling_svk: uniform swelling pressure at F = I (Appendix B)", "[swelling_svk]") {
    // v = 1.3, m̄′ = −0.8, E = 2.5 kPa: S = c_v E/(1−2ν)·½(v^(−2/3)−1) I₃, quoted as
    // −8318.8 dyn/cm² (ν = 0.4) and −16637.6 dyn/cm² (ν = 0.45), i.e. −831.88 / −1663.76 Pa.
    struct Expect {
        double nu, S;
    };
    for (const Expect e : {Expect{0.4, -831.88}, Expect{0.45, -1663.76}}) {
        CAPTURE(e.nu);
        const Mat3 S = stress_of(SwellingSVK(cover(1.3, -0.8, StiffnessLaw::linear, e.nu)), Mat3::Identity());
        for (int i = 0; i < 3; ++i) {
            CAPTURE(i);
            CHECK(S(i, i) == Approx(e.S).margin(0.005));  // includes S_zz
            for (int j = 0; j < 3; ++j)
                if (j != i) CHECK(S(i, j) == 0.0);
        }
    }
    // The pieces quoted in Appendix B.
    CHECK(std::pow(1.3, -2.0 / 3.0) == Approx(0.8395330).margin(5e-8));
    CHECK(vfsim::laws::stiffness_factor(1.3, -0.8, StiffnessLaw::linear) == Approx(0.8294586).margin(5e-8));
    const Mat3 Eb = vfsim::laws::swollen_green_strain(Mat3::Zero(), 1.3);
    CHECK(Eb(2, 2) == Approx(-0.0802335).margin(5e-8));
    CHECK(Eb.trace() == Approx(3 * -0.0802335).margin(1.5e-7));
}

TEST_CASE("swelling_svk: power stiffness law", "[swelling_svk]") {
    // c_v = v^(m̄′)·v^(1/3) = exp((m̄′ + 1/3) ln v); equal to the linear law when m̄′ = 0.
    CHECK(vfsim::laws::stiffness_factor(1.3, -0.8, StiffnessLaw::power) ==
          Approx(std::exp((-0.8 + 1.0 / 3.0) * std::log(1.3))).epsilon(1e-14));
    CHECK(vfsim::laws::stiffness_factor(1.3, 0.0, StiffnessLaw::power) ==
          vfsim::laws::stiffness_factor(1.3, 0.0, StiffnessLaw::linear));
    // The power-law stress at F = I is the linear one scaled by v^(m̄′)/(m̄′(v−1)+1).
    const Mat3 Sl = stress_of(SwellingSVK(cover(1.3, -0.8)), Mat3::Identity());
    const Mat3 Sp = stress_of(SwellingSVK(cover(1.3, -0.8, StiffnessLaw::power)), Mat3::Identity());
    CHECK(Sp(2, 2) / Sl(2, 2) == Approx(std::exp(-0.8 * std::log(1.3)) / 0.76).epsilon(1e-13));
}

TEST_CASE("swelling_svk: the 3D study's power law at u = 0 (physics-spec-3d-growth C7, C8)", "[swelling_svk][3d]") {
    // ν = 0.45, E = 2.5e4 dyn/cm² = 2.5e3 Pa, v = 1.3: S = c E/(1 − 2ν) ½(v^(−2/3) − 1) I, with
    // ½(v^(−2/3) − 1) = −0.0802335 and S = −21 892, −17 747, −14 387 dyn/cm² for m̄′ = 0, −0.8, −1.6.
    CHECK(0.5 * (std::pow(1.3, -2.0 / 3.0) - 1) == Approx(-0.0802335).epsilon(1e-6));
    const double S_cgs[3] = {-21892, -17747, -14387};
    const double m[3] = {0.0, -0.8, -1.6};
    const double c[3] = {1.091393, 0.884762, 0.717252};
    for (int k = 0; k < 3; ++k) {
        CHECK(vfsim::laws::stiffness_factor(1.3, m[k], StiffnessLaw::power) == Approx(c[k]).epsilon(1e-6));
        const Mat3 S = stress_of(SwellingSVK(cover(1.3, m[k], StiffnessLaw::power, 0.45)), Mat3::Identity());
        for (int i = 0; i < 3; ++i) CHECK(S(i, i) * 10 == Approx(S_cgs[k]).epsilon(3e-5));  // Pa → dyn/cm²
        CHECK(std::abs(S(0, 1)) + std::abs(S(0, 2)) + std::abs(S(1, 2)) == 0.0);
    }
    // C8: same c and dc/dv at v = 1 as the linear law; at (1.3, −0.8) 0.884762 vs 0.829459 (6.7 %).
    CHECK(vfsim::laws::stiffness_factor(1.3, -0.8, StiffnessLaw::linear) == Approx(0.829459).epsilon(1e-6));
    const double h = 1e-6;
    for (double mk : m) {
        const auto dc = [&](StiffnessLaw law) {
            return (vfsim::laws::stiffness_factor(1 + h, mk, law) - vfsim::laws::stiffness_factor(1 - h, mk, law)) /
                   (2 * h);
        };
        CHECK(dc(StiffnessLaw::power) == Approx(dc(StiffnessLaw::linear)).epsilon(1e-8));
    }
}

TEST_CASE("swelling_svk: stress free at F = v^(1/3) I3", "[swelling_svk]") {
    for (const auto law : {StiffnessLaw::linear, StiffnessLaw::power})
        for (const double load : {1.0, 0.5}) {
            CAPTURE(vfsim::laws::to_string(law), load);
            const SwellingSVK m(cover(1.3, -0.8, law));
            const double v_eff = 1.0 + load * (1.3 - 1.0);
            const Mat3 F = std::cbrt(v_eff) * Mat3::Identity();  // F_zz = v^(1/3) too (3D)
            CHECK(max_abs(stress_of(m, F, load)) <= 100 * eps * stress_scale(m, F));
            // ... while the plane-strain embedding (F_zz = 1) cannot reach it
            Mat3 Fps = F;
            Fps(2, 2) = 1.0;
            CHECK(max_abs(stress_of(m, Fps, load)) > 1.0);
        }
}

TEST_CASE("swelling_svk: eigen_load scales v (v_eff = 1 + l(v - 1))", "[swelling_svk]") {
    const Mat3 F = states()[2].F;
    for (const auto law : {StiffnessLaw::linear, StiffnessLaw::power}) {
        const SwellingSVK half(cover(1.3, -0.8, law)), direct(cover(1.15, -0.8, law));
        Tensor4 C1, C2;
        Mat3 S1, S2;
        REQUIRE(half.stress(StressPoint{F, 0.5}, S1, &C1) == Status::ok);
        REQUIRE(direct.stress(StressPoint{F, 1.0}, S2, &C2) == Status::ok);
        CHECK(max_abs(S1 - S2) <= 100 * eps * stress_scale(half, F));
        CHECK((C1 - C2).cwiseAbs().maxCoeff() <= 100 * eps * stress_scale(half));
    }
}

TEST_CASE("swelling_svk: tangent C = dS/dE against central differences", "[swelling_svk]") {
    // dS = C : dE with dE = sym(Fᵀ dF) is the directional derivative of S(F + s dF) at s = 0.
    // S is affine in E and E is quadratic in s, so the central difference is exact up to
    // round-off: a correct C passes at every h, a wrong one fails at every h.
    for (const Case& c : cases()) {
        const SwellingSVK law(c.params);
        for (const State& s : states()) {
            const Tensor4 C = tangent_of(law, s.F, c.load);
            int k = 0;
            for (const Mat3& dF : directions()) {
                CAPTURE(c.name, s.name, k++);
                const auto g = [&](double h) { return stress_of(law, s.F + h * dF, c.load); };
                const Mat3 exact = contract(C, sym(s.F.transpose() * dF));
                const auto study = vfsim::fd::central_difference(g, exact, s.F.norm());
                INFO(study.table());
                CHECK(study.best_relative_error() <= vfsim::fd::kTolerance);
                CHECK(study.second_order());
            }
        }
    }
}

TEST_CASE("swelling_svk: first Piola tangent converges at second order", "[swelling_svk]") {
    // P(F) = F S(F) is cubic in s along F + s dF, so its central difference has a genuine h²
    // error: dP = dF S + F (C : sym(Fᵀ dF)). This exercises C through the map the kernel uses.
    for (const Case& c : cases()) {
        const SwellingSVK law(c.params);
        for (const State& s : states()) {
            const Mat3 S = stress_of(law, s.F, c.load);
            const Tensor4 C = tangent_of(law, s.F, c.load);
            int k = 0;
            for (const Mat3& dF : directions()) {
                CAPTURE(c.name, s.name, k++);
                const auto P = [&](double h) {
                    const Mat3 Fh = s.F + h * dF;
                    return Mat3(Fh * stress_of(law, Fh, c.load));
                };
                const Mat3 exact = dF * S + s.F * contract(C, sym(s.F.transpose() * dF));
                const auto study = vfsim::fd::central_difference(P, exact, s.F.norm());
                INFO(study.table());
                CHECK(study.best_relative_error() <= vfsim::fd::kTolerance);
                CHECK(study.truncation_ratios().size() >= 3);  // the order check is not vacuous
                CHECK(study.second_order());
            }
        }
    }
}

TEST_CASE("swelling_svk: C has minor and major symmetry; v = 1 gives linear elasticity", "[swelling_svk]") {
    for (const Case& c : cases()) {
        CAPTURE(c.name);
        const Tensor4 C = tangent_of(SwellingSVK(c.params), states()[3].F, c.load);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 3; ++k)
                    for (int l = 0; l < 3; ++l) {
                        const double x = C(3 * i + j, 3 * k + l);
                        CHECK(x == C(3 * j + i, 3 * k + l));
                        CHECK(x == C(3 * i + j, 3 * l + k));
                        CHECK(x == C(3 * k + l, 3 * i + j));
                    }
    }
    // Small-strain limit: at v = 1, C = λ I⊗I + 2μ𝕀 with Appendix B's Lamé values.
    const Tensor4 C = tangent_of(SwellingSVK(cover(1.0, -0.8)), Mat3::Identity());
    const Tensor4 expected = vfsim::laws::isotropic_tangent(3571.429, 892.857);
    // λ is quoted ±5e-4, 2μ ±1e-3, so an entry λ + 2μ is known to ±1.5e-3
    CHECK((C - expected).cwiseAbs().maxCoeff() <= 1.5e-3);
}

TEST_CASE("swelling_svk: S is symmetric and objective", "[swelling_svk]") {
    const Mat3 Qz = rotation(0.9, vfsim::Vec3::UnitZ());
    const Mat3 Q3 = rotation(1.1, vfsim::Vec3(1, 2, 3));
    for (const Case& c : cases()) {
        const SwellingSVK law(c.params);
        for (const State& s : states()) {
            CAPTURE(c.name, s.name);
            const Mat3 S = stress_of(law, s.F, c.load);
            const double tol = 100 * eps * stress_scale(law, s.F);
            CHECK(max_abs(S - S.transpose()) <= tol);
            CHECK(max_abs(stress_of(law, Qz * s.F, c.load) - S) <= tol);
            CHECK(max_abs(stress_of(law, Q3 * s.F, c.load) - S) <= tol);
        }
    }
}

TEST_CASE("swelling_svk: det F <= 0 and non-finite input are refused", "[swelling_svk]") {
    const SwellingSVK law(cover(1.3, -0.8));
    Mat3 S;
    Tensor4 C;
    const auto status = [&](const Mat3& F, double load = 1.0) { return law.stress(StressPoint{F, load}, S, &C); };
    Mat3 F = Mat3::Identity();
    F(1, 1) = -1;  // J = −1
    CHECK(status(F) == Status::inadmissible);
    F(1, 1) = 0;  // J = 0
    CHECK(status(F) == Status::inadmissible);
    F = -Mat3::Identity();  // J = −1 (point reflection)
    CHECK(status(F) == Status::inadmissible);
    F = Mat3::Identity();
    F(0, 1) = NAN;
    CHECK(status(F) == Status::inadmissible);
    F(0, 1) = INFINITY;
    CHECK(status(F) == Status::inadmissible);
    CHECK(status(Mat3::Identity(), NAN) == Status::inadmissible);
    CHECK(status(Mat3::Identity(), 1.5) == Status::failed);  // ℓ outside [0, 1]: caller's bug
    CHECK(status(Mat3::Identity(), -0.1) == Status::failed);
    CHECK(status(Mat3::Identity(), 1.0) == Status::ok);
}

TEST_CASE("swelling_svk: densities", "[swelling_svk]") {
    const SwellingSVK law(cover(1.3, -0.8));
    CHECK(law.reference_density() == 1000.0);
    CHECK(law.current_density() == Approx(1300.0).epsilon(1e-14));
    SwellingSVKParameters p = cover(1.3, -0.8);
    p.rho_v = 0;
    CHECK(SwellingSVK(p).current_density() == 1000.0);
    CHECK(SwellingSVK(cover(1.0, 0.0)).current_density() == 1000.0);
}

TEST_CASE("swelling_svk: unphysical parameters are configuration errors", "[swelling_svk]") {
    CHECK_THROWS_AS(SwellingSVK(cover(1.3, -4.0)), vfsim::Error);       // c_v = (1 − 1.2)·v^(1/3) < 0
    CHECK_NOTHROW(SwellingSVK(cover(1.3, -4.0, StiffnessLaw::power)));  // v^(m̄′) > 0 always
    SwellingSVKParameters p = cover(0.5, 0.0);
    p.rho = 100;  // 100 + (0.5 − 1)·1000 < 0
    CHECK_THROWS_AS(SwellingSVK(p), vfsim::Error);
    CHECK_THROWS_AS(SwellingSVK(cover(1.3, 0.0, StiffnessLaw::linear, 0.5)), vfsim::Error);
    CHECK_THROWS_AS(vfsim::laws::parse_stiffness_law("cubic"), vfsim::Error);
    CHECK(vfsim::laws::parse_stiffness_law("power") == StiffnessLaw::power);
    CHECK(vfsim::laws::parse_stiffness_law("linear") == StiffnessLaw::linear);
}
