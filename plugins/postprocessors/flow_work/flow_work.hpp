#pragma once
/// @file flow_work.hpp
/// Work transfer from the flow to the fold, and its balance against the viscous dissipation
/// (models spec §5: FluidTractionPowerDensity, TransferWorkbyVelocity, ViscousDissipationRate,
/// and the energy balance it recommends as their test).
///
/// At every level n (2D: per unit depth, so W/m and J/m; in 3D the same keys are W and J):
///
///     P_f(t_n) = −Σ ∫_Γ p n·u̇ ds      flow power on the fold, from the view's
///                                      pressure_power(): the couplings' nodal pressures of the
///                                      level on the current surface, P1 as the solve loads them
///     D(t_n)   = Σ_c A_c σ_v : ε̇       viscous dissipation rate of the whole body
///
/// Over the window W_A = {n ≥ ⌊N_t/2⌋} (window.hpp), with cycles marked by the upward crossings
/// of the signal `flow_rate` (default the glottal flow rate q) through its W_A mean, linearly
/// interpolated between samples, and the trapezoid rule for ∫ dt:
///
///     flow_power_mean_w_m                = ∫_{W_A} P_f dt / (t_last − t_first)
///     flow_work_per_cycle_j_m            = ∫_{t_1}^{t_K} P_f dt / (K − 1)
///     viscous_dissipation_per_cycle_j_m  = ∫_{t_1}^{t_K} D dt / (K − 1)
///     flow_work_dissipated_fraction      = the ratio of the two (1)
///     flow_work_cycles                   = K − 1, the whole cycles between the first and
///                                          the last crossing t_1 < … < t_K
///
/// Over whole cycles of a steady oscillation the elastic, kinetic and contact energies return
/// to their values, so the flow's work per cycle is what the dissipation takes; the fraction is
/// 1 up to the time discretisation (the one-step pressure lag, Newmark) and to damping outside
/// σ_v (a body law such as Rayleigh's α·M, a damped contact law), which D does not contain.
/// Fewer than two crossings: the per-cycle keys are NaN. Columns of timeseries.csv:
/// flow_power_w_m and viscous_power_w_m. Memory: four doubles per sample of W_A.
#include <string>
#include <vector>

#include <vfsim/postprocessor.hpp>

#include "../common/window.hpp"

namespace vfsim::post {

/// Σ_c A_c σ_v : ε̇ over every cell of the view (W per unit depth in 2D, W in 3D).
double body_dissipation_rate(const StepView& s);

/// The per-cycle integrals of two sampled rates over the whole cycles of a marker signal.
struct CycleIntegrals {
    int cycles = 0;       ///< K − 1 (0: fewer than two crossings)
    double t_first = 0;   ///< t_1 (s)
    double t_last = 0;    ///< t_K (s)
    double a = 0, b = 0;  ///< ∫_{t_1}^{t_K} of the rates a and b (trapezoid; rate unit · s)
};
/// Upward crossings of `marker` through its mean, linearly interpolated; the integrals of `a`
/// and `b` between the first and the last (trapezoid rule on the samples, linear
/// interpolation at the ends). All vectors are samples at the times t (increasing).
CycleIntegrals integrate_whole_cycles(const std::vector<double>& t, const std::vector<double>& marker,
                                      const std::vector<double>& a, const std::vector<double>& b);

class FlowWork final : public Postprocessor {
public:
    /// `flow_rate`: the signal whose upward crossings through its mean mark the cycles.
    explicit FlowWork(std::string flow_rate);
    void setup(const RunSetup& s) override;
    /// flow_power_w_m, viscous_power_w_m.
    std::vector<std::string> columns() const override { return {"flow_power_w_m", "viscous_power_w_m"}; }
    void observe(const StepView& s, double* row) override;
    void finish(Results& r) override;
    /// Checkpoint state: the window's samples and the power mean, doubles bit for bit.
    std::string save_state() const override;
    void load_state(const std::string& state) override;

private:
    std::string flow_rate_;
    int slot_ = -1;
    TrapezoidMean power_mean_;
    std::vector<double> t_, q_, power_, dissipation_;  ///< samples of W_A
};

}  // namespace vfsim::post
