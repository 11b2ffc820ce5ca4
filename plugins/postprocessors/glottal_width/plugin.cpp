// Plugin entry point of glottal_width: declares the parameters once and registers the
// postprocessor (f0_hz, f0_std_hz, glottal_width_amplitude_m over W_A; physics-spec §7.2–7.3).
#include <vfsim/plugin.hpp>

#include "glottal_width.hpp"

namespace {

vfsim::ParamList glottal_width_params() {
    vfsim::ParamList p;
    p.real("peak_fraction", "1", "a peak counts if gw ≥ peak_fraction · max of gw over the window")
        .fallback(0.8)
        .range(0.0, 1.0, /*hi_open=*/false, /*lo_open=*/true);
    p.string("signal", "the published signal analysed as the glottal width (m)")
        .fallback(std::string("glottal_width_m"));
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Postprocessor>(
        "glottal_width", "f0 (mean of 1/period between glottal-width peaks) and glottal-width amplitude, second half",
        glottal_width_params(), [](const vfsim::ParamValues& v) {
            return std::make_unique<vfsim::post::GlottalWidth>(v.real("peak_fraction"), v.string("signal"));
        });
}

}  // namespace

VFSIM_PLUGIN("glottal_width", "1.0.0", register_all)
