// The flow-loaded static equilibrium (tools/analysis/coupled_static) on the default M5 deck:
// Newton and Picard reach the same state, the pressures of the equilibrium are the flow
// plugin's for that shape, Newton converges quadratically, and p_sub = 0 gives the solid's
// static state; the flow plugin's derivative ∂p/∂x (ABI 2.1) gives the coupled Jacobian that
// differences of the plugin give, and a flow library of ABI 2.0 (without it) loads and is
// differenced to the same equilibrium.
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <sstream>

#include "analysis/coupled_static.hpp"
#include "analysis/static_state.hpp"
#include "plugins/loader.hpp"

using namespace vfsim;
using namespace vfsim::analysis;

namespace {

struct Loaded {
    PluginManager pm;
    std::optional<Deck> deck;
    std::optional<Model> model;
    StaticState st;
};

std::unique_ptr<Loaded> load(const std::vector<std::string>& overrides = {}, const char* extra_library = nullptr) {
    auto l = std::make_unique<Loaded>();
    l->pm.load_folder(VFSIM_PLUGIN_DIR);
    if (extra_library) l->pm.load_library(extra_library);
    l->deck.emplace(Deck::load(std::string(VFSIM_SOURCE_DIR) + "/inputs/decks/m5_swelling.toml", overrides));
    load_deck_plugins(l->pm, *l->deck);
    l->model.emplace(build_model(l->pm.registry(), *l->deck));
    l->st = solve_static_state(*l->model);
    REQUIRE(l->st.converged);
    prepare_couplings(*l->model, l->st.u);
    return l;
}

std::vector<std::vector<double>> pressures(const System& sys) {
    std::vector<std::vector<double>> p;
    for (const PressureTerm& t : sys.pressures()) p.push_back(t.nodal_pressure);
    return p;
}

}  // namespace

TEST_CASE("coupled static equilibrium: Newton and Picard agree, the pressures are the flow's", "[coupled]") {
    auto l = load();
    Model& m = *l->model;
    CoupledSettings s;
    const CoupledResult newton = solve_coupled_static(m, l->st.u, s);
    INFO(newton.failure);
    REQUIRE(newton.converged);
    // The equilibrium's pressures are exactly what the flow plugin gives for that shape.
    const auto p_eq = pressures(*m.system);
    std::string why;
    REQUIRE(apply_flow_pressures(m, newton.u, why));
    CHECK(pressures(*m.system) == p_eq);
    double p_max = 0;
    for (const auto& v : p_eq)
        for (double x : v) p_max = std::max(p_max, std::abs(x));
    CHECK(p_max > 10.0);  // Pa: the flow does load the fold (p_sub = 300 Pa)
    Vector R;
    REQUIRE(static_residual(*m.system, newton.u, R, nullptr, why));
    CHECK(R.norm() <= s.abs_tol);

    s.method = CoupledMethod::picard;
    const CoupledResult picard = solve_coupled_static(m, l->st.u, s);
    INFO(picard.failure);
    REQUIRE(picard.converged);
    const double flow_part = (newton.u - l->st.u).norm();
    CHECK(flow_part > 1e-3 * l->st.u.norm());  // the flow moves the fold measurably
    const double diff = (newton.u - picard.u).norm();
    WARN("Newton " << newton.residuals.size() - 1 << " iterations, Picard " << picard.residuals.size() - 1 << " ("
                   << picard.solid_newton_iterations
                   << " solid Newton iterations); |u_N - u_P| / |u_N - u_s| = " << diff / flow_part);
    CHECK(diff <= 1e-8 * flow_part);
}

