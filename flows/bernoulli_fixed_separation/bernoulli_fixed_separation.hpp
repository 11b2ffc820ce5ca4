#pragma once
/// @file bernoulli_fixed_separation.hpp
/// Quasi-steady Bernoulli flow that separates at a fixed, named mesh point, or earlier, at the
/// narrowest section upstream of it when the channel diverges before the point.
///
/// Physics. The glottal channel between the fold and its symmetry plane y = Y_mid is sampled at
/// the N surface nodes, in streamwise order i = 0 … N−1, at their current heights y_i (m). The
/// "area" of the 2D channel is its full width (both folds, m). i_sep is the node of the named
/// mesh point `separation_point` (e.g. the physical point "separation-inf" or "separation-sup"
/// of the M5 geometry). The flow separates at i_eff:
///
///     A_i   = max(2 (Y_mid − y_i), A_lb)         clamped width (m), A_lb = area floor
///     i_up  = first index of min_{i ≤ i_sep} A_i
///     i_eff = i_up   if A_{i_up} < A_{i_sep}     (channel divergent before the point)
///     i_eff = i_sep  otherwise                   (convergent or uniform up to the point)
///     q     = sign(Δp) sqrt(2|Δp|/ρ) A_{i_eff},  Δp = p_sub − p_sup    (m²/s, per unit depth)
///     p_i   = p_sub − ½ ρ q² / A_i²              for i < i_eff          (Pa)
///     p_i   = p_sup                              for i ≥ i_eff (the separation node included)
///
/// Symbols: p_sub subglottal and p_sup supraglottal pressure (Pa; a constant or a signal of
/// another coupling, bernoulli_flow.hpp), ρ = ρ_air (kg/m³); Y_mid and A_lb come from the
/// symmetric channel (channel.hpp). The
/// subglottal area is infinite and the jet leaves the separation node at p_sup, so for Δp ≥ 0
/// Bernoulli p_i + ½ρ(q/A_i)² = p_sub holds upstream and p_i = p_sub − Δp A_{i_eff}²/A_i².
///
/// Why i_eff and not always i_sep. A jet cannot re-expand (and recover pressure) after the
/// narrowest section of a diverging channel without separating. Taking q from A_{i_sep} when a
/// narrower section lies upstream would put p_sub − Δp (A_{i_sep}/A_min)² < p_sup at that
/// section, an unphysical suction that grows like (A_{i_sep}/A_min)² and, on the M5 deck, pulls
/// the fold shut until the run fails (≈ 0.067 s of 0.5 s). With i_eff, A_{i_eff} ≤ A_i for every
/// i < i_eff, so upstream p_sup ≤ p_i ≤ p_sub (for Δp ≥ 0): no suction anywhere. This is the
/// standard fixed-separation model: separation at the named point, or at the minimum upstream
/// of it, whichever comes first. The flow has no state.
///
/// Difference to bernoulli_separation: that model moves the separation point downstream of
/// the minimum with the geometry (A ≈ r_sep·A_min); this one never separates downstream of
/// the named node, whatever lies after it.
#include <cstddef>
#include <string>
#include <vector>

#include "../common/bernoulli_flow.hpp"

namespace vfsim::laws {

struct BernoulliFixedSeparationParameters {
    double p_sub = 0;      ///< subglottal pressure p_sub (Pa)
    double p_sup = 0;      ///< supraglottal (= separation) pressure p_sup (Pa), when p_sup_from is empty
    double rho_air = 1.2;  ///< air density ρ (kg/m³)
    std::string separation_point =
        "separation-sup";              ///< named mesh point; the flow separates there or at the minimum upstream of it
    std::string p_sup_from;            ///< signal giving p_sup (empty: the constant)
    std::string p_sup_impedance_from;  ///< signal giving Z of p_sup = P_b + Z q (empty: none)
    ChannelParameters channel;         ///< the symmetric channel
};

class BernoulliFixedSeparation final : public BernoulliFlow, public PressureDerivative {
public:
    /// Throws vfsim::Error for non-finite pressures, ρ ≤ 0 or an empty point name.
    explicit BernoulliFixedSeparation(const BernoulliFixedSeparationParameters& p);

    /// Status::inadmissible for non-finite coordinates, Status::failed before setup(), for a
    /// coordinate count that does not match it or when A_{i_eff} ≤ 0 (only possible with A_lb ≤ 0).
    Status solve(const std::vector<Vec3>& x, double p_sup, FlowSolution& out) const noexcept override;
    using BernoulliFlow::solve;
    /// ∂p/∂x (Pa/m) of the hard minimum (BernoulliFlow::hard_minimum_derivative).
    Status pressure_derivative(const CouplingStep& in, std::vector<PressureSensitivity>& out) noexcept override {
        return hard_minimum_derivative(in, out);
    }

    /// Index of the named separation node i_sep in the surface (valid after setup()); the node
    /// where the flow actually separates, i_eff ≤ i_sep, is FlowSolution::i_sep of solve().
    int separation_index() const { return static_cast<int>(i_sep_); }

private:
    /// Finds `separation_point` among the surface's named points; throws vfsim::Error listing
    /// the named points of the surface when it is not one of them.
    void setup_separation(const CouplingSurface& s) override;

    BernoulliFixedSeparationParameters par_;
    std::size_t i_sep_ = 0;
};

}  // namespace vfsim::laws
