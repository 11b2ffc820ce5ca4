// The stability eigensolver (tools/analysis/stability_solver) against closed forms: an
// undamped solid gives ω = ±i ω_k with ω_k² the modal eigenvalues, and a stiffness-proportional
// damping C = βK gives ω = −βω_k²/2 ± i ω_k √(1 − (βω_k/2)²) (models spec §4.5 test 2).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include "../../materials/linear_elastic/linear_elastic.hpp"
#include "../support/structured_mesh.hpp"
#include "analysis/linearised_solid.hpp"
#include "analysis/modal_solver.hpp"
#include "analysis/stability_solver.hpp"

using namespace vfsim;
using namespace vfsim::analysis;

namespace {

struct Cantilever {
    std::unique_ptr<System> sys;
    ReducedSolid s;
    ModalResult modes;
};

Cantilever cantilever() {
    Cantilever c;
    c.sys = std::make_unique<System>(testing::structured_rectangle(1.0, 0.1, 40, 4, 0.0, 0.1));
    Region r;
    r.name = "solid";
    r.cells = c.sys->mesh().cells_of("solid");
    r.material = std::make_shared<laws::LinearElastic>(1e4, 0.3, 1000.0);
    r.density = 1000.0;
    c.sys->add_region(std::move(r));
    c.sys->constrain(c.sys->mesh().nodes_of("left", 1), {true, true, false});
    c.sys->finalize();
    c.s = linearise_solid(*c.sys, Vector::Zero(c.sys->num_dofs()));
    ModalSettings ms;
    ms.modes = 6;
    c.modes = solve_modes(c.s, ms);
    REQUIRE(c.modes.converged);
    return c;
}

/// The computed ω of positive imaginary part, by increasing imaginary part.
std::vector<std::complex<double>> upper(const StabilityResult& r) {
    std::vector<std::complex<double>> w;
    for (auto x : r.omega)
        if (x.imag() > 0) w.push_back(x);
    std::sort(w.begin(), w.end(), [](auto a, auto b) { return a.imag() < b.imag(); });
    return w;
}

}  // namespace

TEST_CASE("stability of an undamped solid: ω = ±i ω_k of the modal analysis", "[onset]") {
    Cantilever c = cantilever();
    CoupledLinearisation L{c.s.K, SparseMatrix(c.s.K.rows(), c.s.K.cols()), c.s.M, c.s.free_dofs};
    StabilitySettings st;
    st.eigenvalues = 8;
    const StabilityResult r = solve_stability(L, st);
    REQUIRE(r.converged);
    const auto w = upper(r);
    REQUIRE(w.size() >= 4);
    for (int k = 0; k < 4; ++k) {
        const double wk = std::sqrt(c.modes.eigenvalues[k]);
        CHECK(w[k].imag() == Approx(wk).epsilon(1e-9));
        CHECK(std::abs(w[k].real()) < 1e-8 * wk);
    }
    CHECK(std::abs(r.growth_rate) < 1e-8 * std::sqrt(c.modes.eigenvalues[0]));
}

TEST_CASE("stability with stiffness-proportional damping: the closed-form decay and frequency", "[onset]") {
    Cantilever c = cantilever();
    const double beta = 2e-3;  // s: damping ratio βω/2, about 1 % on mode 1 and 30 % on mode 4
    CoupledLinearisation L{c.s.K, SparseMatrix(beta * c.s.K), c.s.M, c.s.free_dofs};
    StabilitySettings st;
    st.eigenvalues = 8;
    const StabilityResult r = solve_stability(L, st);
    REQUIRE(r.converged);
    const auto w = upper(r);
    REQUIRE(w.size() >= 3);
    for (int k = 0; k < 3; ++k) {
        const double wk = std::sqrt(c.modes.eigenvalues[k]), zeta = beta * wk / 2;
        INFO("mode " << k + 1 << ": ω = " << w[k] << ", ω_k = " << wk);
        CHECK(w[k].real() == Approx(-zeta * wk).epsilon(1e-8));
        CHECK(w[k].imag() == Approx(wk * std::sqrt(1 - zeta * zeta)).epsilon(1e-8));
    }
    // The least stable mode is the lightest damped: mode 1.
    const double w1 = std::sqrt(c.modes.eigenvalues[0]);
    CHECK(r.growth_rate == Approx(-beta * w1 * w1 / 2).epsilon(1e-8));
    CHECK(r.frequency_hz == Approx(w1 * std::sqrt(1 - beta * beta * w1 * w1 / 4) / (2 * M_PI)).epsilon(1e-8));
}
