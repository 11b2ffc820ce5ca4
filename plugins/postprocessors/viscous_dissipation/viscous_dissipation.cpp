// Viscous dissipation rate, physics-spec §7.6 (written out in viscous_dissipation.hpp):
//   w = σ_v : ε̇ (W/m³) per cell; visc_diss_<region>_mean_w_m3 = trapezoid-rule time average
//   ∫ w̄ dt / (t_last − t_first) over W_A of the area-weighted region average w̄;
//   viscous_dissipation_mean_w_m3 = per-cell arithmetic mean over W_A.
#include "viscous_dissipation.hpp"

#include <limits>

#include <vfsim/error.hpp>

namespace vfsim::post {

double dissipation_rate_voigt(const double* s, const double* e) {
    return s[0] * e[0] + s[1] * e[1] + s[2] * e[2] + 2.0 * (s[3] * e[3] + s[4] * e[4] + s[5] * e[5]);
}

double dissipation_rate(const Mat3& sigma_v, const Mat3& strain_rate) {
    double s[6], e[6];
    to_voigt(sigma_v, s);
    to_voigt(strain_rate, e);
    return dissipation_rate_voigt(s, e);
}

ViscousDissipation::ViscousDissipation(std::string region) : region_(std::move(region)) {
    if (region_.empty()) throw Error("viscous_dissipation: 'region' must name a region of the mesh");
}

void ViscousDissipation::observe(const StepView& s, double*) {
    if (s.step() == 0) {
        cells_ = find_region(s, region_, "viscous_dissipation");
        w_.assign(static_cast<size_t>(s.num_cells()), 0.0);
        cell_sum_.assign(static_cast<size_t>(s.num_cells()), 0.0);
        region_mean_ = TrapezoidMean{};
    }
    if (!in_window(s)) return;
    const double* sv = cell_tensors(s, CellTensor::viscous_stress, sv_);
    const double* rate = cell_tensors(s, CellTensor::strain_rate, rate_);
    for (int c = 0, nc = s.num_cells(); c < nc; ++c) {
        w_[c] = dissipation_rate_voigt(sv + 6 * c, rate + 6 * c);
        cell_sum_[c] += w_[c];
    }
    region_mean_.add(s.time(), cells_.average(w_));
}

void ViscousDissipation::finish(Results& r) {
    r.scalar("visc_diss_" + region_ + "_mean_w_m3", region_mean_.mean());
    const long n = region_mean_.count();
    std::vector<double> mean(cell_sum_.size(), std::numeric_limits<double>::quiet_NaN());
    if (n > 0)
        for (size_t c = 0; c < mean.size(); ++c) mean[c] = cell_sum_[c] / static_cast<double>(n);
    r.cell_field("viscous_dissipation_mean_w_m3", mean);
}

std::string ViscousDissipation::save_state() const {
    StateWriter w("viscous_dissipation/1");
    cells_.save(w);
    w.vec(cell_sum_);
    region_mean_.save(w);
    return w.bytes();
}

void ViscousDissipation::load_state(const std::string& state) {
    StateReader r(state, "viscous_dissipation/1", "viscous_dissipation");
    cells_.load(r);
    cell_sum_ = r.vec<double>();
    region_mean_.load(r);
    r.done();
    w_.assign(cell_sum_.size(), 0.0);
}

}  // namespace vfsim::post
