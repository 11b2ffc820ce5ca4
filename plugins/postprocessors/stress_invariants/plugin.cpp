// Plugin entry point of stress_invariants: declares the parameters once and registers the
// postprocessor (I₁, I₂, I₃ and −tr σ/3 of the total Cauchy stress over W_A; models spec §5).
#include <vfsim/plugin.hpp>

#include "stress_invariants.hpp"

namespace {

vfsim::ParamList stress_invariants_params() {
    vfsim::ParamList p;
    p.string("region", "region whose area-weighted averages give the scalars *_<region>_*")
        .fallback(std::string("cover"));
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Postprocessor>(
        "stress_invariants",
        "invariants I1, I2, I3 and hydrostatic pressure -tr(sigma)/3 of the total Cauchy stress, region and per-cell "
        "means, second half",
        stress_invariants_params(), [](const vfsim::ParamValues& v) {
            return std::make_unique<vfsim::post::StressInvariantsMeasure>(v.string("region"));
        });
}

}  // namespace

VFSIM_PLUGIN("stress_invariants", "1.0.0", register_all)
