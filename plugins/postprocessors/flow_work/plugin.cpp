// Plugin entry point of flow_work: declares the parameters once and registers the
// postprocessor (flow power on the fold, work and viscous dissipation per cycle; models spec §5).
#include <vfsim/plugin.hpp>

#include "flow_work.hpp"

namespace {

vfsim::ParamList flow_work_params() {
    vfsim::ParamList p;
    p.string("flow_rate", "signal whose upward crossings through its mean (second half) mark the cycles")
        .fallback(std::string("flow_rate_m2_s"));
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Postprocessor>(
        "flow_work",
        "power of the flow's pressure on the fold, its work and the viscous dissipation per cycle (second half)",
        flow_work_params(),
        [](const vfsim::ParamValues& v) { return std::make_unique<vfsim::post::FlowWork>(v.string("flow_rate")); });
}

}  // namespace

VFSIM_PLUGIN("flow_work", "1.0.0", register_all)
