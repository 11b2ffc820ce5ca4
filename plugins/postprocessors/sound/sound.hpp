#pragma once
/// @file sound.hpp
/// The radiated sound of a run: sound.wav, and level, pitch and power from the tract's pressures.
///
/// Signals read (by default those of flows/wra_tract): the radiated pressure p_r (Pa) at every
/// level, and optionally the lip pressure p_L (Pa) and lip volume velocity U_L (m³/s).
///
/// sound.wav (in the run folder): p_r over the whole run (t = 0 … t_end), resampled to `rate`
/// (44 100 or 48 000 Hz) by the Kaiser-windowed sinc of resample.hpp, written by libsndfile as
/// mono 32-bit float WAV whose sample values are the pressure in Pa times `gain` (1: full scale
/// ±1 is ±1 Pa, 94 dB SPL). ⌊t_end·rate⌋ + 1 frames.
///
/// Scalars (on the averaging window W_A = {n ≥ ⌊N_t/2⌋}, window.hpp, as the other measures):
///   radiated_pressure_rms_pa  √(mean p_r²) (Pa), sample mean
///   radiated_spl_db           20 log10(p_rms / 20 µPa) (dB re 20 µPa)
///   radiated_f0_hz            1/τ* with τ* the lag of the largest normalised autocorrelation
///                             r(τ) = Σ p̃_n p̃_{n+τ} / √(Σ p̃_n² · Σ p̃_{n+τ}²) over the overlap
///                             (p̃ = p_r − mean) for
///                             1/f0_max ≤ τ ≤ 1/f0_min, refined by a parabola through the three
///                             samples around it (Hz); NaN when r(τ*) < 0.3 (no clear period);
///                             a local maximum within ±(2 + τ*/(50d)) samples of τ*/d (d = 5…2, shortest first) with
///                             r ≥ r(τ*)/2 is taken instead (octave errors: a fold whose
///                             cycles alternate slightly correlates best at 2T)
///   radiated_f0_correlation   r at the lag taken (1: exactly periodic)
///   lip_pressure_rms_pa       √(mean p_L²) (Pa)  (spec §5 RmsRadiatedPressure)
///   acoustic_power_w          mean p_L U_L (W, the power leaving the lips; spec §5 AcousticPower)
///   sound_rate_hz, sound_frames, sound_duration_s   what sound.wav holds
#include <string>
#include <vector>

#include <vfsim/postprocessor.hpp>

#include "resample.hpp"

namespace vfsim::post {

/// f0 (Hz) of x sampled every dt (s) by the autocorrelation rule of the file comment.
double autocorrelation_f0(const std::vector<double>& x, double dt, double f0_min, double f0_max,
                          double* corr = nullptr);

/// Writes x (already at `rate`, Hz) as mono float WAV; throws vfsim::Error naming the file (the run then ends "failed"
/// with its other results kept).
void write_wav(const std::string& file, const std::vector<double>& x, int rate, double gain);

struct SoundParameters {
    std::string pressure = "tract_p_radiated_pa";  ///< signal of p_r (Pa)
    std::string lip_pressure = "tract_p_lips_pa";  ///< signal of p_L (Pa); empty: no power
    std::string lip_flow = "tract_u_lips_m3_s";    ///< signal of U_L (m³/s); empty: no power
    int rate = 44100;                              ///< Hz, 44100 or 48000
    double gain = 1.0;                             ///< WAV sample per Pa
    double f0_min = 50, f0_max = 1000;             ///< Hz, the f0 search range
    std::string file = "sound.wav";                ///< file name in the run folder
    ResampleFilter filter;
};

class Sound final : public Postprocessor {
public:
    explicit Sound(SoundParameters p);
    void setup(const RunSetup& s) override;
    void observe(const StepView& s, double* row) override;
    void finish(Results& r) override;
    std::string save_state() const override;
    void load_state(const std::string& state) override;

private:
    SoundParameters par_;
    int slot_p_ = -1, slot_pl_ = -1, slot_ul_ = -1;
    int window_start_ = -1;  ///< first level of W_A
    double dt_ = 0;
    std::vector<double> p_;       ///< p_r at every level (Pa)
    std::vector<double> power_;   ///< p_L U_L on W_A (W)
    std::vector<double> p_lips_;  ///< p_L on W_A (Pa)
};

}  // namespace vfsim::post
