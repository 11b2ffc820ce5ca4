// Plugin entry point of swelling_neohookean: declares the parameters once and registers the law.
// The keys are those of swelling_svk, so a deck swaps the two laws by changing `type` only.
#include <vfsim/plugin.hpp>

#include "swelling_neohookean.hpp"

namespace {

vfsim::ParamList swelling_neohookean_params() {
    vfsim::ParamList p;
    p.real("E", "Pa", "Young's modulus E of the unswollen tissue").positive();
    p.real("nu", "1", "Poisson ratio ν").fallback(0.4).range(-1.0, 0.5, /*hi_open=*/true, /*lo_open=*/true);
    p.real("rho", "kg/m^3", "nominal density ρ0 of the unswollen tissue").fallback(1000.0).positive();
    p.real("rho_v", "kg/m^3", "density ρ_v of the swelling fluid; ρ = ρ0 + (v − 1)ρ_v").fallback(1000.0).non_negative();
    p.real("v", "1", "swelling ratio v = V/V0").fallback(1.0).positive();
    p.real("m_slope", "1", "swelling-induced stiffness slope m̄′ in c_v").fallback(0.0);
    p.string("stiffness_law", "stiffness factor: linear c_v = (m̄′(v−1)+1)·v^(1/3), power c_v = v^(m̄′)·v^(1/3)")
        .fallback(std::string("linear"))
        .one_of({"linear", "power"});
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Material>(
        "swelling_neohookean",
        "swelling compressible neo-Hookean, S = c_v[μ(I − C_e⁻¹) + λ ln J_e C_e⁻¹], C_e = v^(−2/3)C",
        swelling_neohookean_params(),
        [](const vfsim::ParamValues& v) {
            vfsim::laws::SwellingNeoHookeanParameters p;
            p.E = v.real("E");
            p.nu = v.real("nu");
            p.rho = v.real("rho");
            p.rho_v = v.real("rho_v");
            p.v = v.real("v");
            p.m_slope = v.real("m_slope");
            p.stiffness_law = vfsim::laws::parse_stiffness_law(v.string("stiffness_law"));
            return std::make_unique<vfsim::laws::SwellingNeoHookean>(p);
        },
        // the cover of the M5 deck (inputs/decks/m5_swelling.toml)
        {{"E", 2.5e3}, {"nu", 0.4}, {"rho", 1000.0}, {"rho_v", 1000.0}, {"v", 1.3}, {"m_slope", -0.8}});
}

}  // namespace

VFSIM_PLUGIN("swelling_neohookean", "1.0.0", register_all)
