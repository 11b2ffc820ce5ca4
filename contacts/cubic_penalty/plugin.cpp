// Plugin entry point of cubic_penalty: declares the parameters once and registers the law.
#include <vfsim/plugin.hpp>

#include "cubic_penalty.hpp"

namespace {

vfsim::ParamList cubic_penalty_params() {
    vfsim::ParamList p;
    p.real("k", "Pa/m^3", "penalty stiffness k in p_c = k max(δ,0)³ (reference code: 1e20 Pa/m³)").positive();
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Contact>(
        "cubic_penalty", "cubic penalty contact, p_c = k max(δ, 0)³ (no factor ½)", cubic_penalty_params(),
        [](const vfsim::ParamValues& v) { return std::make_unique<vfsim::laws::CubicPenalty>(v.real("k")); },
        {{"k", 1e20}});  // the M5 deck
}

}  // namespace

VFSIM_PLUGIN("cubic_penalty", "1.0.0", register_all)
