// Plugin entry point of cover_volume: declares the parameters once and registers the
// postprocessor (volume, its change and fraction, and mass of a region in the static state;
// physics-spec §7.8).
#include <vfsim/plugin.hpp>

#include "cover_volume.hpp"

namespace {

vfsim::ParamList cover_volume_params() {
    vfsim::ParamList p;
    p.string("region", "region whose static-state volume and mass are reported (keys <region>_…)")
        .fallback(std::string("cover"));
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Postprocessor>(
        "cover_volume", "volume (Σ A J), volume change and fraction, and mass of a region in the static state",
        cover_volume_params(),
        [](const vfsim::ParamValues& v) { return std::make_unique<vfsim::post::CoverVolume>(v.string("region")); });
}

}  // namespace

VFSIM_PLUGIN("cover_volume", "1.0.0", register_all)
