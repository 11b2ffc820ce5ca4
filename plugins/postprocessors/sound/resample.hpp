#pragma once
/// @file resample.hpp
/// Band-limited resampling of a uniformly sampled record to another rate (e.g. 80 kHz → 44.1
/// kHz), by a Kaiser-windowed sinc evaluated at every output time (no rational approximation of
/// the ratio):
///
///     y(t_j) = Δt_in Σ_n x_n h(t_j − n Δt_in),   t_j = j / f_out,
///     h(τ)   = 2 f_c sinc(2 f_c τ) · I₀(β √(1 − (τ/T)²)) / I₀(β)   for |τ| < T, else 0,
///
/// with the cut-off f_c = `cutoff` · min(f_in, f_out)/2 (default 0.9: flat to ~0.8 of the lower
/// Nyquist, e.g. 17.6 kHz at 44.1 kHz), T = `zero_crossings` / (2 f_c) (default 32 lobes per side)
/// and β = 9 (side lobes ≈ −90 dB). The record is zero outside [0, (M−1)Δt_in]; J = ⌊(M−1)Δt_in
/// f_out⌋ + 1 output samples cover the same duration. Cost: J · 2T/Δt_in multiply-adds.
#include <vector>

namespace vfsim::post {

struct ResampleFilter {
    double cutoff = 0.9;      ///< f_c as a fraction of min(f_in, f_out)/2, (0, 1]
    int zero_crossings = 32;  ///< sinc lobes on each side of the kernel
    double beta = 9.0;        ///< Kaiser window parameter β
};

/// x sampled every dt_in (s) → samples at rate_out (Hz). Empty in, empty out.
std::vector<double> resample(const std::vector<double>& x, double dt_in, double rate_out, const ResampleFilter& f = {});

}  // namespace vfsim::post
