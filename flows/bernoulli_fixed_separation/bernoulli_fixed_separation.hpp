#pragma once
/// @file bernoulli_fixed_separation.hpp
/// Quasi-steady Bernoulli flow that separates at a fixed, named mesh point.
///
/// Physics. The glottal channel between the fold and its symmetry plane y = Y_mid is sampled at
/// the N surface nodes, in streamwise order i = 0 … N−1, at their current heights y_i (m). The
/// "area" of the 2D channel is its full width (both folds, m). The flow separates at the node
/// i_sep of the named mesh point `separation_point` (e.g. the physical point "separation-sup"
/// of the M5 geometry, the superior edge of the medial surface), wherever the minimum is:
///
///     A_i   = max(2 (Y_mid − y_i), A_lb)         clamped width (m), A_lb = area floor
///     A_sep = A_{i_sep}                          width at the separation point (m)
///     q     = sign(Δp) sqrt(2|Δp|/ρ) A_sep,      Δp = p_sub − p_sup    (m²/s, per unit depth)
///     p_i   = p_sub − ½ ρ q² / A_i²              for i < i_sep          (Pa)
///     p_i   = p_sup                              for i ≥ i_sep (the separation node included)
///
/// Symbols: p_sub subglottal and p_sup supraglottal pressure (Pa), ρ = ρ_air (kg/m³). The
/// subglottal area is infinite and the jet leaves the separation point at p_sup, so for Δp ≥ 0
/// Bernoulli p_i + ½ρ(q/A_i)² = p_sub holds upstream and p_i = p_sub − Δp A_sep²/A_i². Where
/// the channel upstream of the separation point is narrower than A_sep, the pressure there is
/// below p_sup (suction), as in any fixed-separation model. The flow has no state.
///
/// Difference to bernoulli_separation: that model moves the separation point with the
/// geometry (A ≈ r_sep·A_min downstream of the minimum); this one keeps it at one mesh node.
#include <cstddef>
#include <string>
#include <vector>

#include <vfsim/flow.hpp>

namespace vfsim::laws {

struct BernoulliFixedSeparationParameters {
    double p_sub = 0;      ///< subglottal pressure p_sub (Pa)
    double p_sup = 0;      ///< supraglottal (= separation) pressure p_sup (Pa)
    double rho_air = 1.2;  ///< air density ρ (kg/m³)
    std::string separation_point = "separation-sup";  ///< named mesh point where the flow separates
};

class BernoulliFixedSeparation final : public Flow {
public:
    /// Throws vfsim::Error for non-finite pressures, ρ ≤ 0 or an empty point name.
    explicit BernoulliFixedSeparation(const BernoulliFixedSeparationParameters& p);

    /// Finds `separation_point` among FlowGeometry::named_points; throws vfsim::Error listing
    /// the named points of the chain when it is not one of them, and for an empty chain or a
    /// non-finite Y_mid / A_lb.
    void setup(const FlowGeometry& g) override;

    /// Status::inadmissible for non-finite coordinates, Status::failed before setup(), for a
    /// coordinate count that does not match it or when A_sep ≤ 0 (only possible with A_lb ≤ 0).
    Status evaluate(const std::vector<Vec2>& x, FlowResult& out) const noexcept override;

    /// Index of the separation node in the chain (valid after setup()).
    int separation_index() const { return static_cast<int>(i_sep_); }

private:
    BernoulliFixedSeparationParameters par_;
    std::size_t n_nodes_ = 0, i_sep_ = 0;
    double y_mid_ = 0, area_floor_ = 0;
    bool ready_ = false;
};

}  // namespace vfsim::laws
