// Plugin entry point of spl: declares the parameters once and registers the postprocessor
// (spl_db by the paper recipe of physics-spec §7.4 with the authors' normalisation,
// spl_corrected_db = true RMS over W_A).
#include <vfsim/plugin.hpp>

#include "spl.hpp"

namespace {

vfsim::ParamList spl_params() {
    vfsim::ParamList p;
    p.real("L_VF", "m", "vocal-fold length L_VF: volume flow Q = q · L_VF").fallback(0.02).positive();
    p.real("r", "m", "listener distance r on the piston axis").fallback(1.0).positive();
    p.real("rho", "kg/m^3", "air density ρ of the radiated pressure, ρ f_k abs(Q̂_k) / r").fallback(1.225).positive();
    p.real("c", "m/s", "speed of sound c (only the phase e^{−iκr} of P̂_k; no output depends on it)")
        .fallback(343.0)
        .positive();
    p.real("tukey_alpha", "1", "taper fraction α of the Tukey window of spl_db").fallback(0.15).range(0.0, 1.0);
    p.string("power_normalisation",
             "divisor N of the power sum of spl_db: rfft_bins = K (authors' code, reference values), "
             "samples = M (spec §7.4 text, 3.01 dB lower)")
        .fallback(std::string("rfft_bins"))
        .one_of({"rfft_bins", "samples"});
    p.string("flow_rate", "the published signal of the flow rate per unit depth q (m²/s)")
        .fallback(std::string("flow_rate_m2_s"));
    p.string("p_rms_window",
             "none, or last_half: also p_rms_last_half_pa, the paper recipe's p_rms (Pa) on the second half "
             "n >= floor(N_t/2) alone (the voice output of a growth study), and its sample count")
        .fallback(std::string("none"))
        .one_of({"none", "last_half"});
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Postprocessor>(
        "spl", "SPL at r on the axis of a baffled piston from the flow rate (paper recipe and true RMS)", spl_params(),
        [](const vfsim::ParamValues& v) {
            vfsim::post::PistonRadiation air;
            air.length = v.real("L_VF");
            air.distance = v.real("r");
            air.rho = v.real("rho");
            air.c = v.real("c");
            const auto norm = v.string("power_normalisation") == "samples" ? vfsim::post::PowerNormalisation::samples
                                                                           : vfsim::post::PowerNormalisation::rfft_bins;
            return std::make_unique<vfsim::post::Spl>(air, v.real("tukey_alpha"), norm, v.string("flow_rate"),
                                                      v.string("p_rms_window") == "last_half");
        });
}

}  // namespace

VFSIM_PLUGIN("spl", "1.0.0", register_all)
