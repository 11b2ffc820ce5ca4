// Rayleigh damping C = αM + βK_lin (models spec §1.2) through the kernel: the assembled damping
// matrix equals αM + βK of a linear-elastic cantilever, every underdamped mode's damping ratio
// from the damped eigenvalues equals α/(2ω) + βω/2 (and |λ| = ω), and the free decay of mode 1
// under Newmark has the logarithmic decrement 2πζ/√(1 − ζ²).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "../../materials/linear_elastic/linear_elastic.hpp"
#include "../../tests/support/structured_mesh.hpp"
#include "drivers/newmark.hpp"
#include "fem/system.hpp"
#include "rayleigh_damping.hpp"

using namespace vfsim;
using Dense = Eigen::MatrixXd;

namespace {

constexpr double E = 1e6, nu = 0.3, rho = 1000.0;  // Pa, 1, kg/m³
constexpr double alpha = 2.0, beta = 2e-4;         // 1/s, s

std::unique_ptr<System> cantilever() {
    auto sys = std::make_unique<System>(testing::structured_rectangle(0.1, 0.01, 20, 2));
    Region r;
    r.name = "solid";
    r.cells = sys->mesh().cells_of("solid");
    r.material = std::make_shared<laws::LinearElastic>(E, nu, rho);
    r.viscosity = std::make_shared<laws::RayleighStiffness>(beta, E, nu);
    r.viscosity_type = "rayleigh_stiffness";
    r.body = std::make_shared<laws::RayleighMass>(alpha);
    r.body_type = "rayleigh_mass";
    r.density = rho;
    sys->add_region(std::move(r));
    sys->constrain(sys->mesh().nodes_of("left", 1), {true, true, false});
    sys->finalize();
    return sys;
}

std::vector<int> free_dofs(const System& sys) {
    std::vector<int> f;
    for (int d = 0; d < sys.num_dofs(); ++d)
        if (!sys.constrained()[d]) f.push_back(d);
    return f;
}

Dense restrict(const SparseMatrix& A, const std::vector<int>& f) {
    const Dense full(A);
    Dense r(f.size(), f.size());
    for (std::size_t i = 0; i < f.size(); ++i)
        for (std::size_t j = 0; j < f.size(); ++j) r(i, j) = full(f[i], f[j]);
    return r;
}

struct Matrices {
    Dense K, C, M;
};

/// K = ∂R/∂u at rest, C = ∂R/∂u̇ (the tangent with c_v = 1 minus c_v = 0), M, on the free unknowns.
Matrices matrices(System& sys) {
    const std::vector<int> f = free_dofs(sys);
    const Vector zero = Vector::Zero(sys.num_dofs());
    SparseMatrix J0 = sys.pattern(), J1 = sys.pattern();
    Vector R;
    AssemblyRequest q;
    q.u = &zero;
    q.v = &zero;
    q.c_v = 0.0;
    REQUIRE(sys.assemble(q, R, &J0).ok());
    q.c_v = 1.0;
    REQUIRE(sys.assemble(q, R, &J1).ok());
    return {restrict(J0, f), restrict(SparseMatrix(J1 - J0), f), restrict(sys.mass(), f)};
}

}  // namespace

TEST_CASE("rayleigh_damping: the assembled damping matrix is alpha M + beta K", "[rayleigh]") {
    auto sys = cantilever();
    const Matrices m = matrices(*sys);
    const double err = (m.C - (alpha * m.M + beta * m.K)).norm() / m.C.norm();
    INFO("|C - (aM + bK)| / |C| = " << err);
    CHECK(err < 1e-11);  // round-off of two element sums (measured 4e-13)
}

TEST_CASE("rayleigh_damping: damped eigenvalues give zeta_i = alpha/(2 omega_i) + beta omega_i/2", "[rayleigh]") {
    auto sys = cantilever();
    const Matrices m = matrices(*sys);
    const Eigen::Index n = m.K.rows();
    Eigen::GeneralizedSelfAdjointEigenSolver<Dense> undamped(m.K, m.M);
    REQUIRE(undamped.info() == Eigen::Success);
    // First-order form: d/dt [u; v] = [[0, I], [−M⁻¹K, −M⁻¹C]] [u; v].
    const Eigen::LDLT<Dense> Mf(m.M);
    Dense A = Dense::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -Mf.solve(m.K);
    A.bottomRightCorner(n, n) = -Mf.solve(m.C);
    Eigen::EigenSolver<Dense> damped(A, false);
    REQUIRE(damped.info() == Eigen::Success);
    const Eigen::VectorXcd lambda = damped.eigenvalues();
    int checked = 0;
    double worst = 0;
    std::printf("Rayleigh damping (alpha = %g 1/s, beta = %g s), 2D cantilever, %d free unknowns:\n", alpha, beta,
                int(n));
    for (int i = 0; i < n && checked < 8; ++i) {
        const double omega = std::sqrt(undamped.eigenvalues()[i]);
        const double zeta = alpha / (2 * omega) + beta * omega / 2;
        if (zeta >= 0.9) break;  // overdamped from here on: no oscillating pair to compare
        Eigen::Index best = 0;
        for (Eigen::Index k = 1; k < lambda.size(); ++k)
            if (lambda[k].imag() > 0 &&
                std::abs(std::abs(lambda[k]) - omega) < std::abs(std::abs(lambda[best]) - omega))
                best = k;
        const std::complex<double> l = lambda[best];
        const double zeta_measured = -l.real() / std::abs(l);
        std::printf("  mode %d: f = %8.3f Hz, zeta = %.10f, formula %.10f, |lambda|/omega - 1 = %.1e\n", i + 1,
                    omega / (2 * std::numbers::pi), zeta_measured, zeta, std::abs(l) / omega - 1);
        // The dense eigen solve of the first-order form (‖A‖ ≈ ω_max² ≫ ω_i²) is accurate to
        // ~1e-8 here, not to round-off: 1e-6 is its margin; C = αM + βK itself is exact (above).
        CHECK(std::abs(l) / omega == Approx(1.0).epsilon(1e-6));
        CHECK(zeta_measured == Approx(zeta).epsilon(1e-6));
        CHECK(l.imag() == Approx(omega * std::sqrt(1 - zeta * zeta)).epsilon(1e-6));
        worst = std::max(worst, std::abs(zeta_measured - zeta) / zeta);
        ++checked;
    }
    std::printf("  worst relative zeta error %.2e over %d modes\n", worst, checked);
    CHECK(checked >= 4);
}

