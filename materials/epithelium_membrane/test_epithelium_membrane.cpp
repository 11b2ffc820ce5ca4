// Tests of the epithelium membrane bar (physics-spec §3.2(d), Appendix B).
//
// Tolerances: exact arithmetic is compared exactly; the quoted E* d to its quoted digits;
// round-off-only identities to 100 ε_mach times the size of the cancelling terms; K uses
// the criteria of tests/support/fd.hpp (r is linear in u, so the difference is exact to
// round-off).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>

#include <vfsim/error.hpp>

#include "../../tests/support/fd.hpp"
#include "epithelium_membrane.hpp"

using vfsim::Facet;
using vfsim::FacetMatrix;
using vfsim::FacetVector;
using vfsim::Mat2;
using vfsim::Status;
using vfsim::Vec2;
using vfsim::Vec3;
using vfsim::laws::EpitheliumMembrane;
using Vec4 = Eigen::Matrix<double, 4, 1>;  // [a_x, a_y, b_x, b_y]: the part of a 2D facet in use
using Mat4 = Eigen::Matrix<double, 4, 4>;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

/// The paper's epithelium in SI: E = 50 kPa, ν = 0.4, d = 50 µm.
EpitheliumMembrane epithelium() { return EpitheliumMembrane(50e3, 0.4, 50e-6); }

/// A facet of length L (m) at angle θ to the x axis, starting at a point on the M5 surface.
Facet facet(double L, double theta) {
    Facet f;
    f.dim = 2;
    f.X[0] = Vec3(1.2e-3, 4.1e-3, 0.0);
    f.X[1] = f.X[0] + L * Vec3(std::cos(theta), std::sin(theta), 0.0);
    f.normal = Vec3(std::sin(theta), -std::cos(theta), 0.0);
    return f;
}

/// X_b − X_a in the plane (m).
Vec2 edge(const Facet& f) { return (f.X[1] - f.X[0]).head<2>(); }

FacetVector nodal(const Vec2& ua, const Vec2& ub) {
    FacetVector u = FacetVector::Zero();
    u.head<4>() << ua, ub;
    return u;
}

Status evaluate(const EpitheliumMembrane& m, const Facet& f, const Vec2& ua, const Vec2& ub, Vec4& r, Mat4* K) {
    FacetVector rf = FacetVector::Constant(NAN);
    FacetMatrix Kf = FacetMatrix::Constant(NAN);
    const Status s = m.facet_force(f, nodal(ua, ub), rf, K ? &Kf : nullptr);
    r = rf.head<4>();
    if (K) *K = Kf.topLeftCorner<4, 4>();
    return s;
}

Vec4 force(const EpitheliumMembrane& m, const Facet& f, const Vec2& ua, const Vec2& ub, Mat4* K = nullptr) {
    Vec4 r;
    REQUIRE(evaluate(m, f, ua, ub, r, K) == Status::ok);
    return r;
}

Mat2 rotation(double angle) { return Eigen::Rotation2Dd(angle).toRotationMatrix(); }

}  // namespace

TEST_CASE("epithelium_membrane: E* d matches Appendix B", "[epithelium_membrane]") {
    CHECK(epithelium().axial_stiffness() == Approx(2.97619).margin(5e-6));                // N/m
    CHECK(vfsim::laws::plane_stress_modulus(50e3, 0.4) == Approx(59523.8).margin(0.05));  // Pa
}

TEST_CASE("epithelium_membrane: bar stiffness, stretch along t gives E* d delta / L", "[epithelium_membrane]") {
    const EpitheliumMembrane m = epithelium();
    for (const double theta : {0.0, 0.7, 2.0, -1.3}) {
        for (const double L : {2e-4, 1e-5}) {
            CAPTURE(theta, L);
            const Facet f = facet(L, theta);
            const Vec2 t = edge(f) / L;
            const double delta = 1e-3 * L;  // stretch of the facet (m)
            const Vec2 ua(3e-6, -1e-6);     // plus an arbitrary common translation
            const Vec4 r = force(m, f, ua, ua + delta * t);
            const double N = 2.97619047619 * delta / L;  // E* d δ / L (N/m)
            CHECK(r.tail<2>().dot(t) == Approx(N).epsilon(1e-9));
            CHECK(r.head<2>().dot(t) == Approx(-N).epsilon(1e-9));
            // the force is along t: no normal component
            const Vec2 n(-t.y(), t.x());
            CHECK(std::abs(r.tail<2>().dot(n)) <= 100 * eps * N);
            CHECK(std::abs(r.head<2>().dot(n)) <= 100 * eps * N);
            // equilibrium of the facet: r_a + r_b = 0
            CHECK((r.head<2>() + r.tail<2>()).norm() == 0.0);
            // compression by the same δ reverses the force
            const Vec4 rc = force(m, f, ua + delta * t, ua);
            CHECK(rc.tail<2>().dot(t) == Approx(-N).epsilon(1e-9));
        }
    }
}

