// Plugin entry point of bernoulli_separation: declares the parameters once and registers the flow.
#include <vfsim/plugin.hpp>

#include "bernoulli_separation.hpp"

namespace {

vfsim::ParamList bernoulli_separation_params() {
    vfsim::ParamList p;
    p.real("p_sub", "Pa", "subglottal pressure p_sub").non_negative();
    p.real("p_sup", "Pa", "supraglottal pressure p_sup, also the pressure at and after separation").fallback(0.0);
    p.real("r_sep", "1", "separation area ratio: the flow separates where A ≈ r_sep·A_min").fallback(1.2).at_least(1.0);
    p.real("rho_air", "kg/m^3", "air density ρ").fallback(1.2).positive();
    vfsim::laws::declare_p_sup_source(p);
    vfsim::laws::declare_p_sup_impedance_source(p);
    vfsim::laws::declare_channel_params(p);
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Coupling>("bernoulli_separation",
                           "quasi-steady Bernoulli flow, separation at A = r_sep·A_min, p = p_sup downstream",
                           bernoulli_separation_params(),
                           [](const vfsim::ParamValues& v) {
                               vfsim::laws::BernoulliSeparationParameters p;
                               p.p_sub = v.real("p_sub");
                               p.p_sup = v.real("p_sup");
                               p.r_sep = v.real("r_sep");
                               p.rho_air = v.real("rho_air");
                               p.p_sup_from = v.string("p_sup_from");
                               p.p_sup_impedance_from = v.string("p_sup_impedance_from");
                               p.channel = vfsim::laws::read_channel_params(v);
                               return std::make_unique<vfsim::laws::BernoulliSeparation>(p);
                           },
                           {{"p_sub", 300.0}, {"p_sup", 0.0}, {"r_sep", 1.2}, {"rho_air", 1.2}});  // the M5 deck
}

}  // namespace

VFSIM_PLUGIN("bernoulli_separation", "1.0.0", register_all)
