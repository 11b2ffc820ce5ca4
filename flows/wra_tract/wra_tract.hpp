#pragma once
/// @file wra_tract.hpp
/// The vocal tract as a coupling (vfsim/coupling.hpp): a wave-reflection analog (wra_tube.hpp)
/// driven by the glottal flow rate of a flow coupling, publishing the supraglottal pressure
/// that flow uses downstream, and the pressures at and beyond the lips. It loads no surface.
///
/// Depth factor (physics-spec-models appendix item 4): a 2D flow publishes q per unit depth
/// (m²/s); the tract is a 1D duct of cross-sections A_k (m²) and needs a volume velocity,
///     U_g = depth · q      (m³/s),  depth = L_VF = 0.02 m by default (the SPL's L_VF),
/// so the pressure the tract returns is a real pressure (Pa) and the input impedance the flow
/// sees per unit depth is Z = depth · Z_0 = depth · ρc/A_0 (Pa·s/m²).
///
/// Time step: N = 2L/(cΔt) must be an even integer (spec §3.1); setup() refuses any other
/// combination of `length`, `sound_speed` and `[time] dt`, with the numbers and the nearest
/// lengths that would work.
///
/// Signals (per level):
///   tract_p_glottis_pa       p_g, the pressure at the glottal end (the supraglottal pressure)
///   tract_p_back_pa          P_b of the NEXT level, p_g(next) = Z_0 U_g(next) + P_b: a flow
///                            with p_sup_from = this and p_sup_impedance_from =
///                            tract_impedance_pa_s_m2 solves the tract's load implicitly
///   tract_impedance_pa_s_m2  depth · Z_0 (Pa·s/m², constant)
///   tract_p_lips_pa          p_L, the pressure at the lip end of the last section
///   tract_u_lips_m3_s        U_L, the lip volume velocity
///   tract_p_radiated_pa      p_r = ρ/(2π r) · dU_L/dt at `distance` r on the axis (a piston in
///                            an infinite baffle, as the spl postprocessor's far field;
///                            dU_L/dt by the backward difference, half a step late)
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <vfsim/coupling.hpp>

#include "wra_tube.hpp"

namespace vfsim::acoustics {

enum class AreaFunction { uniform, story_neutral, table };

struct TractParameters {
    std::string flow_rate = "flow_rate_m2_s";  ///< signal of the glottal flow rate per unit depth q (m²/s)
    double depth = 0.02;                       ///< depth factor (m): U_g = depth · q
    double length = 0.1715;                    ///< L (m)
    double sound_speed = 343;                  ///< c (m/s)
    double rho = 1.2;                          ///< ρ (kg/m³)
    AreaFunction area = AreaFunction::story_neutral;
    double area_m2 = 3e-4;                    ///< uniform tube's area (m²)
    std::vector<double> table_x, table_area;  ///< table: distance from the glottis (m), area (m²)
    double loss = 1;                          ///< γ per section traversal
    LipLoad lips = LipLoad::rl;
    double lip_prewarp_hz = 0;  ///< pre-warping frequency of the R–L lips (Hz; 0: the reference's bilinear form)
    double distance = 1.0;      ///< r of the radiated pressure (m)
};

/// Reads an area table: CSV lines "x_m,area_m2" (distance from the glottis in m, area in m²),
/// '#' comments and one optional header line; x strictly increasing, x ≥ 0, areas > 0, at least
/// 2 rows. Throws vfsim::Error naming the key `key`, the file and the line.
void read_area_table(const std::string& file, const std::string& key, std::vector<double>& x,
                     std::vector<double>& area);

/// Why N = 2L/(cΔt) is not an even integer (with the numbers and two lengths that work), or
/// "" when it is.
std::string section_count_refusal(double length, double sound_speed, double dt);
/// N = 2L/(cΔt) as an even integer, or vfsim::Error with the numbers.
int section_count(double length, double sound_speed, double dt);

class WraTract final : public Coupling, public TimeStepCheck {
public:
    explicit WraTract(TractParameters p);

    /// The section count for the run's Δt (the kernel asks while it builds the model, so
    /// `vfsim check` refuses an impossible length at its deck line); blames `length`.
    TimeStepRefusal check_time_step(double dt) const noexcept override;

    SignalList signals() const override;
    SignalList constants() const override;
    std::vector<std::string> input_signals() const override { return {par_.flow_rate}; }
    bool loads_surface() const override { return false; }

    /// Builds the tube for the run's Δt (s.dt); writes the constants tract_sections and
    /// tract_length_m. Throws vfsim::Error on an impossible N.
    void setup(const CouplingSurface& s, Results& r) override;
    Status start(const CouplingStep& in, CouplingOutput& out) noexcept override;
    Status evaluate(const CouplingStep& in, CouplingOutput& out) noexcept override;
    void commit() noexcept override;
    void discard() noexcept override;
    std::string save_state() const override;
    void load_state(const std::string& state) override;

    const WraTube& tube() const { return *tube_; }
    /// The areas of the N sections (m²) after setup().
    const std::vector<double>& areas() const { return areas_; }

private:
    void publish(const WraTube& t, double u_lips_prev, double dt, double* out) const;
    TractParameters par_;
    std::vector<double> areas_;
    std::optional<WraTube> tube_, trial_;
    double dt_ = 0;
    double u_lips_prev_ = 0, trial_u_prev_ = 0;  ///< U_L of the previous level (m³/s)
};

}  // namespace vfsim::acoustics
