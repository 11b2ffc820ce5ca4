// Tests of the swelling compressible neo-Hookean law (swelling_neohookean.hpp).
//
// Tolerances: identities that only round-off can break are compared to 100 ε_mach times the
// stress scale of the law, c_v(3λ + 2μ)·max(1, |F|²); small-strain comparisons with
// swelling_svk to the size of the neglected terms, (3λ + 2μ)·O(|H|²) (stated per test);
// tangents and the energy use the criteria of tests/support/fd.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>

#include <vfsim/error.hpp>

#include "../../tests/support/fd.hpp"
#include "../common/isotropic.hpp"
#include "../swelling_svk/swelling_svk.hpp"
#include "swelling_neohookean.hpp"

using vfsim::Mat3;
using vfsim::Status;
using vfsim::StressPoint;
using vfsim::Tensor4;
using vfsim::laws::StiffnessLaw;
using vfsim::laws::SwellingNeoHookean;
using vfsim::laws::SwellingNeoHookeanParameters;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

/// The cover of the 2D study in SI: E = 2.5 kPa, ρ0 = ρ_v = 1000 kg/m³.
SwellingNeoHookeanParameters cover(double v, double m_slope, StiffnessLaw law = StiffnessLaw::linear, double nu = 0.4) {
    SwellingNeoHookeanParameters p;
    p.E = 2.5e3;
    p.nu = nu;
    p.v = v;
    p.m_slope = m_slope;
    p.stiffness_law = law;
    return p;
}

vfsim::laws::SwellingSVKParameters svk_cover(double v, double m_slope) {
    vfsim::laws::SwellingSVKParameters p;
    p.E = 2.5e3;
    p.nu = 0.4;
    p.v = v;
    p.m_slope = m_slope;
    return p;
}

Mat3 stress_of(const vfsim::Material& law, const Mat3& F, double load = 1.0) {
    Mat3 S = Mat3::Constant(NAN);
    REQUIRE(law.stress(StressPoint{F, load}, S, nullptr) == Status::ok);
    return S;
}

Tensor4 tangent_of(const vfsim::Material& law, const Mat3& F, double load = 1.0) {
    Mat3 S;
    Tensor4 C = Tensor4::Constant(NAN);
    REQUIRE(law.stress(StressPoint{F, load}, S, &C) == Status::ok);
    return C;
}

Mat3 contract(const Tensor4& C, const Mat3& A) {
    Mat3 R = Mat3::Zero();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) R(i, j) += C(3 * i + j, 3 * k + l) * A(k, l);
    return R;
}

Mat3 sym(const Mat3& A) { return 0.5 * (A + A.transpose()); }
double max_abs(const Mat3& A) { return A.cwiseAbs().maxCoeff(); }

double stress_scale(const SwellingNeoHookean& law, const Mat3& F = Mat3::Identity()) {
    return 1.2 * (3 * law.lambda() + 2 * law.mu()) * std::max(1.0, F.squaredNorm());
}

/// W = v m(v) ψ(v^(−2/3) C) per reference volume (Pa), written out independently of the law.
double energy(const SwellingNeoHookeanParameters& p, const Mat3& F, double load) {
    const double v = vfsim::laws::effective_swelling(p.v, load);
    const double m = p.stiffness_law == StiffnessLaw::power ? std::pow(v, p.m_slope) : p.m_slope * (v - 1) + 1;
    const double lambda = vfsim::laws::lame_lambda(p.E, p.nu), mu = vfsim::laws::lame_mu(p.E, p.nu);
    const Mat3 Fe = F / std::cbrt(v);
    const double lnJ = std::log(Fe.determinant());
    const double psi = 0.5 * mu * ((Fe.transpose() * Fe).trace() - 3 - 2 * lnJ) + 0.5 * lambda * lnJ * lnJ;
    return v * m * psi;
}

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
    const Mat3 rotated = Eigen::AngleAxisd(0.6, vfsim::Vec3::UnitZ()).toRotationMatrix() * U;
    Mat3 general3d;
    general3d << 1.05, 0.2, -0.1, 0.05, 0.9, 0.15, 0.1, -0.05, 1.1;
    return {{"reference F = I", Mat3::Identity()},
            {"compressed", compressed},
            {"sheared", sheared},
            {"rotated F = R U", rotated},
            {"general 3D", general3d}};
}

struct Case {
    const char* name;
    SwellingNeoHookeanParameters params;
    double load;
};