TEST_CASE("epithelium_membrane: a transverse displacement gives no first-order force", "[epithelium_membrane]") {
    const EpitheliumMembrane m = epithelium();
    const Facet f = facet(2e-4, 0.7);
    const Vec2 t = edge(f) / 2e-4;
    const Vec2 n(-t.y(), t.x());
    const Vec4 r = force(m, f, Vec2::Zero(), 1e-5 * n);
    CHECK(r.norm() <= 100 * eps * epithelium().axial_stiffness() * (1e-5 / 2e-4));
}

TEST_CASE("epithelium_membrane: rigid translation gives zero force", "[epithelium_membrane]") {
    const EpitheliumMembrane m = epithelium();
    for (const Vec2& c : {Vec2(1e-4, 0.0), Vec2(-3e-5, 7e-5), Vec2(0.0, 1.0)}) {
        const Vec4 r = force(m, facet(2e-4, 0.9), c, c);
        CHECK(r.cwiseAbs().maxCoeff() == 0.0);
    }
}

TEST_CASE("epithelium_membrane: small rigid rotation gives a second-order force", "[epithelium_membrane]") {
    // u = (R(θ) − I)(X − X0): ε_tt = t·(R − I)t = cos θ − 1 = −θ²/2 + O(θ⁴), so the force is
    // −E* d (1 − cos θ) along t: second order in θ (the linear bar is not rotation invariant,
    // which is the small-strain approximation of §3.2(d)).
    const EpitheliumMembrane m = epithelium();
    const Facet f = facet(2e-4, 0.4);
    const Vec2 X0(0.5e-3, 2.0e-3);
    const Vec2 t = edge(f).normalized();
    std::vector<double> thetas, forces;
    for (double theta = 1e-2; theta > 1e-4; theta *= 0.5) {
        CAPTURE(theta);
        const Mat2 Q = rotation(theta) - Mat2::Identity();
        const Vec2 Xa = f.X[0].head<2>(), Xb = f.X[1].head<2>();
        const Vec4 r = force(m, f, Q * (Xa - X0), Q * (Xb - X0));
        const double N = r.tail<2>().dot(t);
        // exact value; round-off of ε_tt ≈ ε_mach |X − X0| θ / L relative to θ²/2
        const double expected = m.axial_stiffness() * (std::cos(theta) - 1.0);
        const double roundoff = 100 * eps * m.axial_stiffness() * ((Xb - X0).norm() / 2e-4) * theta;
        CHECK(std::abs(N - expected) <= roundoff);
        thetas.push_back(theta);
        forces.push_back(r.norm());
    }
    // fitted exponent of |r| against θ: 2 (a first-order force would give 1)
    CHECK(vfsim::fd::fitted_exponent(thetas, forces) == Approx(2.0).margin(1e-3));
}

TEST_CASE("epithelium_membrane: K against central differences of r", "[epithelium_membrane]") {
    const EpitheliumMembrane m = epithelium();
    std::mt19937 gen(42);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const double theta : {0.3, 1.9}) {
        const Facet f = facet(1.5e-4, theta);
        for (int k = 0; k < 5; ++k) {
            CAPTURE(theta, k);
            const Vec2 ua = 1e-5 * Vec2(u(gen), u(gen)), ub = 1e-5 * Vec2(u(gen), u(gen));
            Vec4 dir;
            for (int i = 0; i < 4; ++i) dir(i) = u(gen);
            dir.normalize();
            Mat4 K = Mat4::Constant(NAN);
            force(m, f, ua, ub, &K);
            const auto g = [&](double h) { return force(m, f, ua + h * dir.head<2>(), ub + h * dir.tail<2>()); };
            const auto study = vfsim::fd::central_difference(g, Vec4(K * dir), 1.5e-4);
            INFO(study.table());
            CHECK(study.best_relative_error() <= vfsim::fd::kTolerance);
            CHECK(study.second_order());
            // K is symmetric and annihilates rigid translations
            CHECK((K - K.transpose()).cwiseAbs().maxCoeff() == 0.0);
            CHECK((K * Vec4(1, 0, 1, 0)).cwiseAbs().maxCoeff() == 0.0);
            CHECK((K * Vec4(0, 1, 0, 1)).cwiseAbs().maxCoeff() == 0.0);
        }
    }
    // the explicit form: K = (E* d/L) [[t⊗t, −t⊗t], [−t⊗t, t⊗t]]
    const Facet f = facet(1e-4, 0.0);  // t = (1, 0): only the xx entries
    Mat4 K;
    force(m, f, Vec2::Zero(), Vec2::Zero(), &K);
    const double k = m.axial_stiffness() / 1e-4;
    Mat4 expected = Mat4::Zero();
    expected(0, 0) = expected(2, 2) = k;
    expected(0, 2) = expected(2, 0) = -k;
    CHECK((K - expected).cwiseAbs().maxCoeff() <= 100 * eps * k);
}

