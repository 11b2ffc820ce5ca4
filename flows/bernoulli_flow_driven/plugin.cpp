// Plugin entry point of bernoulli_flow_driven: declares the parameters once and registers the flow.
#include <vfsim/plugin.hpp>

#include "bernoulli_flow_driven.hpp"

namespace {

vfsim::ParamList bernoulli_flow_driven_params() {
    vfsim::ParamList p;
    p.real("q_sub", "m^2/s", "prescribed glottal flow rate q per unit depth (the M5 deck's mean is about 5e-3)")
        .non_negative();
    p.real("p_sup", "Pa", "supraglottal pressure p_sup, also the pressure at and after separation").fallback(0.0);
    p.real("r_sep", "1", "separation area ratio: the flow separates where A ≈ r_sep·A_min").fallback(1.2).at_least(1.0);
    p.real("rho_air", "kg/m^3", "air density ρ").fallback(1.2).positive();
    vfsim::laws::declare_p_sup_source(p);
    vfsim::laws::declare_channel_params(p);
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Coupling>(
        "bernoulli_flow_driven",
        "quasi-steady Bernoulli flow at a prescribed flow rate q_sub, separation at A = r_sep·A_min; p_sub a signal",
        bernoulli_flow_driven_params(),
        [](const vfsim::ParamValues& v) {
            vfsim::laws::BernoulliFlowDrivenParameters p;
            p.q_sub = v.real("q_sub");
            p.p_sup = v.real("p_sup");
            p.r_sep = v.real("r_sep");
            p.rho_air = v.real("rho_air");
            p.p_sup_from = v.string("p_sup_from");
            p.channel = vfsim::laws::read_channel_params(v);
            return std::make_unique<vfsim::laws::BernoulliFlowDriven>(p);
        },
        // q of a 0.2 mm jet at 300 Pa (22.4 m/s · 2.4e-4 m); p_sup ≠ 0 gives the conformance
        // suite a pressure scale for its p = p_sup check
        {{"q_sub", 5.4e-3}, {"p_sup", 50.0}, {"r_sep", 1.2}, {"rho_air", 1.2}});
}

}  // namespace

VFSIM_PLUGIN("bernoulli_flow_driven", "1.0.0", register_all)
