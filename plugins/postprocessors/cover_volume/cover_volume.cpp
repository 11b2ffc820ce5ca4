// Region volume and mass of the static state, physics-spec §7.8 (written out in cover_volume.hpp):
//   <region>_volume_m2 = Σ A_c J_c (m²), change vs Σ A_c (%), fraction of Σ_all A_c J_c (%),
//   <region>_mass_kg_per_m = Σ ρ_c A_c, total_mass_kg_per_m = Σ_all ρ_c A_c (kg/m); step 0 only.
#include "cover_volume.hpp"

#include <limits>

#include <vfsim/error.hpp>

#include "../common/window.hpp"

namespace vfsim::post {

CoverVolume::CoverVolume(std::string region) : region_(std::move(region)) {
    if (region_.empty()) throw Error("cover_volume: 'region' must name a region of the mesh");
}

void CoverVolume::observe(const StepView& s, double*) {
    if (s.step() != 0) return;
    const RegionCells cells = find_region(s, region_, "cover_volume");  // throws if empty
    ref_area_ = cells.total_area;
    volume_ = total_volume_ = mass_ = total_mass_ = 0;
    for (int c = 0, nc = s.num_cells(); c < nc; ++c) {
        const double A = s.cell_measure(c);
        // 2D: the in-plane J (F_zz = 1 anyway); 3D: det F, the measures being volumes (m³)
        const Mat3 F = s.deformation_gradient(c);
        const double J = s.dim() == 3 ? F.determinant() : F.topLeftCorner<2, 2>().determinant();
        const double m = s.density(c) * A;
        total_volume_ += A * J;
        total_mass_ += m;
        if (s.cell_region(c) == region_) {
            volume_ += A * J;
            mass_ += m;
        }
    }
    seen_ = true;
}

void CoverVolume::finish(Results& r) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    r.scalar(region_ + "_volume_m2", seen_ ? volume_ : nan);
    r.scalar(region_ + "_volume_change_percent", seen_ ? 100 * (volume_ - ref_area_) / ref_area_ : nan);
    r.scalar(region_ + "_volume_fraction_percent", seen_ ? 100 * volume_ / total_volume_ : nan);
    r.scalar(region_ + "_mass_kg_per_m", seen_ ? mass_ : nan);
    r.scalar("total_mass_kg_per_m", seen_ ? total_mass_ : nan);
}

std::string CoverVolume::save_state() const {
    StateWriter w("cover_volume/1");
    w.pod(seen_);
    w.pod(ref_area_), w.pod(volume_), w.pod(total_volume_), w.pod(mass_), w.pod(total_mass_);
    return w.bytes();
}

void CoverVolume::load_state(const std::string& state) {
    StateReader r(state, "cover_volume/1", "cover_volume");
    seen_ = r.pod<bool>();
    ref_area_ = r.pod<double>(), volume_ = r.pod<double>(), total_volume_ = r.pod<double>();
    mass_ = r.pod<double>(), total_mass_ = r.pod<double>();
    r.done();
}

}  // namespace vfsim::post
