// The SDK's tensor helpers (vfsim/tensor.hpp) against their definitions, entry by entry, and
// the SVK tangent against central differences of the SVK stress. Identities are exact in
// floating point up to a few ulps (1e-14 relative); the differences are quadratic in E, so
// the central difference is exact up to round-off (1e-9 relative at h = 1e-6).
#include <catch2/catch.hpp>

#include <vfsim/tensor.hpp>

using namespace vfsim;
using namespace vfsim::tensor;

namespace {
double delta(int i, int j) { return i == j ? 1.0 : 0.0; }
Mat3 sample(double a) {
    Mat3 A;
    A << 0.3, -0.2 * a, 0.1, 0.5, 1.1 * a, -0.4, 0.2, 0.7, -0.9;
    return A;
}
}  // namespace

TEST_CASE("tensor helpers: Lamé parameters", "[tensor]") {
    CHECK(lame_mu(2.5e3, 0.4) == Approx(2.5e3 / 2.8).epsilon(1e-15));
    CHECK(lame_lambda(2.5e3, 0.4) == Approx(2.5e3 * 0.4 / (1.4 * 0.2)).epsilon(1e-15));
    CHECK(lame_lambda(1.0, 0.0) == 0.0);
}

TEST_CASE("tensor helpers: identities and products entry by entry", "[tensor]") {
    const Mat3 A = sample(1.0), B = sample(-2.0);
    const Tensor4 I4 = symmetric_identity(), II = identity_dyad(), AB = dyad(A, B), AoB = symmetric_product(A, B);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) {
                    CAPTURE(i, j, k, l);
                    CHECK(index(i, j) == 3 * i + j);
                    CHECK(I4(index(i, j), index(k, l)) ==
                          0.5 * (delta(i, k) * delta(j, l) + delta(i, l) * delta(j, k)));
                    CHECK(II(index(i, j), index(k, l)) == delta(i, j) * delta(k, l));
                    CHECK(AB(index(i, j), index(k, l)) == A(i, j) * B(k, l));
                    CHECK(AoB(index(i, j), index(k, l)) == 0.5 * (A(i, k) * B(j, l) + A(i, l) * B(j, k)));
                }
    CHECK((symmetric_product(Mat3::Identity(), Mat3::Identity()) - I4).norm() == 0.0);
    CHECK((contract(I4, A) - sym(A)).norm() <= 1e-15 * A.norm());
    CHECK((isotropic_tangent(2.0, 3.0) - (2.0 * II + 6.0 * I4)).norm() <= 1e-14);
}

TEST_CASE("tensor helpers: Green strain, SVK stress and its tangent", "[tensor]") {
    const Mat3 F = Mat3::Identity() + 0.2 * sample(0.5);
    CHECK((green_lagrange(F) - 0.5 * (F.transpose() * F - Mat3::Identity())).norm() == 0.0);
    CHECK(green_lagrange(Mat3::Identity()).norm() == 0.0);
    const double lambda = lame_lambda(2.5e3, 0.4), mu = lame_mu(2.5e3, 0.4);
    const Mat3 E = green_lagrange(F);
    const Mat3 S = svk_stress(E, lambda, mu);
    CHECK((S - (lambda * E.trace() * Mat3::Identity() + 2 * mu * E)).norm() <= 1e-14 * S.norm());
    CHECK((contract(isotropic_tangent(lambda, mu), E) - S).norm() <= 1e-12 * S.norm());
    // ∂S/∂E along a symmetric direction against a central difference (S is linear in E)
    const Mat3 dE = sym(sample(-1.3));
    const double h = 1e-6;
    const Mat3 fd = (svk_stress(E + h * dE, lambda, mu) - svk_stress(E - h * dE, lambda, mu)) / (2 * h);
    CHECK((fd - contract(isotropic_tangent(lambda, mu), dE)).norm() <= 1e-9 * fd.norm());
}
