// Modal analysis (tools/analysis) against closed forms: a cantilever's first three bending
// frequencies against Euler–Bernoulli, converging under refinement, and a free block's rigid
// modes at zero frequency, in 2D (P1 triangles, plane strain) and 3D (P1 tetrahedra).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "../../materials/linear_elastic/linear_elastic.hpp"
#include "../support/structured_mesh.hpp"
#include "../support/tet_mesh.hpp"
#include "analysis/linearised_solid.hpp"
#include "analysis/modal_solver.hpp"

using namespace vfsim;
using namespace vfsim::analysis;

namespace {

constexpr double E = 1e4, rho = 1000.0;  // ν = 0: plane strain, plane stress and the 3D beam agree
constexpr double beta_L[3] = {1.875104068711961, 4.694091132974175, 7.854757438237613};

std::unique_ptr<System> make_system(Mesh mesh) {
    auto sys = std::make_unique<System>(std::move(mesh));
    Region r;
    r.name = "solid";
    r.cells = sys->mesh().cells_of("solid");
    r.material = std::make_shared<laws::LinearElastic>(E, 0.0, rho);
    r.density = rho;
    sys->add_region(std::move(r));
    return sys;
}

/// Euler–Bernoulli clamped–free: ω_n = (β_n L)² √(EI / (ρ A)) / L² with I/A = h²/12 (Hz).
double euler_bernoulli_hz(int n, double L, double h) {
    return beta_L[n] * beta_L[n] / (L * L) * h / std::sqrt(12.0) * std::sqrt(E / rho) / (2 * std::numbers::pi);
}

/// Share of a mode's (unweighted) squared displacement in component `comp`.
double component_share(const System& sys, const ReducedSolid& s, const Eigen::VectorXd& shape, int comp) {
    const Vector phi = expand(s, shape, sys.num_dofs());
    double part = 0, total = 0;
    for (int node = 0; node < static_cast<int>(sys.mesh().nodes.size()); ++node)
        for (int i = 0; i < sys.dim(); ++i) {
            const double v = phi[sys.dofs().dof(node, i)];
            total += v * v;
            if (i == comp) part += v * v;
        }
    return part / total;
}

/// The frequencies (Hz) of the first three modes that bend in y (≥ 90 % of the motion in y).
std::vector<double> bending_frequencies(System& sys, int modes) {
    const ReducedSolid s = linearise_solid(sys, Vector::Zero(sys.num_dofs()));
    ModalSettings ms;
    ms.modes = modes;
    const ModalResult r = solve_modes(s, ms);
    REQUIRE(r.converged);
    std::vector<double> f;
    for (int i = 0; i < r.eigenvalues.size() && f.size() < 3; ++i)
        if (component_share(sys, s, r.shapes.col(i), 1) > 0.9) f.push_back(frequency_hz(r.eigenvalues[i]));
    REQUIRE(f.size() == 3);
    return f;
}

}  // namespace

TEST_CASE("2D cantilever: the first three bending frequencies converge to Euler–Bernoulli", "[modal][2d]") {
    const double L = 1.0, h = 0.025;  // L/h = 40: shear and rotary inertia shift mode 3 by ~1 %
    std::vector<std::array<double, 3>> errors;
    for (int k : {1, 2, 4}) {
        auto sys = make_system(testing::structured_rectangle(L, h, 80 * k, 2 * k));
        sys->constrain(sys->mesh().nodes_of("left", 1), {true, true, false});
        sys->finalize();
        const std::vector<double> f = bending_frequencies(*sys, 6);
        std::array<double, 3> e{};
        for (int n = 0; n < 3; ++n) {
            const double fe = euler_bernoulli_hz(n, L, h);
            e[n] = std::abs(f[n] - fe) / fe;
            INFO("refinement " << k << " mode " << n + 1 << ": " << f[n] << " Hz vs Euler–Bernoulli " << fe
                               << " Hz, relative error " << e[n]);
            CHECK(f[n] > 0);
            WARN("refinement " << k << " mode " << n + 1 << ": " << f[n] << " Hz vs Euler–Bernoulli " << fe
                               << " Hz, relative error " << e[n]);
        }
        errors.push_back(e);
    }
    // P1 triangles in bending converge at O(h²): each halving of h must cut the error by > 3
    // (measured: 3.6–3.9), and the finest mesh lies within 3 % (measured: 1.6–2.3 %).
    for (int n = 0; n < 3; ++n) {
        CHECK(errors[1][n] < errors[0][n] / 3);
        CHECK(errors[2][n] < errors[1][n] / 3);
        CHECK(errors[2][n] < 0.03);
    }
}

