// Plugin entry point of bernoulli_fixed_separation: declares the parameters once and registers
// the flow.
#include <vfsim/plugin.hpp>

#include "bernoulli_fixed_separation.hpp"

namespace {

vfsim::ParamList bernoulli_fixed_separation_params() {
    vfsim::ParamList p;
    p.real("p_sub", "Pa", "subglottal pressure p_sub").non_negative();
    p.real("p_sup", "Pa", "supraglottal pressure p_sup, also the pressure at and after separation").fallback(0.0);
    p.real("rho_air", "kg/m^3", "air density ρ").fallback(1.2).positive();
    p.string("separation_point",
             "named mesh point (physical point group) on the flow surface where the flow separates, or at the "
             "narrowest section upstream of it if narrower")
        .fallback(std::string("separation-sup"));
    vfsim::laws::declare_p_sup_source(p);
    vfsim::laws::declare_p_sup_impedance_source(p);
    vfsim::laws::declare_channel_params(p);
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Coupling>(
        "bernoulli_fixed_separation",
        "quasi-steady Bernoulli flow separating at a fixed named mesh point or at the minimum upstream of it, q = "
        "sqrt(2Δp/ρ)·A_eff",
        bernoulli_fixed_separation_params(),
        [](const vfsim::ParamValues& v) {
            vfsim::laws::BernoulliFixedSeparationParameters p;
            p.p_sub = v.real("p_sub");
            p.p_sup = v.real("p_sup");
            p.rho_air = v.real("rho_air");
            p.separation_point = v.string("separation_point");
            p.p_sup_from = v.string("p_sup_from");
            p.p_sup_impedance_from = v.string("p_sup_impedance_from");
            p.channel = vfsim::laws::read_channel_params(v);
            return std::make_unique<vfsim::laws::BernoulliFixedSeparation>(p);
        },
        // the M5 deck's flow, separating at the superior edge of the medial surface
        {{"p_sub", 300.0}, {"p_sup", 0.0}, {"rho_air", 1.2}, {"separation_point", std::string("separation-sup")}});
}

}  // namespace

VFSIM_PLUGIN("bernoulli_fixed_separation", "1.0.0", register_all)