TEST_CASE("epithelium_membrane: bad input is refused", "[epithelium_membrane]") {
    const EpitheliumMembrane m = epithelium();
    Vec4 r;
    Mat4 K;
    Facet f = facet(1e-4, 0.3);
    CHECK(evaluate(m, f, Vec2(NAN, 0), Vec2::Zero(), r, &K) == Status::inadmissible);
    CHECK(evaluate(m, f, Vec2::Zero(), Vec2(0, INFINITY), r, &K) == Status::inadmissible);
    f.X[1] = f.X[0];  // zero length
    CHECK(evaluate(m, f, Vec2::Zero(), Vec2::Zero(), r, &K) == Status::failed);
    CHECK_THROWS_AS(EpitheliumMembrane(0.0, 0.4, 5e-5), vfsim::Error);
    CHECK_THROWS_AS(EpitheliumMembrane(5e4, 0.5, 5e-5), vfsim::Error);
    CHECK_THROWS_AS(EpitheliumMembrane(5e4, 0.4, 0.0), vfsim::Error);
}

namespace {

/// A triangle facet (3D) with vertices X0, X1, X2 (m).
Facet triangle(const Vec3& X0, const Vec3& X1, const Vec3& X2) {
    Facet f;
    f.dim = 3;
    f.X = {X0, X1, X2};
    f.normal = (X1 - X0).cross(X2 - X0).normalized();
    return f;
}

/// A tilted triangle near the M5 surface: nodes not aligned with any axis.
Facet tilted_triangle() {
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized())).toRotationMatrix();
    return triangle(Vec3(1.2e-3, 4.1e-3, 2e-3), Vec3(1.2e-3, 4.1e-3, 2e-3) + R * Vec3(3e-4, 0, 0),
                    Vec3(1.2e-3, 4.1e-3, 2e-3) + R * Vec3(1e-4, 2.5e-4, 0));
}

}  // namespace

