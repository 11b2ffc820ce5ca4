// Plugin entry point of swelling_svk: declares the parameters once and registers the law.
#include <vfsim/plugin.hpp>

#include "swelling_svk.hpp"

namespace {

vfsim::ParamList swelling_svk_params() {
    vfsim::ParamList p;
    p.real("E", "Pa", "Young's modulus E of the unswollen tissue").positive();
    p.real("nu", "1", "Poisson ratio ν (paper 0.4; the tagged reference code hard-wires 0.45)")
        .fallback(0.4)
        .range(-1.0, 0.5, /*hi_open=*/true, /*lo_open=*/true);
    p.real("rho", "kg/m^3", "nominal density ρ0 of the unswollen tissue").fallback(1000.0).positive();
    p.real("rho_v", "kg/m^3", "density ρ_v of the swelling fluid; ρ = ρ0 + (v − 1)ρ_v").fallback(1000.0).non_negative();
    p.real("v", "1", "swelling ratio v = V/V0").fallback(1.0).positive();
    p.real("m_slope", "1", "swelling-induced stiffness slope m̄′ in c_v").fallback(0.0);
    p.string("stiffness_law", "stiffness factor: linear c_v = (m̄′(v−1)+1)·v^(1/3), power c_v = v^(m̄′)·v^(1/3)")
        .fallback(std::string("linear"))
        .one_of({"linear", "power"});
    return p;
}

/// The power law as the 3D study runs it (physics-spec-3d-growth.md A5): c_v = v^(m̄′)·v^(1/3)
/// and ν = 0.45 by default, the value the reference code hard-wires in this form whatever the
/// deck says; `nu` = 0.4 is the physical choice the study scripts write (and the 2D paper uses).
vfsim::ParamList swelling_svk_power_params() {
    vfsim::ParamList p;
    p.real("E", "Pa", "Young's modulus E of the unswollen tissue").positive();
    p.real("nu", "1",
           "Poisson ratio ν; default 0.45, hard-wired in the reference's power law (its scripts write 0.4, which "
           "that law ignores; set 0.4 for the physical choice)")
        .fallback(0.45)
        .range(-1.0, 0.5, /*hi_open=*/true, /*lo_open=*/true);
    p.real("rho", "kg/m^3", "nominal density ρ0 of the unswollen tissue").fallback(1000.0).positive();
    p.real("rho_v", "kg/m^3", "density ρ_v of the swelling fluid; ρ = ρ0 + (v − 1)ρ_v").fallback(1000.0).non_negative();
    p.real("v", "1", "swelling ratio v = V/V0").fallback(1.0).positive();
    p.real("m_slope", "1", "swelling-induced stiffness slope m̄′ in c_v = v^(m̄′)·v^(1/3)").fallback(0.0);
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Material>(
        "swelling_svk_power",
        "swelling SVK with the power stiffness law c_v = v^(m̄′)·v^(1/3) and ν = 0.45 by default (the 3D study's law)",
        swelling_svk_power_params(),
        [](const vfsim::ParamValues& v) {
            vfsim::laws::SwellingSVKParameters p;
            p.E = v.real("E");
            p.nu = v.real("nu");
            p.rho = v.real("rho");
            p.rho_v = v.real("rho_v");
            p.v = v.real("v");
            p.m_slope = v.real("m_slope");
            p.stiffness_law = vfsim::laws::StiffnessLaw::power;
            return std::make_unique<vfsim::laws::SwellingSVK>(p);
        },
        // the cover of the coarse 3D deck (inputs/decks/m5_3d_swelling.toml)
        {{"E", 2.5e3}, {"nu", 0.45}, {"rho", 1000.0}, {"rho_v", 1000.0}, {"v", 1.3}, {"m_slope", -0.8}});
    r.add<vfsim::Material>(
        "swelling_svk", "swelling Saint Venant–Kirchhoff, S = c_v[λ tr(Ē) I + 2μĒ], Ē = v^(−2/3)E + ½(v^(−2/3)−1)I",
        swelling_svk_params(),
        [](const vfsim::ParamValues& v) {
            vfsim::laws::SwellingSVKParameters p;
            p.E = v.real("E");
            p.nu = v.real("nu");
            p.rho = v.real("rho");
            p.rho_v = v.real("rho_v");
            p.v = v.real("v");
            p.m_slope = v.real("m_slope");
            p.stiffness_law = vfsim::laws::parse_stiffness_law(v.string("stiffness_law"));
            return std::make_unique<vfsim::laws::SwellingSVK>(p);
        },
        // the cover of the M5 deck (inputs/decks/m5_swelling.toml)
        {{"E", 2.5e3}, {"nu", 0.4}, {"rho", 1000.0}, {"rho_v", 1000.0}, {"v", 1.3}, {"m_slope", -0.8}});
}

}  // namespace

VFSIM_PLUGIN("swelling_svk", "1.0.0", register_all)
