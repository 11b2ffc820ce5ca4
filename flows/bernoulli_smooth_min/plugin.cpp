// Plugin entry point of bernoulli_smooth_min: declares the parameters once and registers the flow.
#include <vfsim/plugin.hpp>

#include "bernoulli_smooth_min.hpp"

namespace {

vfsim::ParamList bernoulli_smooth_min_params() {
    vfsim::ParamList p;
    p.real("p_sub", "Pa", "subglottal pressure p_sub").non_negative();
    p.real("p_sup", "Pa", "supraglottal pressure p_sup, the pressure far downstream of separation").fallback(0.0);
    p.real("rho_air", "kg/m^3", "air density ρ").fallback(1.2).positive();
    p.real("zeta_min", "m", "smoothing width ζ_min of the minimum (a channel width; → 0: the hard minimum)")
        .fallback(1e-6)
        .positive();
    p.real("zeta_sep", "m", "width ζ_sep of the logistic separation cut-off along the surface arc length s")
        .fallback(1e-6)
        .positive();
    vfsim::laws::declare_p_sup_source(p);
    vfsim::laws::declare_channel_params(p);
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Coupling>(
        "bernoulli_smooth_min",
        "quasi-steady Bernoulli flow separating at a smoothed (softmax) minimum with a logistic cut-off to p_sup",
        bernoulli_smooth_min_params(),
        [](const vfsim::ParamValues& v) {
            vfsim::laws::BernoulliSmoothMinParameters p;
            p.p_sub = v.real("p_sub");
            p.p_sup = v.real("p_sup");
            p.rho_air = v.real("rho_air");
            p.zeta_min = v.real("zeta_min");
            p.zeta_sep = v.real("zeta_sep");
            p.p_sup_from = v.string("p_sup_from");
            p.channel = vfsim::laws::read_channel_params(v);
            return std::make_unique<vfsim::laws::BernoulliSmoothMin>(p);
        },
        // The M5 deck's pressures with widths far below the node-to-node width differences of a
        // glottis (≥ 5e-9 m on the conformance channels, up to 1601 nodes): there the model must be the hard
        // minimum, the closed form `vfsim conform` checks (a test of the ζ → 0 limit). The
        // defaults are the onset studies' ζ = 1e-4 cm = 1e-6 m.
        {{"p_sub", 300.0}, {"p_sup", 0.0}, {"rho_air", 1.2}, {"zeta_min", 1e-11}, {"zeta_sep", 1e-11}});
}

}  // namespace

VFSIM_PLUGIN("bernoulli_smooth_min", "1.0.0", register_all)
