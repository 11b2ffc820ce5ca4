// Tests of the incompressible-swelling penalty law (models spec §1.4): the closed forms of the
// free swelling of a whole FE body in plane strain and 3D (static solve with symmetry planes
// only), the shear response, the incompressible limit k_s → ∞ and the refusal of bad input.
// The tangent against differences is `vfsim conform`'s (tests/conformance).
#include <catch2/catch.hpp>
#include <cmath>

#include <vfsim/error.hpp>

#include "../../tests/support/structured_mesh.hpp"
#include "../../tests/support/tet_mesh.hpp"
#include "drivers/static_solve.hpp"
#include "fem/system.hpp"
#include "incompressible_swelling.hpp"

using namespace vfsim;
using laws::IncompressibleSwelling;
using laws::IncompressibleSwellingParameters;

namespace {

/// Spec §1.4 test 1 in SI: E = 1e5 dyn/cm² = 1e4 Pa, k_s = 1e8 dyn/cm² = 1e7 Pa, v = 1.1.
IncompressibleSwellingParameters spec_case() {
    IncompressibleSwellingParameters p;
    p.E = 1e4, p.k_swelling = 1e7, p.v = 1.1, p.rho = 1000;
    return p;
}

/// Green strain E_xx of the converged free swelling, the same in every cell (checked).
double solve_free_swelling(System& sys, int dim) {
    Vector u;
    SparseMatrix J = sys.pattern();
    KluSolver solver;
    NewtonSettings ns;
    ns.abs_tol = 1e-13;
    REQUIRE(solve_static(sys, u, 4, J, solver, ns).converged);
    double e_first = NAN;
    for (int c = 0; c < sys.mesh().num_cells(); ++c) {
        const Mat3 F = sys.deformation_gradient(c, u);
        const Mat3 E = 0.5 * (F.transpose() * F - Mat3::Identity());
        if (c == 0) e_first = E(0, 0);
        for (int i = 0; i < dim; ++i) {
            CHECK(E(i, i) == Approx(e_first).epsilon(1e-10));
            for (int j = 0; j < i; ++j) CHECK(std::abs(E(i, j)) < 1e-10);
        }
    }
    return e_first;
}

}  // namespace

TEST_CASE("incompressible_swelling: free plane-strain swelling of an FE block gives the closed form", "[material]") {
    // Symmetry planes only (x = 0 and y = 0 on rollers), jittered mesh: the state must still be uniform.
    auto sys = std::make_unique<System>(testing::structured_rectangle(2e-3, 1e-3, 8, 4, 0.0, 0.25));
    const auto law = std::make_shared<IncompressibleSwelling>(spec_case());
    Region r;
    r.name = "solid";
    r.cells = sys->mesh().cells_of("solid");
    r.material = law;
    r.density = 1000;
    sys->add_region(std::move(r));
    sys->constrain(sys->mesh().nodes_of("left", 1), {true, false, false});
    sys->constrain(sys->mesh().nodes_of("bottom", 1), {false, true, false});
    sys->finalize();
    const double e = solve_free_swelling(*sys, 2);
    const double mu = 1e4 / 3, ks = 1e7, e_closed = ks * 0.1 / (2 * (mu + ks));
    INFO("FE Green strain " << e << ", closed form " << e_closed << ", rel. error "
                            << std::abs(e - e_closed) / e_closed);
    CHECK(law->free_swelling_strain(2) == Approx(e_closed).epsilon(1e-14));
    CHECK(e == Approx(e_closed).epsilon(1e-10));
    CHECK(std::round(e * 1e6) == 49983);  // the spec's quoted e = 0.049983
}

TEST_CASE("incompressible_swelling: free 3D swelling of an FE box gives e = k_s(v−1)/(2μ+3k_s)", "[material]") {
    auto sys = std::make_unique<System>(testing::structured_box(2e-3, 1e-3, 1e-3, 4, 2, 2, 0.2));
    const auto law = std::make_shared<IncompressibleSwelling>(spec_case());
    Region r;
    r.name = "solid";
    r.cells = sys->mesh().cells_of("solid");
    r.material = law;
    r.density = 1000;
    sys->add_region(std::move(r));
    sys->constrain(sys->mesh().nodes_of("x0", 2), {true, false, false});
    sys->constrain(sys->mesh().nodes_of("y0", 2), {false, true, false});
    sys->constrain(sys->mesh().nodes_of("z0", 2), {false, false, true});
    sys->finalize();
    const double e = solve_free_swelling(*sys, 3);
    const double mu = 1e4 / 3, ks = 1e7, e_closed = ks * 0.1 / (2 * mu + 3 * ks);
    INFO("FE Green strain " << e << ", closed form " << e_closed);
    CHECK(e == Approx(e_closed).epsilon(1e-10));
}

TEST_CASE("incompressible_swelling: simple shear gives S_xy = 2(E/3)E_xy, no volumetric part", "[material]") {
    const IncompressibleSwelling law(spec_case());
    StressPoint p;
    p.eigen_load = 0.0;
    p.F(0, 1) = 1e-6;  // γ = 1e-6: E_xy = γ/2, tr E = γ²/2
    Mat3 S;
    REQUIRE(law.stress(p, S, nullptr) == Status::ok);
    CHECK(S(0, 1) == Approx(2 * (1e4 / 3) * 0.5e-6).epsilon(1e-12));
    CHECK(std::abs(S(2, 2)) < 1e7 * 1e-12 * 1.0001);  // k_s γ²/2 only
}

TEST_CASE("incompressible_swelling: the free dilatation tends to v − 1 as k_s → ∞", "[material]") {
    double previous_gap = INFINITY;
    for (double ks : {1e5, 1e6, 1e7, 1e8, 1e9}) {
        IncompressibleSwellingParameters p = spec_case();
        p.k_swelling = ks;
        const double dilatation = 2 * IncompressibleSwelling(p).free_swelling_strain(2);  // plane strain: tr E = 2e
        const double dv = p.v - 1;  // 0.10000000000000009 in binary
        const double gap = std::abs(dilatation - dv);
        // closed form of the gap: (v−1)μ/(μ+k_s), so it falls like 1/k_s; the subtraction of
        // two numbers of size 0.1 leaves ~1e-17 of absolute round-off, ≤ 1e-10 of the gap
        CHECK(gap == Approx(dv * (1e4 / 3) / (1e4 / 3 + ks)).epsilon(1e-9));
        CHECK(gap < previous_gap / 5);
        previous_gap = gap;
    }
}

TEST_CASE("incompressible_swelling: bad parameters are refused, bad states are inadmissible", "[material]") {
    IncompressibleSwellingParameters p = spec_case();
    p.k_swelling = -1;
    CHECK_THROWS_AS(IncompressibleSwelling(p), Error);
    p = spec_case();
    p.E = 0;
    CHECK_THROWS_AS(IncompressibleSwelling(p), Error);
    const IncompressibleSwelling law(spec_case());
    StressPoint s;
    s.F(1, 1) = -1;
    Mat3 S;
    CHECK(law.stress(s, S, nullptr) == Status::inadmissible);
}
