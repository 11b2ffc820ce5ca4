// von Mises stress of the total Cauchy stress, physics-spec §7.5 (written out in von_mises.hpp):
//   σ = σ_el + σ_v (3×3), σ_vm = sqrt(3/2 σ_dev:σ_dev) (Pa);
//   vm_<region>_mean_pa = arithmetic mean over W_A of the area-weighted region average;
//   von_mises_mean_pa   = per-cell arithmetic mean over W_A.
#include "von_mises.hpp"

#include <cmath>
#include <limits>

#include <vfsim/error.hpp>

#include "../common/stress.hpp"

namespace vfsim::post {

// The differences of the normal stresses, not σ − (tr σ/3) I: no cancellation against a large
// hydrostatic part.
double von_mises_voigt(const double* s) {
    const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
    return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

double von_mises(const Mat3& sigma) {
    double s[6];
    to_voigt(sigma, s);
    return von_mises_voigt(s);
}

VonMises::VonMises(std::string region) : region_(std::move(region)) {
    if (region_.empty()) throw Error("von_mises: 'region' must name a region of the mesh");
}

void VonMises::observe(const StepView& s, double*) {
    if (s.step() == 0) {
        cells_ = find_region(s, region_, "von_mises");
        vm_.assign(static_cast<size_t>(s.num_cells()), 0.0);
        cell_sum_.assign(static_cast<size_t>(s.num_cells()), 0.0);
        region_sum_ = 0;
        samples_ = 0;
    }
    if (!in_window(s)) return;
    const double* el = cell_tensors(s, CellTensor::elastic_cauchy_stress, el_);
    const double* v = cell_tensors(s, CellTensor::viscous_stress, v_);
    for (int c = 0, nc = s.num_cells(); c < nc; ++c) {
        double sigma[6];
        total_stress_voigt(el, v, c, sigma);
        vm_[c] = von_mises_voigt(sigma);
        cell_sum_[c] += vm_[c];
    }
    region_sum_ += cells_.average(vm_);
    ++samples_;
}

void VonMises::finish(Results& r) {
    const double n = samples_ > 0 ? static_cast<double>(samples_) : std::numeric_limits<double>::quiet_NaN();
    r.scalar("vm_" + region_ + "_mean_pa", region_sum_ / n);
    std::vector<double> mean(cell_sum_.size());
    for (size_t c = 0; c < mean.size(); ++c) mean[c] = cell_sum_[c] / n;
    r.cell_field("von_mises_mean_pa", mean);
}

std::string VonMises::save_state() const {
    StateWriter w("von_mises/1");
    cells_.save(w);
    w.vec(cell_sum_);
    w.pod(region_sum_);
    w.pod(samples_);
    return w.bytes();
}

void VonMises::load_state(const std::string& state) {
    StateReader r(state, "von_mises/1", "von_mises");
    cells_.load(r);
    cell_sum_ = r.vec<double>();
    region_sum_ = r.pod<double>();
    samples_ = r.pod<long>();
    r.done();
    vm_.assign(cell_sum_.size(), 0.0);
}

}  // namespace vfsim::post
