// [newton] convergence = "reference" (drivers/newmark, physics-spec §5.3): the threshold is the
// reference code's ‖R_u‖ ≤ max(1e-8, 1e-10 ‖r₀‖) in CGS with r₀'s Newmark rate rows, converted
// to SI; and a Newmark step with it stops as soon as the residual is below that threshold.
#include <catch2/catch.hpp>

#include <cmath>

#include "drivers/newmark.hpp"

using namespace vfsim;

namespace {

/// ‖r₀‖ in CGS built the way the reference code does: the rate rows u̇ⁿ − u̇_N(uⁿ) and
/// üⁿ − ü_N(uⁿ), with u̇_N, ü_N the Newmark updates (newmark.hpp) evaluated at u = uⁿ.
double reference_r0_cgs(const Vector& v, const Vector& a, double dt, double g, double b) {
    const Vector v_newmark = -(g / b - 1) * v - dt * (g / (2 * b) - 1) * a;
    const Vector a_newmark = (1 / (b * dt * dt)) * (-dt * v) - (1 / (2 * b) - 1) * a;
    const Vector rows_v = 100.0 * (v - v_newmark), rows_a = 100.0 * (a - a_newmark);  // m → cm
    return std::sqrt(rows_v.squaredNorm() + rows_a.squaredNorm());
}

}  // namespace

TEST_CASE("the reference threshold is the reference code's test in SI", "[newmark][convergence]") {
    Vector v(4), a(4);
    v << 0.3, -0.1, 0.0, 0.05;   // m/s
    a << 40.0, 12.0, -7.0, 0.0;  // m/s²
    const double dt = 5e-5;
    SECTION("average acceleration: the rows are 2u̇ and 2ü + 4u̇/Δt") {
        const Vector rv = 2 * v, ra = 2 * a + (4 / dt) * v;
        const double r0_cgs = 100 * std::sqrt(rv.squaredNorm() + ra.squaredNorm());
        const double expected = 1e-3 * std::max(1e-8, 1e-10 * r0_cgs);  // dyn/cm → N/m
        CHECK(reference_threshold(v, a, dt, 0.5, 0.25, 1e-11, 1e-10, 1e-3) == Approx(expected).epsilon(1e-14));
        CHECK(expected > 1e-9);  // far above abs_tol: the relative part decides
    }
    SECTION("other γ, β: the rows of the Newmark updates at u = uⁿ") {
        for (auto [g, b] : {std::pair{0.6, 0.3025}, std::pair{0.5, 0.3}, std::pair{0.7, 0.4}}) {
            const double expected = 1e-5 * std::max(1e-8, 1e-10 * reference_r0_cgs(v, a, dt, g, b));  // 3D: N per dyn
            CHECK(reference_threshold(v, a, dt, g, b, 1e-13, 1e-10, 1e-5) == Approx(expected).epsilon(1e-13));
        }
    }
    SECTION("at rest the absolute tolerance is the threshold") {
        CHECK(reference_threshold(Vector::Zero(4), Vector::Zero(4), dt, 0.5, 0.25, 1e-11, 1e-10, 1e-3) == 1e-11);
    }
}

TEST_CASE("a Newmark step with the reference test stops below its threshold, earlier", "[newmark][convergence]") {
    // One stiffening spring per unknown: R = m ü + k u + c u³ − f, two unknowns, exact Jacobian.
    const double m = 2e-3, k = 40.0, c = 4e8, f = 0.05, dt = 5e-5;
    DynamicAssemble assemble = [&](const Vector& u, const Vector&, const Vector& acc, double, double c_a, Vector& R,
                                   SparseMatrix* J) {
        R = m * acc + k * u + c * u.array().cube().matrix() - Vector::Constant(u.size(), f);
        if (J) {
            J->resize(u.size(), u.size());
            J->setIdentity();
            for (int i = 0; i < u.size(); ++i) J->coeffRef(i, i) = m * c_a + k + 3 * c * u[i] * u[i];
            J->makeCompressed();
        }
        return std::string();
    };
    auto run = [&](bool reference, double& threshold) {
        DynamicState s;
        s.u = Vector::Constant(2, 1e-4), s.v = Vector::Constant(2, 0.4), s.a = Vector::Constant(2, -30.0);
        Newmark nm(0.5, 0.25);
        if (reference) nm.use_reference_convergence(1e-3);
        NewtonSettings ns;  // abs 1e-11, rel 1e-10, exact Jacobian
        threshold = reference_threshold(s.v, s.a, dt, 0.5, 0.25, ns.abs_tol, ns.rel_tol, 1e-3);
        SparseMatrix J;
        KluSolver solver;
        return nm.step(assemble, s, dt, J, solver, ns);
    };
    double threshold = 0;
    const NewtonRecord tight = run(false, threshold);
    const NewtonRecord loose = run(true, threshold);
    REQUIRE(tight.converged);
    REQUIRE(loose.converged);
    CHECK(loose.residuals.back() <= threshold);
    // The step before the last was above the threshold: it stopped at the first iterate below.
    REQUIRE(loose.residuals.size() >= 2);
    CHECK(loose.residuals[loose.residuals.size() - 2] > threshold);
    CHECK(tight.residuals.back() <= std::max(1e-11, 1e-10 * tight.residuals.front()));
    CHECK(loose.iterations < tight.iterations);
}