TEST_CASE("epithelium_membrane 3D: uniform in-plane strain gives the plane-stress resultants (C11)",
          "[epithelium_membrane][3d]") {
    const EpitheliumMembrane m = epithelium();
    const Facet f = tilted_triangle();
    // Tangent basis t1, t2 and a uniform in-surface strain [e11, e22, g12] imposed through
    // u(X) = G (X − X0) with G = e11 t1t1ᵀ + e22 t2t2ᵀ + g12/2 (t1t2ᵀ + t2t1ᵀ) (symmetric).
    const Vec3 t1 = (f.X[1] - f.X[0]).normalized(), t2 = f.normal.cross(t1);
    const double e11 = 1.3e-3, e22 = -0.7e-3, g12 = 0.9e-3;
    const vfsim::Mat3 G =
        e11 * t1 * t1.transpose() + e22 * t2 * t2.transpose() + 0.5 * g12 * (t1 * t2.transpose() + t2 * t1.transpose());
    FacetVector u = FacetVector::Zero(), r;
    for (int k = 0; k < 3; ++k) u.segment<3>(3 * k) = G * (f.X[k] - f.X[0]);
    REQUIRE(m.facet_force(f, u, r, nullptr) == Status::ok);
    // Expected: resultants N = d E/(1−ν²)[e11 + ν e22, ν e11 + e22, (1−ν)/2 g12]; nodal forces
    // r_k = A N·g_k with the traction tensor N11 t1t1 + N22 t2t2 + N12 (t1t2 + t2t1) acting on ∇N_k.
    const double Ed = m.axial_stiffness();
    const double nu = 0.4;
    const double N11 = Ed * (e11 + nu * e22), N22 = Ed * (nu * e11 + e22), N12 = Ed * 0.5 * (1 - nu) * g12;
    const vfsim::Mat3 Nt =
        N11 * t1 * t1.transpose() + N22 * t2 * t2.transpose() + N12 * (t1 * t2.transpose() + t2 * t1.transpose());
    const double A = 0.5 * (f.X[1] - f.X[0]).cross(f.X[2] - f.X[0]).norm();
    double worst = 0, scale = 0;
    for (int k = 0; k < 3; ++k) {
        // ∇_s N_k: the in-surface vector with ∇N_k·(X_j − X_k) = δ_jk − 1 for the other nodes.
        const Vec3 ea = f.X[(k + 1) % 3] - f.X[k], eb = f.X[(k + 2) % 3] - f.X[k];
        Eigen::Matrix2d M;
        M << ea.dot(t1), ea.dot(t2), eb.dot(t1), eb.dot(t2);
        const Eigen::Vector2d g2 = M.inverse() * Eigen::Vector2d(-1, -1);
        const Vec3 g = g2[0] * t1 + g2[1] * t2;
        const Vec3 want = A * Nt * g;
        worst = std::max(worst, (r.segment<3>(3 * k) - want).cwiseAbs().maxCoeff());
        scale = std::max(scale, want.cwiseAbs().maxCoeff());
    }
    INFO("worst " << worst << " of " << scale);
    CHECK(worst <= 1e-12 * scale);
    // Equilibrium of the element: the nodal forces sum to zero.
    CHECK((r.segment<3>(0) + r.segment<3>(3) + r.segment<3>(6)).norm() <= 1e-13 * scale);
}

TEST_CASE("epithelium_membrane 3D: normal displacement and rigid motions give no force (C11)",
          "[epithelium_membrane][3d]") {
    const EpitheliumMembrane m = epithelium();
    const Facet f = tilted_triangle();
    FacetVector r, u = FacetVector::Zero();
    // Any field along the normal (different at each node): the membrane does not bend.
    for (int k = 0; k < 3; ++k) u.segment<3>(3 * k) = (1e-5 * (k + 1)) * f.normal;
    REQUIRE(m.facet_force(f, u, r, nullptr) == Status::ok);
    CHECK(r.head<9>().cwiseAbs().maxCoeff() <= 1e-12 * m.axial_stiffness() * 1e-5);
    // A small rigid rotation about the normal (in-surface): a linear law sees zero strain.
    const vfsim::Mat3 W = (vfsim::Mat3() << 0, -f.normal.z(), f.normal.y(), f.normal.z(), 0, -f.normal.x(),
                           -f.normal.y(), f.normal.x(), 0)
                              .finished();
    for (int k = 0; k < 3; ++k) u.segment<3>(3 * k) = 1e-4 * W * (f.X[k] - f.X[0]) + Vec3(1e-5, -2e-5, 3e-5);
    REQUIRE(m.facet_force(f, u, r, nullptr) == Status::ok);
    CHECK(r.head<9>().cwiseAbs().maxCoeff() <= 1e-12 * m.axial_stiffness() * 1e-4);
}

