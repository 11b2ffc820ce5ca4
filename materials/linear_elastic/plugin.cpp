// Plugin entry point of linear_elastic: declares the parameters once and registers the law.
#include <vfsim/plugin.hpp>

#include "linear_elastic.hpp"

namespace {

vfsim::ParamList linear_elastic_params() {
    vfsim::ParamList p;
    p.real("E", "Pa", "Young's modulus E").positive();
    p.real("nu", "1", "Poisson ratio ν").range(-1.0, 0.5, /*hi_open=*/true, /*lo_open=*/true);
    p.real("rho", "kg/m^3", "mass density ρ").fallback(1000.0).positive();
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Material>(
        "linear_elastic", "isotropic linear elasticity, S = λ tr(E) I + 2μE (small strain)", linear_elastic_params(),
        [](const vfsim::ParamValues& v) {
            return std::make_unique<vfsim::laws::LinearElastic>(v.real("E"), v.real("nu"), v.real("rho"));
        },
        // the steel-like beam of inputs/decks/cantilever.toml
        {{"E", 200e9}, {"nu", 0.3}, {"rho", 7800.0}});
}

}  // namespace

VFSIM_PLUGIN("linear_elastic", "1.0.0", register_all)
