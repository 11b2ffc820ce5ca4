// Plugin entry point of strain_energy: registers the postprocessor of the strain-energy damage
// measures per cell (strain_energy.hpp; physics-spec-3d-growth.md A10, A11).
#include <vfsim/plugin.hpp>

#include "strain_energy.hpp"

namespace {

vfsim::ParamList strain_energy_params() {
    vfsim::ParamList p;
    p.string("region", "region whose measure-weighted average gives the scalar strain_energy_<region>_mean_j_m3")
        .fallback(std::string("cover"));
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Postprocessor>(
        "strain_energy",
        "strain energy S:E (mean, max) and positive strain-energy rate per cell over the second half (damage measures)",
        strain_energy_params(),
        [](const vfsim::ParamValues& v) { return std::make_unique<vfsim::post::StrainEnergy>(v.string("region")); });
}

}  // namespace

VFSIM_PLUGIN("strain_energy", "1.0.0", register_all)
