#pragma once
/// @file spl.hpp
/// Sound pressure level at r = 1 m on the axis of a piston in an infinite baffle,
/// physics-spec §7.4 ("the paper recipe"), in SI.
///
/// spl_db — over the ENTIRE record n = 0 … M−1, M = N_t (q_0 = 0 at the static state):
///
///     Q_n   = w_n · q_n · L_VF                         (m³/s; q in m²/s, L_VF in m)
///     w     = symmetric Tukey window, α = 0.15: W = ⌊α(M−1)/2⌋,
///             w_n = ½[1 + cos(π(−1 + 2n/(α(M−1))))]          n ≤ W
///             w_n = 1                                       W < n < M−W−1
///             w_n = ½[1 + cos(π(−2/α + 1 + 2n/(α(M−1))))]    n ≥ M−W−1
///     Q̂_k   = Σ_n Q_n e^{−2πikn/M},  k = 0 … K−1,  K = ⌊M/2⌋ + 1,  f_k = k/(MΔt)  (Hz)
///     P̂_k   = (i/2) ρ c Q̂_k/(π r) · κ_k e^{−iκ_k r},  κ_k = 2πf_k/c
///     |P̂_k| = ρ f_k |Q̂_k| / r                           (Pa; c enters only the phase)
///     S     = (1/N)[|P̂_0|² + 2 Σ_{k=1}^{K−2} |P̂_k|² + |P̂_{K−1}|²]   (last bin never doubled)
///     p_rms = sqrt(S/K)          (divided by the number of rfft bins K ≈ M/2, not by M)
///     spl_db = 20 log10(p_rms / 20 µPa)
///
/// N is the normalisation of the power sum:
///   - N = K (power_normalisation = "rfft_bins", the default): the authors' code
///     (vf-swelling `post.py`: `power_from_rfft(fwp, fwp, n=fwq.size)` with `fwq = rfft(wq)`,
///     so n is the number of rfft bins, and `psd = 1/n · …`). p_rms ≈ 2 × the true RMS
///     (+6.02 dB). This reproduces shared/reference/cases.json (to 3e-6 dB).
///   - N = M (power_normalisation = "samples"): physics-spec §7.4 step 5 as written. p_rms ≈
///     √2 × the true RMS (+3.01 dB); exactly 10 log10(M/K) ≈ 3.01 dB below the reference.
/// The Tukey window lowers either by ≈ 0.4 dB.
///
/// spl_corrected_db — "corrected SPL": the true RMS of the radiated pressure over the steady
/// window W_A = {n ≥ ⌊N_t/2⌋} only (no Tukey window, no /K). With the window's M_w samples
/// Q_n = q_n L_VF, the same spectral formula gives P̂_k, the radiated pressure is the inverse
/// DFT p_n = (1/M_w) Σ_{k=0}^{M_w−1} P̂_k e^{2πikn/M_w} (P̂ extended Hermitian) and, by
/// Parseval, with the proper one-sided sum,
///
///     S_w   = (1/M_w)[|P̂_0|² + 2 Σ_{0<k<M_w/2} |P̂_k|² + |P̂_{M_w/2}|² (even M_w only)]
///     p_rms = sqrt(S_w / M_w) = sqrt(mean_n p_n²),   spl_corrected_db = 20 log10(p_rms/20 µPa)
///
/// Since |P̂_k| ∝ f_k|Q̂_k|, p(t) = ρ/(2πr) dQ/dt evaluated spectrally on the window taken as
/// periodic: a mismatch Q_last ≠ Q_first acts as a jump and adds to the RMS (+1.8 … 2.5 dB on
/// the reference's series; README.md).
///
/// Memory: one double (q) per stored sample.
#include <complex>
#include <string>
#include <vector>

#include <vfsim/postprocessor.hpp>

