// Plugin entry point of bernoulli_strips: declares the parameters once and registers the flow.
#include <vfsim/plugin.hpp>

#include "bernoulli_strips.hpp"

namespace {

vfsim::ParamList bernoulli_strips_params() {
    vfsim::ParamList p;
    p.string("variant",
             "2D flow solved on every strip: separation (area ratio r_sep) or fixed_separation (named point)")
        .fallback(std::string("separation"))
        .one_of({"separation", "fixed_separation"});
    p.integer("planes", "1", "node planes of the extruded mesh = strips = NZ + 1 (checked against the mesh)")
        .fallback(std::int64_t{16})
        .range(1, 100000);
    p.real("p_sub", "Pa", "subglottal pressure p_sub, the same on every strip").non_negative();
    p.real("p_sup", "Pa", "supraglottal pressure p_sup, also the pressure at and after separation").fallback(0.0);
    p.real("r_sep", "1", "separation area ratio (variant separation): separation where A ≈ r_sep·A_min")
        .fallback(1.2)
        .at_least(1.0);
    p.real("rho_air", "kg/m^3", "air density ρ").fallback(1.2).positive();
    p.string("separation_point",
             "variant fixed_separation: named mesh point group with one node on every strip where the flow separates")
        .fallback(std::string("separation-sup"));
    vfsim::laws::declare_p_sup_source(p);
    vfsim::laws::declare_channel_params(p);
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Coupling>("bernoulli_strips",
                           "3D: one quasi-steady Bernoulli strip per node plane of an extruded fold (q̄, global gw)",
                           bernoulli_strips_params(),
                           [](const vfsim::ParamValues& v) {
                               vfsim::laws::BernoulliStripsParameters p;
                               p.variant = v.string("variant");
                               p.planes = static_cast<int>(v.integer("planes"));
                               p.p_sub = v.real("p_sub");
                               p.p_sup = v.real("p_sup");
                               p.r_sep = v.real("r_sep");
                               p.rho_air = v.real("rho_air");
                               p.separation_point = v.string("separation_point");
                               p.p_sup_from = v.string("p_sup_from");
                               p.channel = vfsim::laws::read_channel_params(v);
                               return std::make_unique<vfsim::laws::BernoulliStrips>(p);
                           },
                           // one strip, so that the example also runs on a 2D channel (the 3D deck sets planes = 16)
                           {{"p_sub", 400.0}, {"planes", std::int64_t{1}}});
}

}  // namespace

VFSIM_PLUGIN("bernoulli_strips", "1.0.0", register_all)
