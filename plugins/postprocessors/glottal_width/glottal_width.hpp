#pragma once
/// @file glottal_width.hpp
/// Fundamental frequency and amplitude of the glottal width, physics-spec §7.1–7.3.
///
/// Signal: gw(t_n), by default the signal glottal_width_m a Bernoulli flow publishes (m, the
/// unclamped min over the glottal surface of 2(Y_mid − y)); any other signal can be named. On
/// the window W_A = {n ≥ ⌊N_t/2⌋} (window.hpp; the spec's W_B drops the
/// first of these samples).
///
/// Peaks i_k: local maxima with scipy.signal.find_peaks semantics (no filters): a sample
/// strictly greater than its left neighbour, followed by a (possibly empty) plateau of equal
/// samples and then a smaller sample; a plateau's peak is its integer midpoint
/// ⌊(left+right)/2⌋; the first and last samples of the window never qualify. Peaks are kept
/// if gw(i_k) ≥ peak_fraction · max_window gw (0.8).
///
///     T_k   = Δt (i_{k+1} − i_k)                        (s)
///     f0    = mean_k 1/T_k                              (Hz; mean of instantaneous frequencies)
///     f0_std = population std_k of 1/T_k                 (Hz)
///     glottal_width_amplitude = max_window gw − min_window gw   (m)
///
/// f0 and f0_std are NaN with fewer than two kept peaks. Memory: one double per window sample.
#include <string>
#include <vector>

#include <vfsim/postprocessor.hpp>

namespace vfsim::post {

/// Indices of the local maxima of x (scipy find_peaks semantics, see the file comment).
std::vector<int> find_peaks(const std::vector<double>& x);

struct F0Estimate {
    double f0_hz = 0;        ///< mean of 1/T_k (Hz), NaN with < 2 peaks
    double f0_std_hz = 0;    ///< population standard deviation of 1/T_k (Hz), NaN with < 2 peaks
    std::vector<int> peaks;  ///< kept peaks, indices into the signal
};

/// f0 of a signal sampled every dt (s), peaks kept if ≥ peak_fraction · max(x).
F0Estimate estimate_f0(const std::vector<double>& x, double dt, double peak_fraction);

class GlottalWidth final : public Postprocessor {
public:
    /// peak_fraction in (0, 1]: the relative height a peak must reach (1); `signal`: the name of
    /// the published signal analysed (m).
    GlottalWidth(double peak_fraction, std::string signal = "glottal_width_m");
    /// Resolves the signal; throws vfsim::Error when no plugin publishes it.
    void setup(const RunSetup& s) override;
    void observe(const StepView& s, double* row) override;
    /// Scalars f0_hz, f0_std_hz, glottal_width_amplitude_m.
    void finish(Results& r) override;
    /// Checkpoint state: every member observe() accumulates, doubles bit for bit (state.hpp).
    std::string save_state() const override;
    void load_state(const std::string& state) override;

private:
    double peak_fraction_;
    std::string signal_;
    int slot_ = -1;
    double dt_ = 0;              ///< s
    std::vector<double> width_;  ///< gw on the window (m)
};

}  // namespace vfsim::post
