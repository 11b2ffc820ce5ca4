// Plugin entry point of incompressible_swelling: declares the parameters once and registers the law.
#include <vfsim/plugin.hpp>

#include "incompressible_swelling.hpp"

namespace {

vfsim::ParamList incompressible_swelling_params() {
    vfsim::ParamList p;
    p.real("E", "Pa", "Young's modulus E (ν = ½: shear modulus μ = E/3)").positive();
    p.real("k_swelling", "Pa", "volumetric penalty k_s in S = 2μE + k_s(tr E − (v − 1))I (e.g. 1000 E)").non_negative();
    p.real("v", "1", "swelling ratio v: v − 1 is the prescribed (linearised) volumetric strain")
        .fallback(1.0)
        .range(0.5, 1.5);
    p.real("rho", "kg/m^3", "mass density ρ (does not change with v)").fallback(1000.0).positive();
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Material>(
        "incompressible_swelling",
        "incompressible swelling by a penalty, S = 2(E/3)E + k_s(tr E − (v − 1))I (small swelling; models spec §1.4)",
        incompressible_swelling_params(),
        [](const vfsim::ParamValues& v) {
            vfsim::laws::IncompressibleSwellingParameters p;
            p.E = v.real("E");
            p.k_swelling = v.real("k_swelling");
            p.v = v.real("v");
            p.rho = v.real("rho");
            return std::make_unique<vfsim::laws::IncompressibleSwelling>(p);
        },
        // the M5 cover's E with the spec's historical penalty k_s = 1000 E and a 10 % swelling
        {{"E", 2.5e3}, {"k_swelling", 2.5e6}, {"v", 1.1}, {"rho", 1000.0}});
}

}  // namespace

VFSIM_PLUGIN("incompressible_swelling", "1.0.0", register_all)
