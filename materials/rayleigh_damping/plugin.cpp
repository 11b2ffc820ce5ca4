// Plugin entry point of rayleigh_damping: the two halves of C = αM + βK_lin, a viscosity
// (β K_lin) and a body law (α M), declared once and registered.
#include <vfsim/plugin.hpp>

#include "rayleigh_damping.hpp"

namespace {

vfsim::ParamList stiffness_params() {
    vfsim::ParamList p;
    p.real("beta", "s", "stiffness-proportional Rayleigh coefficient β in C = αM + βK_lin").non_negative();
    p.real("E", "Pa", "Young's modulus E of K_lin (the region material's, for modal damping)").positive();
    p.real("nu", "1", "Poisson ratio ν of K_lin").range(-1.0, 0.5, /*hi_open=*/true, /*lo_open=*/true);
    return p;
}

vfsim::ParamList mass_params() {
    vfsim::ParamList p;
    p.real("alpha", "1/s", "mass-proportional Rayleigh coefficient α in C = αM + βK_lin").non_negative();
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Viscosity>(
        "rayleigh_stiffness", "Rayleigh damping, stiffness part: σ_v = β(λ tr(ε̇) I + 2μ ε̇), i.e. β K_lin u̇",
        stiffness_params(),
        [](const vfsim::ParamValues& v) {
            return std::make_unique<vfsim::laws::RayleighStiffness>(v.real("beta"), v.real("E"), v.real("nu"));
        },
        // the reference's 2021 defaults in SI: β = 1e-3 s, E = 10 kPa, ν = 0.49
        {{"beta", 1e-3}, {"E", 10e3}, {"nu", 0.49}});
    r.add<vfsim::BodyLaw>(
        "rayleigh_mass", "Rayleigh damping, mass part: body force −αρ u̇, i.e. α M u̇", mass_params(),
        [](const vfsim::ParamValues& v) { return std::make_unique<vfsim::laws::RayleighMass>(v.real("alpha")); },
        {{"alpha", 10.0}});  // the reference's 2021 default α = 10 1/s
}

}  // namespace

VFSIM_PLUGIN("rayleigh_damping", "1.0.0", register_all)