TEST_CASE("3D cantilever: the first three bending frequencies converge to Euler–Bernoulli", "[modal][3d]") {
    // Section h × 2h (y × z): bending in y is the softer one, so its modes are not degenerate
    // with those in z (with a square section either pair mixes y and z arbitrarily).
    const double L = 1.0, h = 0.05;  // L/h = 20
    std::vector<std::array<double, 3>> errors;
    for (int k : {1, 2}) {
        auto sys = make_system(testing::structured_box(L, h, 2 * h, 40 * k, 2 * k, 4 * k));
        sys->constrain(sys->mesh().nodes_of("x0", 2), {true, true, true});
        sys->finalize();
        const std::vector<double> f = bending_frequencies(*sys, 10);
        std::array<double, 3> e{};
        for (int n = 0; n < 3; ++n) {
            const double fe = euler_bernoulli_hz(n, L, h);
            e[n] = std::abs(f[n] - fe) / fe;
            WARN("refinement " << k << " mode " << n + 1 << ": " << f[n] << " Hz vs Euler–Bernoulli " << fe
                               << " Hz, relative error " << e[n]);
        }
        errors.push_back(e);
    }
    for (int n = 0; n < 3; ++n) CHECK(errors[1][n] < errors[0][n]);
}

namespace {

/// A free (unconstrained) distorted block: the first `rigid` eigenvalues are zero to round-off
/// against the first elastic one, and their modes span the rigid motions (translations and
/// infinitesimal rotations about the axes) in the mass inner product.
void check_rigid_modes(System& sys, int rigid) {
    const ReducedSolid s = linearise_solid(sys, Vector::Zero(sys.num_dofs()));
    REQUIRE(s.free_dofs.size() == static_cast<size_t>(sys.num_dofs()));
    ModalSettings ms;
    ms.modes = rigid + 3;
    const ModalResult r = solve_modes(s, ms);
    REQUIRE(r.converged);
    const double first_elastic = r.eigenvalues[rigid];
    CHECK(first_elastic > 0);
    for (int i = 0; i < rigid; ++i) {
        INFO("rigid mode " << i + 1 << ": λ = " << r.eigenvalues[i] << " rad²/s², first elastic " << first_elastic);
        CHECK(std::abs(r.eigenvalues[i]) < 1e-8 * first_elastic);
    }
    CHECK(r.eigenvalues[rigid] > 1e3 * std::abs(r.eigenvalues[rigid - 1]));
    // The rigid motions, projected M-orthogonally onto the span of the zero modes, stay whole.
    const Mesh& m = sys.mesh();
    const Eigen::MatrixXd Phi = r.shapes.leftCols(rigid);
    std::vector<Vector> motions;
    for (int c = 0; c < sys.dim(); ++c) {
        Vector t = Vector::Zero(sys.num_dofs());
        for (int n = 0; n < static_cast<int>(m.nodes.size()); ++n) t[sys.dofs().dof(n, c)] = 1.0;
        motions.push_back(t);
    }
    const int axes = sys.dim() == 3 ? 3 : 1;
    for (int a = 0; a < axes; ++a) {  // rotation about axis z (2D), x, y, z (3D): u = e_a × X
        const int axis = sys.dim() == 3 ? a : 2;
        Vector t = Vector::Zero(sys.num_dofs());
        for (int n = 0; n < static_cast<int>(m.nodes.size()); ++n) {
            const Vec3 w = Vec3::Unit(axis).cross(m.nodes[n]);
            for (int c = 0; c < sys.dim(); ++c) t[sys.dofs().dof(n, c)] = w[c];
        }
        motions.push_back(t);
    }
    REQUIRE(static_cast<int>(motions.size()) == rigid);
    for (const Vector& t : motions) {
        const Vector rest = t - Phi * (Phi.transpose() * (s.M * t));
        CHECK(std::sqrt(rest.dot(s.M * rest)) < 1e-7 * std::sqrt(t.dot(s.M * t)));
    }
}

}  // namespace

