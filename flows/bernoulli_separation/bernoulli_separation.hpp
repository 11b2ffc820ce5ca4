#pragma once
/// @file bernoulli_separation.hpp
/// Quasi-steady Bernoulli flow with separation at an area ratio, physics-spec §4 (as coded).
///
/// Physics. The glottal channel between the fold and its symmetry plane y = Y_mid is sampled at
/// the N surface nodes, in streamwise order i = 0 … N−1, at their current heights y_i (m).
/// The "area" of the 2D channel is its full width (both folds, m):
///
///     A_i^raw = 2 (Y_mid − y_i)                  raw width (uses Y_mid, not the contact plane)
///     A_i     = max(A_i^raw, A_lb)               safe width, A_lb = area floor (m)
///     A_min   = min_i A_i,  i_min = first index attaining it (exact equality)
///     A_sep   = r_sep A_min                      separation width (m)
///     i_sep   = argmin_{i ≥ i_min} |A_i − A_sep| (first index on ties; i_min is a candidate)
///     q       = sign(Δp) sqrt(2|Δp|/ρ) A_sep,    Δp = p_sub − p_sup   (m²/s, per unit depth)
///     p_i     = p_sub − ½ ρ q² / A_i²            for i < i_sep        (Pa)
///     p_i     = p_sup                            for i ≥ i_sep (the separation node included)
///
/// Symbols: p_sub subglottal and p_sup supraglottal pressure (Pa; a constant or a signal of
/// another coupling, bernoulli_flow.hpp), ρ = ρ_air (kg/m³), r_sep separation area ratio (1);
/// Y_mid and A_lb come from the symmetric channel (channel.hpp). The subglottal area is infinite (1/A_sub² = 0) and the
/// separation pressure is p_sup. Upstream of separation, for Δp ≥ 0, p_i + ½ρ(q/A_i)² = p_sub
/// (Bernoulli) and p_i = p_sub − Δp r_sep² A_min²/A_i²; at the minimum p = (1 − r_sep²) p_sub
/// when p_sup = 0. No smoothing of any kind. The flow has no state: (q, p) is an explicit
/// function of the current node positions.
#include <cstddef>
#include <string>
#include <vector>

#include "../common/bernoulli_flow.hpp"

namespace vfsim::laws {

struct BernoulliSeparationParameters {
    double p_sub = 0;                  ///< subglottal pressure p_sub (Pa)
    double p_sup = 0;                  ///< supraglottal (= separation) pressure p_sup (Pa), when p_sup_from is empty
    double r_sep = 1.2;                ///< separation area ratio r_sep ≥ 1 (1)
    double rho_air = 1.2;              ///< air density ρ (kg/m³)
    std::string p_sup_from;            ///< signal giving p_sup (empty: the constant)
    std::string p_sup_impedance_from;  ///< signal giving Z of p_sup = P_b + Z q (empty: none)
    ChannelParameters channel;         ///< the symmetric channel
};

/// q = sign(Δp) sqrt(2|Δp|/ρ) A_sep (m²/s).
double flow_rate(double p_sub, double p_sup, double rho_air, double A_sep);

/// The separation node of the area-ratio rule: the first index i ≥ i_min whose width A_i (m)
/// is closest to A_sep (m); i_min is a candidate. Shared with bernoulli_flow_driven.
std::size_t area_ratio_separation(const std::vector<double>& area, std::size_t i_min, double A_sep);

class BernoulliSeparation final : public BernoulliFlow, public PressureDerivative {
public:
    /// Throws vfsim::Error for non-finite pressures, r_sep < 1 or ρ ≤ 0.
    explicit BernoulliSeparation(const BernoulliSeparationParameters& p);

    /// Returns Status::inadmissible for non-finite coordinates, Status::failed before setup(),
    /// for a coordinate count that does not match it or when A_min ≤ 0 (possible only with
    /// A_lb ≤ 0), and fills every field of `out` on success.
    Status solve(const std::vector<Vec3>& x, double p_sup, FlowSolution& out) const noexcept override;
    using BernoulliFlow::solve;
    /// ∂p/∂x (Pa/m) of the hard minimum (BernoulliFlow::hard_minimum_derivative).
    Status pressure_derivative(const CouplingStep& in, std::vector<PressureSensitivity>& out) noexcept override {
        return hard_minimum_derivative(in, out);
    }

private:
    BernoulliSeparationParameters par_;
};

}  // namespace vfsim::laws
