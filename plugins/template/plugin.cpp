// Plugin entry point of the template: declare the parameters once, register the type with
// example values, export the ABI entry point. Replace "template_neohookean" by your type name.
#include <vfsim/plugin.hpp>

#include "neo_hookean.hpp"

namespace {

vfsim::ParamList neo_hookean_params() {
    vfsim::ParamList p;
    p.real("E", "Pa", "Young's modulus E").positive();
    p.real("nu", "1", "Poisson ratio ν").fallback(0.45).range(-1.0, 0.5, /*hi_open=*/true, /*lo_open=*/true);
    p.real("rho", "kg/m^3", "mass density ρ").fallback(1000.0).positive();
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Material>(
        "template_neohookean", "compressible neo-Hookean, S = μ(I − C⁻¹) + λ ln J C⁻¹ (plugin template)",
        neo_hookean_params(),
        [](const vfsim::ParamValues& v) {
            return std::make_unique<vfsim_template::NeoHookean>(v.real("E"), v.real("nu"), v.real("rho"));
        },
        // example values: `vfsim conform` instantiates the type with them (and the defaults)
        {{"E", 10e3}, {"nu", 0.45}, {"rho", 1000.0}});
}

}  // namespace

VFSIM_PLUGIN("template_neohookean", "1.0.0", register_all)
