// Plugin entry point of viscous_dissipation: declares the parameters once and registers the
// postprocessor (visc_diss_<region>_mean_w_m3 and the cell field viscous_dissipation_mean_w_m3
// over W_A; physics-spec §7.6).
#include <vfsim/plugin.hpp>

#include "viscous_dissipation.hpp"

namespace {

vfsim::ParamList viscous_dissipation_params() {
    vfsim::ParamList p;
    p.string("region", "region whose area-weighted average gives the scalar visc_diss_<region>_mean_w_m3")
        .fallback(std::string("cover"));
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Postprocessor>("viscous_dissipation",
                                "viscous dissipation rate σ_v : ε̇, region (trapezoid) and per-cell means, second half",
                                viscous_dissipation_params(), [](const vfsim::ParamValues& v) {
                                    return std::make_unique<vfsim::post::ViscousDissipation>(v.string("region"));
                                });
}

}  // namespace

VFSIM_PLUGIN("viscous_dissipation", "1.0.0", register_all)