std::vector<Case> cases() {
    return {{"unswollen v = 1", cover(1.0, 0.0), 1.0},
            {"swollen linear v = 1.3, m = -0.8", cover(1.3, -0.8), 1.0},
            {"swollen power v = 1.3, m = -0.8", cover(1.3, -0.8, StiffnessLaw::power), 1.0},
            {"linear, eigen_load 0.5", cover(1.3, -0.8), 0.5},
            {"nu = 0.45, v = 1.2, m = -1.6", cover(1.2, -1.6, StiffnessLaw::linear, 0.45), 1.0}};
}

std::vector<Mat3> directions() {
    std::mt19937 gen(20240822);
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

TEST_CASE("swelling_neohookean: zero stress at F = I when v = 1 or eigen_load = 0", "[swelling_neohookean]") {
    for (const double m : {0.0, -0.8})
        for (const auto law : {StiffnessLaw::linear, StiffnessLaw::power}) {
            CAPTURE(m);
            CHECK(max_abs(stress_of(SwellingNeoHookean(cover(1.0, m, law)), Mat3::Identity())) == 0.0);
            CHECK(max_abs(stress_of(SwellingNeoHookean(cover(1.3, m, law)), Mat3::Identity(), 0.0)) == 0.0);
        }
}

TEST_CASE("swelling_neohookean: stress free at F = v^(1/3) I3, uniform stress at F = I", "[swelling_neohookean]") {
    for (const double load : {1.0, 0.5}) {
        const SwellingNeoHookean law(cover(1.3, -0.8));
        const double v = 1.0 + load * 0.3;
        const Mat3 F = std::cbrt(v) * Mat3::Identity();
        CHECK(max_abs(stress_of(law, F, load)) <= 100 * eps * stress_scale(law, F));
        // F = I: S = c_v [μ(1 − v^(2/3)) − λ ln v · v^(2/3)] I₃
        const double c_v = vfsim::laws::stiffness_factor(v, -0.8, StiffnessLaw::linear);
        const double v23 = std::cbrt(v) * std::cbrt(v);
        const double expected = c_v * (law.mu() * (1 - v23) - law.lambda() * std::log(v) * v23);
        const Mat3 S = stress_of(law, Mat3::Identity(), load);
        CHECK(max_abs(S - expected * Mat3::Identity()) <= 100 * eps * stress_scale(law));
    }
}

TEST_CASE("swelling_neohookean: equals swelling_svk at small strain", "[swelling_neohookean]") {
    // S_NH − S_SVK = O(|Ē|²)·(3λ + 2μ): with |H| = 1e-4 and v = 1 the difference must be below
    // 10·(3λ+2μ)|H|² while each stress is ≈ (3λ+2μ)|H|. At v = 1 + δ with δ = 1e-4 the same
    // holds with |Ē| ~ δ.
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const double dv : {0.0, 1e-4}) {
        const SwellingNeoHookean nh(cover(1.0 + dv, -0.8));
        const vfsim::laws::SwellingSVK svk(svk_cover(1.0 + dv, -0.8));
        const double scale = 3 * nh.lambda() + 2 * nh.mu();
        for (int k = 0; k < 5; ++k) {
            Mat3 H = Mat3::Zero();
            for (int i = 0; i < 2; ++i)
                for (int j = 0; j < 2; ++j) H(i, j) = u(gen);
            H *= 1e-4 / H.norm();
            const Mat3 F = Mat3::Identity() + H;
            const Mat3 Snh = stress_of(nh, F), Ssvk = stress_of(svk, F);
            CAPTURE(dv, k);
            CHECK(max_abs(Snh - Ssvk) <= 10 * scale * 1e-8);
            CHECK(max_abs(Ssvk) >= 1e-2 * scale * 1e-4);  // the comparison is not between zeros
            // ... and the tangents agree at F = I to O(δ)
            CHECK((tangent_of(nh, Mat3::Identity()) - tangent_of(svk, Mat3::Identity())).cwiseAbs().maxCoeff() <=
                  10 * scale * std::max(dv, 1e-14));
        }
    }
    // v = 1: C(I) is linear elasticity with (E, ν)
    const SwellingNeoHookean nh(cover(1.0, 0.0));
    const Tensor4 Ciso = vfsim::laws::isotropic_tangent(nh.lambda(), nh.mu());
    CHECK((tangent_of(nh, Mat3::Identity()) - Ciso).cwiseAbs().maxCoeff() <= 100 * eps * stress_scale(nh));
}

