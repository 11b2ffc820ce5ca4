// The 2.5D anterior–posterior tension (models spec §1.5) through the kernel, on a free
// plane-strain block (no Dirichlet) of uniform E and ρ with clamped neighbour slices: the rigid
// modes (two translations and the rotation) are exact modes with ω² = 2(μ + σ_m)/(ρℓ²) and
// ζ = η/(2ρℓ²ω) (the spec's 175.08 rad/s = 27.86 Hz and 6.35e-3), a Newmark run of a rigid
// translation oscillates at that frequency, and the reference's sign makes them unstable.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "../../materials/kelvin_voigt/kelvin_voigt.hpp"
#include "../../materials/linear_elastic/linear_elastic.hpp"
#include "../../tests/support/structured_mesh.hpp"
#include "ap_tension.hpp"
#include "drivers/newmark.hpp"
#include "fem/system.hpp"

using namespace vfsim;
using Dense = Eigen::MatrixXd;

namespace {

// Spec §1.5 in SI: E = 1e5 dyn/cm² = 1e4 Pa, ν = 0.45, ρ = 1 g/cm³, ℓ = 1.5 cm, η = 5 P = 0.5 Pa·s.
constexpr double E = 1e4, nu = 0.45, rho = 1000.0, ell = 1.5e-2, eta = 0.5;

std::unique_ptr<System> free_block(double muscle_stress, bool reference_sign, bool viscous) {
    auto sys = std::make_unique<System>(testing::structured_rectangle(4e-3, 2e-3, 6, 3, 0.0, 0.2));
    laws::APTensionParameters p;
    p.E = E, p.nu = nu, p.muscle_stress = muscle_stress, p.length = ell, p.eta = viscous ? eta : 0.0;
    p.reference_sign = reference_sign;
    Region r;
    r.name = "solid";
    r.cells = sys->mesh().cells_of("solid");
    r.material = std::make_shared<laws::LinearElastic>(E, nu, rho);
    if (viscous) r.viscosity = std::make_shared<laws::KelvinVoigt>(eta);
    r.body = std::make_shared<laws::APTension>(p);
    r.body_type = "ap_tension";
    r.density = rho;
    sys->add_region(std::move(r));
    sys->finalize();  // no Dirichlet: the AP term alone holds the body
    return sys;
}

struct Matrices {
    Dense K, C, M;
};

Matrices matrices(System& sys) {
    const Vector zero = Vector::Zero(sys.num_dofs());
    SparseMatrix J0 = sys.pattern(), J1 = sys.pattern();
    Vector R;
    AssemblyRequest q;
    q.u = &zero;
    q.v = &zero;
    REQUIRE(sys.assemble(q, R, &J0).ok());
    q.c_v = 1.0;
    REQUIRE(sys.assemble(q, R, &J1).ok());
    return {Dense(J0), Dense(SparseMatrix(J1 - J0)), Dense(sys.mass())};
}

double omega_closed(double muscle_stress) {
    const double mu = E / (2 * (1 + nu));
    return std::sqrt(2 * (mu + muscle_stress) / (rho * ell * ell));
}

}  // namespace

TEST_CASE("ap_tension: the rigid modes of a free block are at omega^2 = 2(mu + sigma_m)/(rho l^2)", "[ap_tension]") {
    for (double sigma_m : {0.0, 2e3}) {
        auto sys = free_block(sigma_m, false, false);
        const Matrices m = matrices(*sys);
        Eigen::GeneralizedSelfAdjointEigenSolver<Dense> eig(m.K, m.M);
        REQUIRE(eig.info() == Eigen::Success);
        const double w = omega_closed(sigma_m);
        std::printf(
            "ap_tension, sigma_m = %g Pa: rigid modes at %.6f, %.6f, %.6f rad/s (closed form %.6f = %.4f Hz); "
            "first elastic mode %.1f rad/s\n",
            sigma_m, std::sqrt(eig.eigenvalues()[0]), std::sqrt(eig.eigenvalues()[1]), std::sqrt(eig.eigenvalues()[2]),
            w, w / (2 * std::numbers::pi), std::sqrt(eig.eigenvalues()[3]));
        for (int i = 0; i < 3; ++i) CHECK(std::sqrt(eig.eigenvalues()[i]) == Approx(w).epsilon(1e-9));
        CHECK(std::sqrt(eig.eigenvalues()[3]) > 1.5 * w);
        if (sigma_m == 0.0) {
            CHECK(w == Approx(175.08).margin(0.005));                          // spec: 175.08 rad/s
            CHECK(w / (2 * std::numbers::pi) == Approx(27.86).margin(0.005));  // 27.86 Hz
        }
    }
    CHECK(omega_closed(2e3) > omega_closed(0.0));  // prestress raises the frequency
}