TEST_CASE("2D free block: three rigid modes at zero frequency", "[modal][2d][rigid]") {
    auto sys = make_system(testing::structured_rectangle(1.0, 0.5, 8, 4, 0.0, 0.2));
    sys->finalize();
    check_rigid_modes(*sys, 3);
}

TEST_CASE("3D free block: six rigid modes at zero frequency", "[modal][3d][rigid]") {
    auto sys = make_system(testing::structured_box(1.0, 0.5, 0.4, 6, 4, 3, 0.2));
    sys->finalize();
    check_rigid_modes(*sys, 6);
}

TEST_CASE("the mode shapes are mass-orthonormal and the eigenvalues ascend", "[modal]") {
    auto sys = make_system(testing::structured_rectangle(1.0, 0.2, 20, 4, 0.0, 0.2));
    sys->constrain(sys->mesh().nodes_of("left", 1), {true, true, false});
    sys->finalize();
    const ReducedSolid s = linearise_solid(*sys, Vector::Zero(sys->num_dofs()));
    CHECK(s.asymmetry < 1e-12);
    CHECK(s.free_dofs.size() == static_cast<size_t>(sys->num_dofs() - 2 * 5));
    ModalSettings ms;
    ms.modes = 8;
    const ModalResult r = solve_modes(s, ms);
    REQUIRE(r.converged);
    const Eigen::MatrixXd G = r.shapes.transpose() * (s.M * r.shapes);
    CHECK((G - Eigen::MatrixXd::Identity(8, 8)).cwiseAbs().maxCoeff() < 1e-10);
    for (int i = 0; i < 8; ++i) {
        const Eigen::VectorXd res = s.K * r.shapes.col(i) - r.eigenvalues[i] * (s.M * r.shapes.col(i));
        CHECK(res.norm() < 1e-8 * r.eigenvalues[i] * (s.M * r.shapes.col(i)).norm());
        if (i > 0) CHECK(r.eigenvalues[i] >= r.eigenvalues[i - 1]);
    }
    // The same eigenvalues as a dense solve of the whole problem.
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense{Eigen::MatrixXd(s.K), Eigen::MatrixXd(s.M)};
    for (int i = 0; i < 8; ++i) CHECK(r.eigenvalues[i] == Approx(dense.eigenvalues()[i]).epsilon(1e-9));
}

TEST_CASE("more modes than free unknowns: all of them, by the dense solver", "[modal]") {
    auto sys = make_system(testing::structured_rectangle(1.0, 1.0, 1, 1));
    sys->constrain(sys->mesh().nodes_of("left", 1), {true, true, false});
    sys->finalize();
    const ReducedSolid s = linearise_solid(*sys, Vector::Zero(sys->num_dofs()));
    REQUIRE(s.free_dofs.size() == 4);
    ModalSettings ms;
    ms.modes = 10;
    const ModalResult r = solve_modes(s, ms);
    REQUIRE(r.converged);
    REQUIRE(r.eigenvalues.size() == 4);
    for (int i = 0; i < 4; ++i) {
        const Eigen::VectorXd res = s.K * r.shapes.col(i) - r.eigenvalues[i] * (s.M * r.shapes.col(i));
        CHECK(res.norm() < 1e-9 * r.eigenvalues[3]);
    }
}

TEST_CASE("a non-symmetric tangent is refused with the reason", "[modal]") {
    auto sys = make_system(testing::structured_rectangle(1.0, 0.2, 10, 2));
    sys->constrain(sys->mesh().nodes_of("left", 1), {true, true, false});
    sys->finalize();
    ReducedSolid s = linearise_solid(*sys, Vector::Zero(sys->num_dofs()));
    s.K.coeffRef(0, 1) += 1e-3 * s.K.coeff(0, 0);  // a follower-load-like asymmetry
    s.asymmetry = SparseMatrix(s.K - SparseMatrix(s.K.transpose())).norm() / s.K.norm();
    const ModalResult r = solve_modes(s, ModalSettings{});
    CHECK_FALSE(r.converged);
    CHECK(r.failure.find("not symmetric") != std::string::npos);
}