TEST_CASE("epithelium_membrane 3D: the stiffness is constant, symmetric and the exact derivative of r (C11)",
          "[epithelium_membrane][3d]") {
    const EpitheliumMembrane m = epithelium();
    const Facet f = tilted_triangle();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(-1e-4, 1e-4);
    FacetVector u0 = FacetVector::Zero(), u1 = FacetVector::Zero(), r0, r1, du = FacetVector::Zero();
    for (int k = 0; k < 9; ++k) u0[k] = d(rng), u1[k] = d(rng), du[k] = d(rng);
    FacetMatrix K0, K1;
    REQUIRE(m.facet_force(f, u0, r0, &K0) == Status::ok);
    REQUIRE(m.facet_force(f, u1, r1, &K1) == Status::ok);
    const Eigen::Matrix<double, 9, 9> k0 = K0.block<9, 9>(0, 0), k1 = K1.block<9, 9>(0, 0);
    CHECK(k0 == k1);  // independent of u
    CHECK((k0 - k0.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * k0.cwiseAbs().maxCoeff());
    // Linear: r(u1) − r(u0) = K (u1 − u0) (central difference is exact to round-off).
    const Eigen::Matrix<double, 9, 1> diff = (r1 - r0).head<9>() - k0 * (u1 - u0).head<9>();
    CHECK(diff.cwiseAbs().maxCoeff() <= 1e-12 * k0.cwiseAbs().maxCoeff() * 2e-4);
}

TEST_CASE("epithelium_membrane 3D: two extruded layers give h times the 2D bar (C3 membrane term)",
          "[epithelium_membrane][3d]") {
    // A 2D facet a→b extruded over z ∈ [−h, h]; each layer's quad is split into 2 triangles the
    // same way. With u_z = 0 and u independent of z, the in-plane forces on the middle-plane
    // nodes (summed over both layers) equal h times the 2D bar's, and their z parts cancel.
    const EpitheliumMembrane m = epithelium();
    const Facet f2 = facet(2.3e-4, 0.45);
    const Vec2 ua(1.1e-5, -0.4e-5), ub(-0.3e-5, 0.8e-5);
    Vec4 r2;
    REQUIRE(evaluate(m, f2, ua, ub, r2, nullptr) == Status::ok);
    const double h = 1e-3;
    const Vec3 Xa = f2.X[0], Xb = f2.X[1];
    const Vec3 Ua(ua.x(), ua.y(), 0), Ub(ub.x(), ub.y(), 0);
    // mid-plane nodes a0, b0 (z = 0); layer below (z = −h), layer above (z = +h).
    Vec3 Fa = Vec3::Zero(), Fb = Vec3::Zero();
    for (int layer = 0; layer < 2; ++layer) {
        const double zl = layer == 0 ? -h : 0.0, zu = zl + h;
        const Vec3 a_lo = Xa + Vec3(0, 0, zl), b_lo = Xb + Vec3(0, 0, zl);
        const Vec3 a_hi = Xa + Vec3(0, 0, zu), b_hi = Xb + Vec3(0, 0, zu);
        // Split (a_lo, b_lo, b_hi) and (a_lo, b_hi, a_hi), identical in both layers.
        const std::array<std::array<Vec3, 3>, 2> tris = {{{a_lo, b_lo, b_hi}, {a_lo, b_hi, a_hi}}};
        const std::array<std::array<int, 3>, 2> which = {{{0, 1, 1}, {0, 1, 0}}};  // 0 = a, 1 = b
        const std::array<std::array<int, 3>, 2> upper = {{{0, 0, 1}, {0, 1, 1}}};
        for (int t = 0; t < 2; ++t) {
            const Facet f = triangle(tris[t][0], tris[t][1], tris[t][2]);
            FacetVector u = FacetVector::Zero(), r;
            for (int k = 0; k < 3; ++k) u.segment<3>(3 * k) = which[t][k] ? Ub : Ua;
            REQUIRE(m.facet_force(f, u, r, nullptr) == Status::ok);
            for (int k = 0; k < 3; ++k) {
                const bool on_mid = (layer == 0) == (upper[t][k] == 1);
                if (!on_mid) continue;
                (which[t][k] ? Fb : Fa) += r.segment<3>(3 * k);
            }
        }
    }
    const double scale = r2.cwiseAbs().maxCoeff() * h;
    CHECK((Fa.head<2>() - h * r2.head<2>()).cwiseAbs().maxCoeff() <= 1e-12 * scale);
    CHECK((Fb.head<2>() - h * r2.tail<2>()).cwiseAbs().maxCoeff() <= 1e-12 * scale);
    CHECK(std::abs(Fa.z()) <= 1e-12 * scale);
    CHECK(std::abs(Fb.z()) <= 1e-12 * scale);
}

TEST_CASE("epithelium_membrane: handles 2D and 3D facets, refuses a degenerate triangle", "[epithelium_membrane]") {
    const EpitheliumMembrane m = epithelium();
    CHECK(m.handles_dimension(2));
    CHECK(m.handles_dimension(3));
    Facet f = triangle(Vec3(0, 0, 0), Vec3(1e-4, 0, 0), Vec3(2e-4, 0, 0));
    FacetVector r;
    CHECK(m.facet_force(f, FacetVector::Zero(), r, nullptr) == Status::failed);
    f.dim = 4;
    CHECK(m.facet_force(f, FacetVector::Zero(), r, nullptr) == Status::failed);
}
