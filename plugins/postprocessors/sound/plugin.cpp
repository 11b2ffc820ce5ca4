// Plugin entry point of sound: sound.wav of the radiated pressure, radiated SPL and f0, and the
// acoustic power at the lips (sound.hpp).
#include <vfsim/plugin.hpp>

#include "sound.hpp"

namespace {

vfsim::ParamList sound_params() {
    vfsim::ParamList p;
    p.string("pressure", "signal of the radiated pressure p_r (Pa) written to the WAV and analysed")
        .fallback(std::string("tract_p_radiated_pa"));
    p.string("lip_pressure", "signal of the lip pressure p_L (Pa) for acoustic_power_w; empty: none")
        .fallback(std::string("tract_p_lips_pa"));
    p.string("lip_flow", "signal of the lip volume velocity U_L (m³/s) for acoustic_power_w; empty: none")
        .fallback(std::string("tract_u_lips_m3_s"));
    p.integer("rate", "Hz", "sample rate of sound.wav: 44100 or 48000").fallback(std::int64_t{44100});
    p.real("gain", "1/Pa", "WAV sample value per Pa (float WAV, ±1 full scale)").fallback(1.0).positive();
    p.real("f0_min", "Hz", "lowest f0 the autocorrelation searches").fallback(50.0).positive();
    p.real("f0_max", "Hz", "highest f0 the autocorrelation searches").fallback(1000.0).positive();
    p.string("file", "WAV file name in the run folder").fallback(std::string("sound.wav"));
    p.real("cutoff", "1", "resampling low-pass f_c as a fraction of the lower Nyquist frequency")
        .fallback(0.9)
        .range(0.1, 1.0);
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Postprocessor>("sound",
                                "sound.wav of the radiated pressure (resampled to 44.1/48 kHz), radiated SPL, f0, "
                                "acoustic power at the lips",
                                sound_params(), [](const vfsim::ParamValues& v) {
                                    vfsim::post::SoundParameters p;
                                    p.pressure = v.string("pressure");
                                    p.lip_pressure = v.string("lip_pressure");
                                    p.lip_flow = v.string("lip_flow");
                                    p.rate = static_cast<int>(v.integer("rate"));
                                    p.gain = v.real("gain");
                                    p.f0_min = v.real("f0_min");
                                    p.f0_max = v.real("f0_max");
                                    p.file = v.string("file");
                                    p.filter.cutoff = v.real("cutoff");
                                    return std::make_unique<vfsim::post::Sound>(p);
                                });
}

}  // namespace

VFSIM_PLUGIN("sound", "1.0.0", register_all)
