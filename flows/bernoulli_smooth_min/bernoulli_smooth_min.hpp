#pragma once
/// @file bernoulli_smooth_min.hpp
/// Quasi-steady Bernoulli flow that separates at a smoothed minimum of the channel, models
/// spec §2.2 (femvf `BernoulliSmoothMinSep`) with the spec's corrections (a)–(c).
///
/// Physics. The channel of the symmetric fold pair is sampled at the N surface nodes in
/// streamwise order i = 0 … N−1, at arc length s_i along the surface (m, reference config.):
///
///     A_i = max(2 (Y_mid − y_i), A_lb)                          safe width (m), channel.hpp
///     w_i = exp(−(A_i − min A)/ζ_min) / Σ_j exp(−(A_j − min A)/ζ_min)   softmax weights (1)
///     T(g) = Σ_i ½ (g_i + g_{i+1}) (s_{i+1} − s_i)               trapezoid on the s grid
///     Ã = T(wA)/T(w),   s̃ = T(ws)/T(w)                           smoothed minimum (m), its place (m)
///     q = sign(Δp) sqrt(2|Δp|/ρ) Ã,   Δp = p_sub − p_sup         (m²/s, per unit depth)
///     p_B,i = p_sup + ½ρq²(Ã⁻² − A_i⁻²)                          Bernoulli with the jet Ã (Pa)
///     φ_i = 1/(1 + exp((s_i − s̃)/ζ_sep))                         logistic cut-off (1)
///     p_i = p_sup + φ_i (p_B,i − p_sup)                          (Pa)
///
/// Corrections of the as-coded reference (spec §2.2 and appendix items 2, 3): (a) ζ_sep is
/// used for the cut-off (the reference feeds ζ_min to both places); (b) the pressure tends to
/// p_sup downstream, not to 0; (c) the widths have the channel's floor A_lb, so a closed
/// channel stays finite. Kept from the reference: (d) Ã ≥ min A (a weighted mean), so nodes
/// with A_i < Ã just upstream of s̃ see p_B,i < p_sup (suction) before the cut-off. Every
/// quantity is C^∞ in the node positions (apart from the floor and min A, which only shifts
/// the softmax), and as ζ_min, ζ_sep → 0 the model tends to bernoulli_separation with
/// r_sep = 1: Ã → min A, s̃ → s of the minimum, φ → the step at it.
///
/// Symbols: p_sub, p_sup (Pa; p_sup a constant or a signal, bernoulli_flow.hpp), ρ = ρ_air
/// (kg/m³), ζ_min (m: units of the 2D area, a width) and ζ_sep (m: units of s). The flow has
/// no state. FlowSolution::i_sep is the node nearest to s̃ (the first
/// on ties): the minimum's node in the hard limit, as bernoulli_separation with r_sep = 1.
#include <cstddef>
#include <string>
#include <vector>

#include "../common/bernoulli_flow.hpp"

namespace vfsim::laws {

struct BernoulliSmoothMinParameters {
    double p_sub = 0;           ///< subglottal pressure p_sub (Pa)
    double p_sup = 0;           ///< supraglottal pressure p_sup (Pa), when p_sup_from is empty
    double rho_air = 1.2;       ///< air density ρ (kg/m³)
    double zeta_min = 1e-6;     ///< smoothing width ζ_min of the minimum (m, a channel width)
    double zeta_sep = 1e-6;     ///< width ζ_sep of the separation cut-off (m, along s)
    std::string p_sup_from;     ///< signal giving p_sup (empty: the constant)
    ChannelParameters channel;  ///< the symmetric channel
};

/// The smoothed minimum of widths A (m) on the grid s (m): Ã (m) and its place s̃ (m).
struct SmoothMinimum {
    double area = 0;      ///< Ã (m)
    double position = 0;  ///< s̃ (m)
};

/// Ã and s̃ of the formulas above (A.size() == s.size() ≥ 2, s increasing, ζ_min > 0).
SmoothMinimum smooth_minimum(const std::vector<double>& A, const std::vector<double>& s, double zeta_min);

class BernoulliSmoothMin final : public BernoulliFlow {
public:
    /// Throws vfsim::Error for non-finite pressures, ρ ≤ 0 or a width ζ ≤ 0.
    explicit BernoulliSmoothMin(const BernoulliSmoothMinParameters& p);

    /// Status::inadmissible for non-finite coordinates, Status::failed before setup(), for a
    /// coordinate count that does not match it or when Ã ≤ 0 (only possible with A_lb ≤ 0).
    Status solve(const std::vector<Vec3>& x, double p_sup, FlowSolution& out) const noexcept override;
    using BernoulliFlow::solve;

private:
    /// The arc length s_i of the surface chain in the reference configuration.
    void setup_separation(const CouplingSurface& s) override;

    BernoulliSmoothMinParameters par_;
    std::vector<double> s_;  ///< arc length of each surface node (m)
};

}  // namespace vfsim::laws
