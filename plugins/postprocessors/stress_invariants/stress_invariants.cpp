// Invariants of the total Cauchy stress σ = σ_el + σ_v and the hydrostatic pressure −tr σ/3,
// means over W_A per cell and per region (definitions in stress_invariants.hpp; models spec §5).
#include "stress_invariants.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <vfsim/error.hpp>

#include "../common/stress.hpp"

namespace vfsim::post {

StressInvariantsMeasure::StressInvariantsMeasure(std::string region) : region_(std::move(region)) {
    if (region_.empty()) throw Error("stress_invariants: 'region' must name a region of the mesh");
}

void StressInvariantsMeasure::observe(const StepView& s, double*) {
    if (s.step() == 0) {
        cells_ = find_region(s, region_, "stress_invariants");
        for (auto& v : sum_) v.assign(static_cast<size_t>(s.num_cells()), 0.0);
        max_ph_ = -std::numeric_limits<double>::infinity();
        samples_ = 0;
    }
    if (!in_window(s)) return;
    const double* el = cell_tensors(s, CellTensor::elastic_cauchy_stress, el_);
    const double* v = cell_tensors(s, CellTensor::viscous_stress, v_);
    ph_.resize(static_cast<size_t>(s.num_cells()));
    for (int c = 0, nc = s.num_cells(); c < nc; ++c) {
        double voigt[6];
        total_stress_voigt(el, v, c, voigt);
        const Mat3 sigma = from_voigt(voigt);
        const StressInvariants inv = stress_invariants(sigma);
        sum_[0][c] += inv.i1;
        sum_[1][c] += inv.i2;
        sum_[2][c] += inv.i3;
        ph_[c] = hydrostatic_pressure(sigma);
        sum_[3][c] += ph_[c];
    }
    for (const int c : cells_.cells) max_ph_ = std::max(max_ph_, ph_[c]);
    ++samples_;
}

void StressInvariantsMeasure::finish(Results& r) {
    const double n = samples_ > 0 ? static_cast<double>(samples_) : std::numeric_limits<double>::quiet_NaN();
    static const char* field[4] = {"stress_i1_mean_pa", "stress_i2_mean_pa2", "stress_i3_mean_pa3",
                                   "hydrostatic_pressure_mean_pa"};
    const std::string scalar[4] = {"stress_i1_" + region_ + "_mean_pa", "stress_i2_" + region_ + "_mean_pa2",
                                   "stress_i3_" + region_ + "_mean_pa3", "hydrostatic_" + region_ + "_mean_pa"};
    for (int k = 0; k < 4; ++k) {
        std::vector<double> mean(sum_[k].size());
        for (size_t c = 0; c < mean.size(); ++c) mean[c] = sum_[k][c] / n;
        r.scalar(scalar[k], cells_.average(mean));
        r.cell_field(field[k], mean);
    }
    r.scalar("hydrostatic_" + region_ + "_max_pa", samples_ > 0 ? max_ph_ : std::numeric_limits<double>::quiet_NaN());
}

std::string StressInvariantsMeasure::save_state() const {
    StateWriter w("stress_invariants/1");
    cells_.save(w);
    for (const auto& v : sum_) w.vec(v);
    w.pod(max_ph_);
    w.pod(samples_);
    return w.bytes();
}

void StressInvariantsMeasure::load_state(const std::string& state) {
    StateReader r(state, "stress_invariants/1", "stress_invariants");
    cells_.load(r);
    for (auto& v : sum_) v = r.vec<double>();
    max_ph_ = r.pod<double>();
    samples_ = r.pod<long>();
    r.done();
}

}  // namespace vfsim::post