TEST_CASE("swelling_neohookean: S = dW/dE against central differences of the energy", "[swelling_neohookean]") {
    // d/ds W(F + s dF) = S : sym(Fᵀ dF) (W written out independently in energy()).
    for (const Case& c : cases())
        for (const State& s : states()) {
            const SwellingNeoHookean law(c.params);
            const Mat3 S = stress_of(law, s.F, c.load);
            int k = 0;
            for (const Mat3& dF : directions()) {
                CAPTURE(c.name, s.name, k++);
                const auto W = [&](double h) { return energy(c.params, s.F + h * dF, c.load); };
                const double exact = (S.cwiseProduct(sym(s.F.transpose() * dF))).sum();
                const auto study = vfsim::fd::central_difference(W, exact, s.F.norm());
                INFO(study.table());
                // S : dE may vanish (F = I, v = 1): compare to the stress scale then
                const double ref = std::max(std::abs(exact), 1e-3 * stress_scale(law, s.F));
                CHECK(study.best_error() <= vfsim::fd::kTolerance * ref);
                CHECK(study.second_order());
            }
        }
}

TEST_CASE("swelling_neohookean: first Piola tangent converges at second order", "[swelling_neohookean]") {
    for (const Case& c : cases()) {
        const SwellingNeoHookean law(c.params);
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
                CHECK(study.truncation_ratios().size() >= 3);
                CHECK(study.second_order());
            }
        }
    }
}

TEST_CASE("swelling_neohookean: symmetries, objectivity", "[swelling_neohookean]") {
    const Mat3 Qz = Eigen::AngleAxisd(0.9, vfsim::Vec3::UnitZ()).toRotationMatrix();
    const Mat3 Q3 = Eigen::AngleAxisd(1.1, vfsim::Vec3(1, 2, 3).normalized()).toRotationMatrix();
    for (const Case& c : cases()) {
        const SwellingNeoHookean law(c.params);
        for (const State& s : states()) {
            CAPTURE(c.name, s.name);
            const Mat3 S = stress_of(law, s.F, c.load);
            const double tol = 100 * eps * stress_scale(law, s.F);
            CHECK(max_abs(S - S.transpose()) == 0.0);
            CHECK(max_abs(stress_of(law, Qz * s.F, c.load) - S) <= tol);
            CHECK(max_abs(stress_of(law, Q3 * s.F, c.load) - S) <= tol);
            const Tensor4 C = tangent_of(law, s.F, c.load);
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    for (int k = 0; k < 3; ++k)
                        for (int l = 0; l < 3; ++l) {
                            const double x = C(3 * i + j, 3 * k + l);
                            CHECK(x == C(3 * j + i, 3 * k + l));
                            CHECK(x == C(3 * i + j, 3 * l + k));
                            CHECK(std::abs(x - C(3 * k + l, 3 * i + j)) <= tol);
                        }
        }
    }
}

TEST_CASE("swelling_neohookean: det F <= 0 and non-finite input are refused", "[swelling_neohookean]") {
    const SwellingNeoHookean law(cover(1.3, -0.8));
    Mat3 S;
    Tensor4 C;
    const auto status = [&](const Mat3& F, double load = 1.0) { return law.stress(StressPoint{F, load}, S, &C); };
    Mat3 F = Mat3::Identity();
    F(1, 1) = -1;
    CHECK(status(F) == Status::inadmissible);
    F(1, 1) = 0;
    CHECK(status(F) == Status::inadmissible);
    F = Mat3::Identity();
    F(0, 1) = NAN;
    CHECK(status(F) == Status::inadmissible);
    F(0, 1) = INFINITY;
    CHECK(status(F) == Status::inadmissible);
    CHECK(status(Mat3::Identity(), NAN) == Status::inadmissible);
    CHECK(status(Mat3::Identity(), 1.5) == Status::failed);
    CHECK(status(Mat3::Identity(), 1.0) == Status::ok);
}

TEST_CASE("swelling_neohookean: densities and unphysical parameters", "[swelling_neohookean]") {
    const SwellingNeoHookean law(cover(1.3, -0.8));
    CHECK(law.reference_density() == 1000.0);
    CHECK(law.current_density() == Approx(1300.0).epsilon(1e-14));
    CHECK_THROWS_AS(SwellingNeoHookean(cover(1.3, -4.0)), vfsim::Error);
    CHECK_NOTHROW(SwellingNeoHookean(cover(1.3, -4.0, StiffnessLaw::power)));
    CHECK_THROWS_AS(SwellingNeoHookean(cover(1.3, 0.0, StiffnessLaw::linear, 0.5)), vfsim::Error);
}
