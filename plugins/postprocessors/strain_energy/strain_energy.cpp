// Strain-energy damage measures per cell (written out in strain_energy.hpp).
#include "strain_energy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <vfsim/error.hpp>

namespace vfsim::post {

namespace {

// S = J F⁻¹ σ F⁻ᵀ (Pa).
Mat3 second_piola(const Mat3& F, const Mat3& sigma) {
    const Mat3 Finv = F.inverse();
    return F.determinant() * Finv * sigma * Finv.transpose();
}

}  // namespace

double strain_energy_density(const Mat3& F, const Mat3& sigma_el) {
    const Mat3 E = 0.5 * (F.transpose() * F - Mat3::Identity());
    return (second_piola(F, sigma_el).array() * E.array()).sum();
}

double strain_energy_rate(const Mat3& F, const Mat3& sigma_el, const Mat3& L) {
    const Mat3 Ebreve = 0.5 * (L + L.transpose() + L.transpose() * L);
    return 2.0 * (second_piola(F, sigma_el).array() * Ebreve.array()).sum();
}

Mat3 velocity_gradient(const StepView& s, int cell) {
    const CellNodes nodes = s.cell_nodes(cell);
    const int d = s.dim();
    Mat3 dX = Mat3::Identity(), dV = Mat3::Zero();  // columns: edges from node 0
    for (int k = 1; k <= d; ++k) {
        dX.col(k - 1) = s.reference_position(nodes.node[k]) - s.reference_position(nodes.node[0]);
        dV.col(k - 1) = s.velocity(nodes.node[k]) - s.velocity(nodes.node[0]);
    }
    if (d == 2) dX(2, 2) = 1.0, dX(2, 0) = dX(2, 1) = 0.0, dV.col(2).setZero();
    return dV * dX.inverse();
}

StrainEnergy::StrainEnergy(std::string region) : region_(std::move(region)) {
    if (region_.empty()) throw Error("strain_energy: 'region' must name a region of the mesh");
}

void StrainEnergy::observe(const StepView& s, double*) {
    const auto n = static_cast<size_t>(s.num_cells());
    if (s.step() == 0) {
        cells_ = find_region(s, region_, "strain_energy");
        w_.assign(n, 0.0);
        sum_w_.assign(n, 0.0);
        max_w_.assign(n, -std::numeric_limits<double>::infinity());
        sum_rate_.assign(n, 0.0);
        samples_ = 0;
    }
    if (!in_window(s)) return;
    for (int c = 0, nc = s.num_cells(); c < nc; ++c) {
        const Mat3 F = s.deformation_gradient(c), sigma = s.elastic_cauchy_stress(c);
        w_[c] = strain_energy_density(F, sigma);
        sum_w_[c] += w_[c];
        max_w_[c] = std::max(max_w_[c], w_[c]);
        sum_rate_[c] += std::max(strain_energy_rate(F, sigma, velocity_gradient(s, c)), 0.0);
    }
    ++samples_;
}

void StrainEnergy::finish(Results& r) {
    const double n = samples_ > 0 ? static_cast<double>(samples_) : std::numeric_limits<double>::quiet_NaN();
    std::vector<double> mean(sum_w_.size()), rate(sum_w_.size()), top(max_w_);
    for (size_t c = 0; c < mean.size(); ++c) {
        mean[c] = sum_w_[c] / n;
        rate[c] = sum_rate_[c] / n;
        if (samples_ == 0) top[c] = std::numeric_limits<double>::quiet_NaN();
    }
    r.scalar("strain_energy_" + region_ + "_mean_j_m3", cells_.cells.empty() ? NAN : cells_.average(mean));
    r.cell_field("strain_energy_mean_j_m3", mean);
    r.cell_field("strain_energy_max_j_m3", top);
    r.cell_field("pos_strain_energy_rate_mean_w_m3", rate);
}

std::string StrainEnergy::save_state() const {
    StateWriter w("strain_energy/1");
    cells_.save(w);
    w.vec(sum_w_);
    w.vec(max_w_);
    w.vec(sum_rate_);
    w.pod(samples_);
    return w.bytes();
}

void StrainEnergy::load_state(const std::string& state) {
    StateReader r(state, "strain_energy/1", "strain_energy");
    cells_.load(r);
    sum_w_ = r.vec<double>();
    max_w_ = r.vec<double>();
    sum_rate_ = r.vec<double>();
    samples_ = r.pod<long>();
    r.done();
    if (max_w_.size() != sum_w_.size() || sum_rate_.size() != sum_w_.size())
        throw Error("strain_energy: cannot restart: inconsistent state in the checkpoint");
    w_.assign(sum_w_.size(), 0.0);
}

}  // namespace vfsim::post