TEST_CASE("ap_tension: with Kelvin–Voigt viscosity the rigid modes have zeta = eta/(2 rho l^2 omega)", "[ap_tension]") {
    auto sys = free_block(0.0, false, true);
    const Matrices m = matrices(*sys);
    const Eigen::Index n = m.K.rows();
    const Eigen::LDLT<Dense> Mf(m.M);
    Dense A = Dense::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -Mf.solve(m.K);
    A.bottomRightCorner(n, n) = -Mf.solve(m.C);
    Eigen::EigenSolver<Dense> eig(A, false);
    REQUIRE(eig.info() == Eigen::Success);
    const double w = omega_closed(0.0), zeta = eta / (2 * rho * ell * ell * w);
    int found = 0;
    for (Eigen::Index k = 0; k < eig.eigenvalues().size(); ++k) {
        const std::complex<double> l = eig.eigenvalues()[k];
        if (l.imag() > 0 && std::abs(std::abs(l) - w) < 1e-5 * w) {
            ++found;
            // a triple eigenvalue (two translations, the rotation) of a non-symmetric dense
            // eigen problem: the solver splits it by ~1e-6 relative
            CHECK(-l.real() / std::abs(l) == Approx(zeta).epsilon(1e-5));
        }
    }
    std::printf("ap_tension with eta = %g Pa s: zeta of the rigid modes %.6e (closed form %.6e), %d found\n", eta, zeta,
                zeta, found);
    CHECK(found == 3);
    CHECK(zeta == Approx(6.35e-3).margin(5e-6));  // spec: 6.35e-3
}

TEST_CASE("ap_tension: a rigid translation oscillates at the rigid-mode frequency under Newmark", "[ap_tension]") {
    auto sys = free_block(0.0, false, true);
    const double w = omega_closed(0.0), zeta = eta / (2 * rho * ell * ell * w);
    const double wd = w * std::sqrt(1 - zeta * zeta);
    DynamicState s;
    s.u.setZero(sys->num_dofs());
    s.v.setZero(sys->num_dofs());
    for (int n = 0; n < static_cast<int>(sys->mesh().nodes.size()); ++n) s.v[sys->dofs().dof(n, 1)] = 1e-6;  // m/s
    s.a = -2 * zeta * w * s.v;  // M⁻¹(−C v) for a rigid translation
    const double period = 2 * std::numbers::pi / w, dt = period / 400;
    Newmark nm(0.5, 0.25);
    SparseMatrix J = sys->pattern();
    KluSolver solver;
    NewtonSettings ns;
    // linear problem: one Newton step reaches the round-off floor of R (≈ 4e-15 N/m here)
    ns.abs_tol = 1e-13;
    ns.rel_tol = 1e-30;
    AssemblyRequest q;
    DynamicAssemble assemble = [&](const Vector& uu, const Vector& vv, const Vector& aa, double c_v, double c_a,
                                   Vector& R, SparseMatrix* Jp) {
        q.u = &uu, q.v = &vv, q.a = &aa, q.c_v = c_v, q.c_a = c_a;
        const AssemblyStatus as = sys->assemble(q, R, Jp);
        return as.ok() ? std::string() : as.where;
    };
    const int node = 0;
    std::vector<double> crossings;  // upward zero crossings of u_y, linearly interpolated (s)
    double t = 0, prev = 0;
    for (int k = 0; k < 5 * 400; ++k) {
        const NewtonRecord rec = nm.step(assemble, s, dt, J, solver, ns);
        INFO("step " << k + 1 << ": " << rec.failure << ", residuals " << rec.residuals.front() << " -> "
                     << rec.residuals.back());
        REQUIRE(rec.converged);
        t += dt;
        const double y = s.u[sys->dofs().dof(node, 1)];
        if (prev < 0 && y >= 0) crossings.push_back(t - dt * y / (y - prev));
        prev = y;
    }
    REQUIRE(crossings.size() >= 3);
    const double measured =
        2 * std::numbers::pi * double(crossings.size() - 1) / (crossings.back() - crossings.front());
    std::printf(
        "ap_tension Newmark (dt = T/400): rigid translation at %.5f rad/s, damped closed form %.5f, "
        "rel. error %.2e\n",
        measured, wd, std::abs(measured - wd) / wd);
    CHECK(measured == Approx(wd).epsilon(1e-4));  // Newmark's period error (ωΔt)²/12 ≈ 2e-5
}

TEST_CASE("ap_tension: the reference's sign is a negative stiffness (the rigid modes are unstable)", "[ap_tension]") {
    auto sys = free_block(0.0, true, false);
    const Matrices m = matrices(*sys);
    Eigen::GeneralizedSelfAdjointEigenSolver<Dense> eig(m.K, m.M);
    REQUIRE(eig.info() == Eigen::Success);
    const double w = omega_closed(0.0);
    CHECK(eig.eigenvalues()[0] == Approx(-w * w).epsilon(1e-9));
}

TEST_CASE("ap_tension: bad parameters are refused", "[ap_tension]") {
    laws::APTensionParameters p;
    p.E = E, p.nu = nu, p.length = 0.0;  // the reference's default ℓ = 0
    CHECK_THROWS(laws::APTension(p));
    p.length = ell;
    p.muscle_stress = -1e4;  // more compression than the shear modulus
    CHECK_THROWS(laws::APTension(p));
    p.muscle_stress = 0;
    BodyCoefficients c;
    CHECK(laws::APTension(p).coefficients(0.0, c) == Status::inadmissible);
}
