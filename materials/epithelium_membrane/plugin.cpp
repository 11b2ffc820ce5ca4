// Plugin entry point of epithelium_membrane: declares the parameters once and registers the law.
#include <vfsim/plugin.hpp>

#include "epithelium_membrane.hpp"

namespace {

vfsim::ParamList epithelium_membrane_params() {
    vfsim::ParamList p;
    p.real("E", "Pa", "Young's modulus E of the epithelium").positive();
    p.real("nu", "1", "Poisson ratio ν of the epithelium")
        .fallback(0.4)
        .range(-1.0, 0.5, /*hi_open=*/true,
               /*lo_open=*/true);
    p.real("thickness", "m", "thickness d of the epithelium").positive();
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::SurfaceLaw>(
        "epithelium_membrane", "small-strain membrane as a linear bar per facet, N = E/(1−ν²)·d·ε_tt",
        epithelium_membrane_params(),
        [](const vfsim::ParamValues& v) {
            return std::make_unique<vfsim::laws::EpitheliumMembrane>(v.real("E"), v.real("nu"), v.real("thickness"));
        },
        {{"E", 50e3}, {"nu", 0.4}, {"thickness", 50e-6}});  // the M5 deck
}

}  // namespace

VFSIM_PLUGIN("epithelium_membrane", "1.0.0", register_all)