TEST_CASE("coupled static equilibrium: Newton converges quadratically", "[coupled]") {
    // p_sub = 100 Pa: the coupling block's pattern changes between iterates there; a linear
    // solver that kept the previous pattern's analysis made this a 33-iteration linear crawl.
    const char* p_sub = GENERATE("flow.p_sub=300", "flow.p_sub=100");
    INFO(p_sub);
    auto l = load({p_sub});
    const CoupledResult r = solve_coupled_static(*l->model, l->st.u, CoupledSettings{});
    REQUIRE(r.converged);
    const auto& e = r.residuals;
    std::ostringstream history;
    for (double x : e) history << x / e[0] << " ";
    INFO("relative residuals: " << history.str());
    WARN("Newton relative residuals: " << history.str());
    REQUIRE(e.size() >= 3);
    // e_{k+1} ≤ C e_k² (relative to e_0) on every step taken in the asymptotic range, above the
    // round-off floor; a linearly converging (e.g. block Gauss–Seidel) iteration fails this.
    int quadratic_steps = 0;
    for (size_t k = 0; k + 1 < e.size(); ++k) {
        const double ek = e[k] / e[0], ek1 = e[k + 1] / e[0];
        if (ek > 1e-2 || ek1 < 1e-12) continue;
        CHECK(ek1 <= 10.0 * ek * ek);
        ++quadratic_steps;
    }
    CHECK(quadratic_steps >= 1);
    CHECK(e.size() <= 9);  // at most 8 Newton iterations from the swollen state
}

TEST_CASE("coupled static equilibrium at p_sub = 0 is the solid's static state", "[coupled]") {
    auto l = load({"flow.p_sub=0"});
    const CoupledResult r = solve_coupled_static(*l->model, l->st.u, CoupledSettings{});
    INFO(r.failure);
    REQUIRE(r.converged);
    CHECK((r.u - l->st.u).norm() <= 1e-12 * l->st.u.norm());
}

namespace {

/// max |A_ij| over the stored entries of a sparse matrix.
double max_abs(const SparseMatrix& A) {
    double m = 0;
    for (int k = 0; k < A.outerSize(); ++k)
        for (SparseMatrix::InnerIterator it(A, k); it; ++it) m = std::max(m, std::abs(it.value()));
    return m;
}

}  // namespace

TEST_CASE("coupled Jacobian: the plugin's flow derivative equals differences of the plugin", "[coupled]") {
    auto l = load();
    Model& m = *l->model;
    REQUIRE(uses_plugin_flow_derivative(m));  // bernoulli_separation has vfsim::PressureDerivative
    const CoupledResult eq = solve_coupled_static(m, l->st.u, CoupledSettings{});
    REQUIRE(eq.converged);
    std::string why;
    SparseMatrix J_plugin, J_fd, K = m.system->pattern();
    REQUIRE(coupled_jacobian(m, eq.u, J_plugin, why, 1e-9, FlowDerivative::automatic));
    REQUIRE(coupled_jacobian(m, eq.u, J_fd, why, 1e-9, FlowDerivative::finite_differences));
    Vector R;
    REQUIRE(static_residual(*m.system, eq.u, R, &K, why));  // the solid part alone (p frozen)
    const double block = max_abs(SparseMatrix(J_fd - K));   // the coupling block's scale (N/m²)
    const double diff = max_abs(SparseMatrix(J_plugin - J_fd));
    WARN("coupling block max |dF/du| = " << block << " N/m^2; plugin vs forward differences: " << diff / block);
    CHECK(block > 1e-3 * max_abs(K));  // the flow derivative is not negligible
    // Forward differences with h = 1e-9 m against widths ~1e-4 m: an O(h/A) ~ 1e-5 error.
    CHECK(diff <= 1e-4 * block);
}

TEST_CASE("a flow library of ABI 2.0 (no pressure derivative) loads and is differenced", "[coupled]") {
    auto old = load({"flow.type=abi20_bernoulli_separation"}, VFSIM_ABI20_FLOW);
    bool found = false;
    for (const auto& lib : old->pm.loaded()) found = found || lib.path.find("abi20") != std::string::npos;
    CHECK(found);
    Model& m = *old->model;
    REQUIRE(m.couplings.blocks().size() == 1);
    CHECK_FALSE(m.couplings.has_pressure_derivative(0));
    CHECK_FALSE(uses_plugin_flow_derivative(m));
    const CoupledResult r_old = solve_coupled_static(m, old->st.u, CoupledSettings{});
    INFO(r_old.failure);
    REQUIRE(r_old.converged);
    auto now = load();
    const CoupledResult r_new = solve_coupled_static(*now->model, now->st.u, CoupledSettings{});
    REQUIRE(r_new.converged);
    const double flow_part = (r_new.u - now->st.u).norm();
    CHECK((r_old.u - r_new.u).norm() <= 1e-9 * flow_part);
}
