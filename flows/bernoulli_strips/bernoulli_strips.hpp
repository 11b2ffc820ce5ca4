#pragma once
/// @file bernoulli_strips.hpp
/// Quasi-steady Bernoulli flow on an extruded 3D fold: one independent 2D channel ("strip") per
/// node plane of the flow surface, physics-spec-3d-growth.md A6 and A10.
///
/// Physics. The surface nodes are grouped into the NZ + 1 strips of strip_layout.hpp (one per
/// node plane z_j, the two end planes included, streamwise order per strip). Each strip is a
/// unit-depth 2D channel solved exactly as the 2D flow of the chosen `variant` (the area-ratio
/// separation of bernoulli_separation.hpp, or the fixed named point of
/// bernoulli_fixed_separation.hpp) from the current y of its own nodes only: there is no flow,
/// pressure or z-velocity coupling between strips. Shared by all strips: p_sub, p_sup, ρ_air,
/// r_sep, the symmetry plane Y_mid = y_max + half_gap (y_max of the whole fold), Y_c and A_lb.
///
///     q_j        flow rate per unit depth of strip j (m²/s), signal flow_rate_strip<j>_m2_s
///     gw_j       min_i 2(Y_mid − y_{j,i}) of strip j, unclamped (m), glottal_width_strip<j>_m
///     q̄          [½q_0 + q_1 + … + q_{NZ−1} + ½q_NZ]/NZ (m²/s), signal flow_rate_m2_s
///     gw         min_j gw_j, the global minimum width (m), signal glottal_width_m
///     p_{j,i}    the strip's nodal pressure (Pa), applied to that surface node; inside a
///                lateral triangle the kernel's P1 interpolation makes it linear in z
///
/// The end strips lie on clamped planes: their q is constant (sqrt(2Δp/ρ) r_sep·2(Y_mid − y_max)
/// for the area-ratio variant) and enters q̄ with weight ½ and caps gw. Per-strip signals are
/// declared at construction, so the deck gives the number of node planes (`planes` = NZ + 1);
/// setup() refuses a surface with another count. On a 2D mesh the surface is the single strip
/// of the plane z = 0 (planes = 1), ordered by the same greedy rule: the 2D flow itself.
/// The pressure derivative (vfsim::PressureDerivative) is the strips' own, side by side.
#include <memory>
#include <string>
#include <vector>

#include "../common/bernoulli_flow.hpp"
#include "strip_layout.hpp"

namespace vfsim::laws {

struct BernoulliStripsParameters {
    std::string variant = "separation";               ///< "separation" (area ratio) or "fixed_separation"
    double p_sub = 0;                                 ///< subglottal pressure (Pa)
    double p_sup = 0;                                 ///< supraglottal pressure (Pa), when p_sup_from is empty
    double r_sep = 1.2;                               ///< separation area ratio (1), variant "separation"
    double rho_air = 1.2;                             ///< air density (kg/m³)
    std::string separation_point = "separation-sup";  ///< named point per strip, variant "fixed_separation"
    std::string p_sup_from;                           ///< signal giving p_sup (empty: the constant)
    int planes = 16;                                  ///< node planes = strips = NZ + 1
    ChannelParameters channel;                        ///< the symmetric channel shared by the strips
};

class BernoulliStrips final : public Coupling, public PressureDerivative {
public:
    /// Throws vfsim::Error for an unknown variant, planes < 1 or what the 2D flow refuses.
    explicit BernoulliStrips(const BernoulliStripsParameters& p);

    SignalList signals() const override;
    SignalList constants() const override { return SymmetricChannel::constants(); }
    std::vector<std::string> input_signals() const override;
    SurfaceOrder surface_order() const override { return SurfaceOrder::none; }

    /// Builds the strips (throws vfsim::Error for a plane count other than
    /// `planes` or unequal strips), sets up every strip's channel and writes Y_mid, Y_c, A_lb,
    /// the prephonatory gap (min over all strips, static state), NZ + 1 and N into r.
    void setup(const CouplingSurface& s, Results& r) override;
    Status start(const CouplingStep& in, CouplingOutput& out) noexcept override;
    Status evaluate(const CouplingStep& in, CouplingOutput& out) noexcept override;
    /// Each strip's derivative (bernoulli_flow.hpp) on its own nodes; no entry couples strips.
    Status pressure_derivative(const CouplingStep& in, std::vector<PressureSensitivity>& out) noexcept override;

    const StripLayout& layout() const { return layout_; }
    /// Flow rate q_j of each strip at the last evaluate() (m²/s).
    const std::vector<double>& strip_flow_rates() const { return q_; }
    const BernoulliFlow& strip_flow(int j) const { return *flows_[j]; }

private:
    /// gw_j of every strip (into gw_) for the surface positions x; returns min_j gw_j.
    double widths(const std::vector<Vec3>& x) noexcept;

    BernoulliStripsParameters par_;
    std::vector<std::unique_ptr<BernoulliFlow>> flows_;  ///< one 2D flow per strip
    StripLayout layout_;
    std::vector<std::vector<Vec3>> x_strip_;  ///< per strip, its current positions (work buffers)
    std::vector<double> q_, gw_;
    FlowSolution work_;
    bool ready_ = false;
};

}  // namespace vfsim::laws
