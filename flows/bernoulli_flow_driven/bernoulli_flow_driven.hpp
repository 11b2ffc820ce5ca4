#pragma once
/// @file bernoulli_flow_driven.hpp
/// Quasi-steady Bernoulli flow driven by a prescribed flow rate instead of a subglottal
/// pressure (models spec §2.3, femvf `BernoulliFlowFixedSep`), with the area-ratio separation
/// of bernoulli_separation (physics-spec §4). Use: flow-controlled runs, like excised-larynx
/// set-ups with a flow source.
///
/// Physics. With the channel's safe widths A_i = max(2 (Y_mid − y_i), A_lb) (m), streamwise:
///
///     A_min = min_i A_i,   A_sep = r_sep A_min,   i_sep = argmin_{i ≥ i_min} |A_i − A_sep|
///     q     = q_sub                                     prescribed (m²/s, per unit depth)
///     Δp    = sign(q) ½ρ q² / A_sep²                    the pressure drop that drives q (Pa)
///     p_sub = p_sup + Δp                                implied subglottal pressure (Pa), a signal
///     p_i   = p_sub − ½ρ q² / A_i²   (i < i_sep),   p_i = p_sup   (i ≥ i_sep)
///
/// so that bernoulli_separation at that p_sub gives back the same q and p (to round-off):
/// p_i − p_sup = ½ρq²(A_sep⁻² − A_i⁻²) upstream. The glottis cannot close on the source: as
/// the channel narrows to the floor A_lb, p_sub grows like ½ρq²/(r_sep A_lb)² (a stiff flow
/// source). Symbols as in bernoulli_separation; p_sup a constant or a signal (`p_sup_from`).
/// Signals: glottal_width_m, flow_rate_m2_s (= q_sub at every level after the static one)
/// and subglottal_pressure_pa (p_sub). No state.
#include <cstddef>
#include <string>
#include <vector>

#include "../common/bernoulli_flow.hpp"

namespace vfsim::laws {

struct BernoulliFlowDrivenParameters {
    double q_sub = 0;           ///< prescribed flow rate q (m²/s, per unit depth)
    double p_sup = 0;           ///< supraglottal (= separation) pressure p_sup (Pa), when p_sup_from is empty
    double r_sep = 1.2;         ///< separation area ratio r_sep ≥ 1 (1)
    double rho_air = 1.2;       ///< air density ρ (kg/m³)
    std::string p_sup_from;     ///< signal giving p_sup (empty: the constant)
    ChannelParameters channel;  ///< the symmetric channel
};

class BernoulliFlowDriven final : public BernoulliFlow {
public:
    /// Throws vfsim::Error for a non-finite q_sub or p_sup, r_sep < 1 or ρ ≤ 0.
    explicit BernoulliFlowDriven(const BernoulliFlowDrivenParameters& p);

    /// The Bernoulli flow's signals and subglottal_pressure_pa (Pa).
    SignalList signals() const override;
    /// As BernoulliFlow::start, with p_sub = p_sup at the static level (no flow yet).
    Status start(const CouplingStep& in, CouplingOutput& out) noexcept override;
    /// As BernoulliFlow::evaluate, and the implied p_sub as the third signal.
    Status evaluate(const CouplingStep& in, CouplingOutput& out) noexcept override;

    /// Status::inadmissible for non-finite coordinates or p_sup, Status::failed before
    /// setup(), for a coordinate count that does not match it or when A_min ≤ 0.
    Status solve(const std::vector<Vec3>& x, double p_sup, FlowSolution& out) const noexcept override;
    using BernoulliFlow::solve;

    /// The implied subglottal pressure p_sub (Pa) of a solution with supraglottal pressure p_sup.
    double subglottal_pressure(const FlowSolution& s, double p_sup) const noexcept;

private:
    BernoulliFlowDrivenParameters par_;
    FlowSolution work_;  ///< sized at the first evaluation, reused
};

}  // namespace vfsim::laws