TEST_CASE("rayleigh_damping: free decay of mode 1 under Newmark has the log decrement 2 pi zeta/sqrt(1-zeta^2)",
          "[rayleigh]") {
    auto sys = cantilever();
    const Matrices m = matrices(*sys);
    const std::vector<int> f = free_dofs(*sys);
    Eigen::GeneralizedSelfAdjointEigenSolver<Dense> undamped(m.K, m.M);
    REQUIRE(undamped.info() == Eigen::Success);
    const double omega = std::sqrt(undamped.eigenvalues()[0]);
    const double zeta = alpha / (2 * omega) + beta * omega / 2;
    const Eigen::VectorXd phi_free = undamped.eigenvectors().col(0);

    // Start in mode 1 with a tiny velocity (SVK stays linear to ~1e-8), consistent acceleration.
    Vector phi = Vector::Zero(sys->num_dofs());
    for (std::size_t i = 0; i < f.size(); ++i) phi[f[i]] = phi_free[static_cast<Eigen::Index>(i)];
    phi *= 1e-7 / phi.cwiseAbs().maxCoeff();
    DynamicState s;
    s.u.setZero(sys->num_dofs());
    s.v = omega * phi;
    s.a = -(alpha + beta * omega * omega) * s.v;  // M⁻¹(−C v) for a mode of C = αM + βK
    const Vector Mphi = sys->mass() * phi;
    const double period = 2 * std::numbers::pi / omega;
    const int steps_per_period = 400;
    const double dt = period / steps_per_period;
    Newmark nm(0.5, 0.25);
    SparseMatrix J = sys->pattern();
    KluSolver solver;
    NewtonSettings ns;
    // The problem is linear: one Newton step lands on the round-off floor of R (≈ 1e-11 N/m
    // here, 1e-4 of the first residual, whose terms Ma, Cv, Ku nearly cancel), so stop there.
    ns.abs_tol = 1e-10;
    ns.rel_tol = 1e-30;
    AssemblyRequest q;
    DynamicAssemble assemble = [&](const Vector& uu, const Vector& vv, const Vector& aa, double c_v, double c_a,
                                   Vector& R, SparseMatrix* Jp) {
        q.u = &uu, q.v = &vv, q.a = &aa, q.c_v = c_v, q.c_a = c_a;
        const AssemblyStatus as = sys->assemble(q, R, Jp);
        return as.ok() ? std::string() : as.where;
    };
    std::vector<double> modal;  // φᵀM u: the mode's coordinate (times a constant)
    modal.push_back(0.0);
    for (int k = 0; k < 6 * steps_per_period; ++k) {
        const NewtonRecord rec = nm.step(assemble, s, dt, J, solver, ns);
        INFO("step " << k + 1 << ": " << rec.failure << ", residuals " << rec.residuals.front() << " -> "
                     << rec.residuals.back());
        REQUIRE(rec.converged);
        modal.push_back(Mphi.dot(s.u));
    }
    // successive maxima, refined by a parabola through the three samples around each
    std::vector<double> peaks;
    for (std::size_t k = 1; k + 1 < modal.size(); ++k)
        if (modal[k] > modal[k - 1] && modal[k] >= modal[k + 1] && modal[k] > 0) {
            const double a = modal[k - 1], b = modal[k], c = modal[k + 1];
            const double d = 0.5 * (a - c) / (a - 2 * b + c);
            peaks.push_back(b - 0.25 * (a - c) * d);
        }
    REQUIRE(peaks.size() >= 5);
    const double decrement = std::log(peaks.front() / peaks.back()) / double(peaks.size() - 1);
    const double expected = 2 * std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta);
    std::printf(
        "free decay of mode 1 (f = %.3f Hz, zeta = %.6f, dt = T/%d): log decrement %.6f, formula %.6f, "
        "rel. error %.2e over %zu peaks\n",
        omega / (2 * std::numbers::pi), zeta, steps_per_period, decrement, expected,
        std::abs(decrement - expected) / expected, peaks.size());
    // Average-acceleration Newmark is second order: the decrement is off by O((ωΔt)²) ≈ 2.5e-4
    CHECK(decrement == Approx(expected).epsilon(1e-3));
}

TEST_CASE("rayleigh_damping: the laws refuse bad parameters and states", "[rayleigh]") {
    CHECK_THROWS(laws::RayleighMass(-1.0));
    CHECK_THROWS(laws::RayleighStiffness(-1e-3, E, nu));
    CHECK_THROWS(laws::RayleighStiffness(1e-3, E, 0.5));
    BodyCoefficients c;
    CHECK(laws::RayleighMass(3.0).coefficients(NAN, c) == Status::inadmissible);
    REQUIRE(laws::RayleighMass(3.0).coefficients(1200.0, c) == Status::ok);
    CHECK(c.damping == 3.0 * 1200.0);
    CHECK(c.stiffness == 0.0);
}
