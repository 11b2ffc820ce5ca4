#pragma once
/// @file cover_volume.hpp
/// Volume (area per unit depth) and mass of a region in the static state, physics-spec §7.8.
///
/// From the static equilibrium u⁰ alone (step 0, t = 0), with A_c the reference cell area
/// (m²), J_c = det of the in-plane 2×2 block of F (1) and ρ_c the density the view reports
/// (kg/m³, the one in the inertia):
///
///     <region>_volume_m2               = Σ_{c∈region} A_c J_c                      (m²)
///     <region>_volume_change_percent   = 100 (Σ A_c J_c − Σ A_c) / Σ A_c           (%)
///     <region>_volume_fraction_percent = 100 Σ_{c∈region} A_c J_c / Σ_{all} A_c J_c (%)
///     <region>_mass_kg_per_m           = Σ_{c∈region} ρ_c A_c                      (kg/m)
///     total_mass_kg_per_m              = Σ_{all} ρ_c A_c                           (kg/m)
///
/// The volume change is relative to the region's own reference area (at v = 1 the static state
/// is unloaded, so this is the spec's change relative to vol_cover(v = 1)). No time window:
/// later levels are ignored.
#include <string>

#include <vfsim/postprocessor.hpp>

namespace vfsim::post {

class CoverVolume final : public Postprocessor {
public:
    /// `region`: the region measured (e.g. "cover").
    explicit CoverVolume(std::string region);
    void observe(const StepView& s, double* row) override;
    void finish(Results& r) override;
    /// Checkpoint state: every member observe() accumulates, doubles bit for bit (state.hpp).
    std::string save_state() const override;
    void load_state(const std::string& state) override;

private:
    std::string region_;
    bool seen_ = false;
    double ref_area_ = 0;      ///< Σ_region A_c (m²)
    double volume_ = 0;        ///< Σ_region A_c J_c (m²)
    double total_volume_ = 0;  ///< Σ_all A_c J_c (m²)
    double mass_ = 0;          ///< Σ_region ρ_c A_c (kg/m)
    double total_mass_ = 0;    ///< Σ_all ρ_c A_c (kg/m)
};

}  // namespace vfsim::post
