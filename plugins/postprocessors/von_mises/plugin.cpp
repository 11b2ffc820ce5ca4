// Plugin entry point of von_mises: declares the parameters once and registers the
// postprocessor (vm_<region>_mean_pa and the cell field von_mises_mean_pa over W_A; spec §7.5).
#include <vfsim/plugin.hpp>

#include "von_mises.hpp"

namespace {

vfsim::ParamList von_mises_params() {
    vfsim::ParamList p;
    p.string("region", "region whose area-weighted average gives the scalar vm_<region>_mean_pa")
        .fallback(std::string("cover"));
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Postprocessor>(
        "von_mises", "von Mises stress of the total Cauchy stress σ_el + σ_v, region and per-cell means, second half",
        von_mises_params(),
        [](const vfsim::ParamValues& v) { return std::make_unique<vfsim::post::VonMises>(v.string("region")); });
}

}  // namespace

VFSIM_PLUGIN("von_mises", "1.0.0", register_all)