namespace vfsim::post {

/// Symmetric Tukey window of M samples with taper fraction α ∈ [0, 1] (scipy.signal.windows.tukey
/// with sym=True): α = 0 gives ones, α = 1 a Hann window.
std::vector<double> tukey_window(int M, double alpha);

/// How rfft computes the transform.
enum class FftMethod {
    automatic,  ///< kissfft unless M has a large prime factor (cost model), then Bluestein
    kissfft,    ///< Eigen's kissfft of length M (O(M Σ p) for M = Π p: slow for a large prime)
    bluestein,  ///< chirp-z transform on power-of-two kissfft transforms, O(M log M)
};

/// The K = ⌊M/2⌋+1 non-negative-frequency bins X_k = Σ_n x_n e^{−2πikn/M} of a real signal.
std::vector<std::complex<double>> rfft(const std::vector<double>& x, FftMethod method = FftMethod::automatic);

/// Acoustic constants of the piston model (SI).
struct PistonRadiation {
    double length = 0.02;   ///< L_VF: vocal-fold length turning q (m²/s) into a volume flow (m)
    double distance = 1.0;  ///< r: distance of the listener on the axis (m)
    double rho = 1.225;     ///< ρ: air density (kg/m³)
    double c = 343.0;       ///< c: speed of sound (m/s); enters only the phase of P̂_k
};

/// The divisor N of the power sum S of spl_db (see the file comment).
enum class PowerNormalisation {
    rfft_bins,  ///< N = K, the authors' code and the reference values
    samples,    ///< N = M, physics-spec §7.4 step 5 as written
};

/// p_rms (Pa) of the paper recipe (§7.4 steps 1–6, the p_rms whose level is spl_db) on the
/// samples q_0 … q_{M−1} (m²/s) sampled every dt (s); NaN for no samples.
double paper_p_rms(const std::vector<double>& q, double dt, const PistonRadiation& air, double tukey_alpha,
                   PowerNormalisation norm = PowerNormalisation::rfft_bins);

/// spl_db of the paper recipe on the whole record q_0 … q_{M−1} (m²/s) sampled every dt (s).
double paper_spl_db(const std::vector<double>& q, double dt, const PistonRadiation& air, double tukey_alpha,
                    PowerNormalisation norm = PowerNormalisation::rfft_bins);

/// The true RMS (Pa) of the radiated pressure of the samples q (m²/s), no window (see above).
double radiated_pressure_rms(const std::vector<double>& q, double dt, const PistonRadiation& air);

/// 20 log10(p / 20 µPa) (dB re 20 µPa) of a pressure p in Pa.
double spl_from_pressure(double p_pa);

class Spl final : public Postprocessor {
public:
    /// Throws vfsim::Error unless every constant is finite and positive and α ∈ [0, 1].
    /// `flow_rate`: the published signal of the flow rate per unit depth q (m²/s).
    Spl(const PistonRadiation& air, double tukey_alpha, PowerNormalisation norm = PowerNormalisation::rfft_bins,
        std::string flow_rate = "flow_rate_m2_s", bool last_half = false);
    /// Resolves the flow-rate signal; throws vfsim::Error when no plugin publishes it.
    void setup(const RunSetup& s) override;
    void observe(const StepView& s, double* row) override;
    /// Scalars spl_db (paper recipe) and spl_corrected_db (true RMS over W_A); with last_half
    /// also p_rms_last_half_pa (the paper recipe applied to W_A alone, window and FFT over that
    /// segment: the voice output of a growth study, physics-spec-3d-growth.md B4) and
    /// p_rms_last_half_samples (the number of samples of W_A).
    void finish(Results& r) override;
    /// Checkpoint state: every member observe() accumulates, doubles bit for bit (state.hpp).
    std::string save_state() const override;
    void load_state(const std::string& state) override;

private:
    PistonRadiation air_;
    double alpha_;
    PowerNormalisation norm_;
    std::string signal_;
    bool last_half_ = false;
    int slot_ = -1;
    double dt_ = 0;  ///< s
    int total_steps_ = 0;
    std::vector<double> q_;  ///< q_n for n = 0, 1, … (m²/s)
};

}  // namespace vfsim::post
