#pragma once
/// @file von_mises.hpp
/// von Mises stress of the total Cauchy stress, physics-spec §3.3 and §7.5.
///
/// Per cell c and sample n (Pa):
///
///     σ      = σ_el + σ_v                      (3×3, includes σ_zz and the viscous stress)
///     σ_dev  = σ − (tr σ / 3) I₃
///     σ_vm   = sqrt(3/2 σ_dev : σ_dev)
///
/// over the window W_A = {n ≥ ⌊N_t/2⌋} (window.hpp):
///
///     vm_<region>_mean_pa  = mean_{n∈W_A} [ Σ_{c∈region} A_c σ_vm(c, t_n) / Σ_{c∈region} A_c ]
///     von_mises_mean_pa(c) = mean_{n∈W_A} σ_vm(c, t_n)      (cell field, whole mesh)
///
/// A_c is the reference cell area; both are arithmetic means over the window's samples (the
/// scalar equals the area average of the cell field). Memory: one running sum per cell.
#include <string>
#include <vector>

#include <vfsim/postprocessor.hpp>

#include "../common/window.hpp"

namespace vfsim::post {

/// sqrt(3/2 σ_dev : σ_dev) of a symmetric 3×3 stress σ (Pa; its upper triangle is read).
double von_mises(const Mat3& sigma);
/// The same of a symmetric stress in Voigt components s = (xx, yy, zz, xy, yz, xz) (Pa):
/// sqrt(½[(s_xx − s_yy)² + (s_yy − s_zz)² + (s_zz − s_xx)²] + 3(s_xy² + s_yz² + s_xz²)).
double von_mises_voigt(const double* s);

class VonMises final : public Postprocessor {
public:
    /// `region`: the cells of the area-averaged scalar (e.g. "cover").
    explicit VonMises(std::string region);
    void observe(const StepView& s, double* row) override;
    /// Scalar vm_<region>_mean_pa, cell field von_mises_mean_pa.
    void finish(Results& r) override;
    /// Checkpoint state: every member observe() accumulates, doubles bit for bit (state.hpp).
    std::string save_state() const override;
    void load_state(const std::string& state) override;

private:
    std::string region_;
    RegionCells cells_;
    std::vector<double> vm_;        ///< σ_vm of the current sample, per cell (Pa)
    std::vector<double> el_, v_;    ///< scratch for a view without bulk stresses (cell_tensors)
    std::vector<double> cell_sum_;  ///< Σ_{n∈W_A} σ_vm(c, t_n), per cell (Pa)
    double region_sum_ = 0;         ///< Σ_{n∈W_A} region average (Pa)
    long samples_ = 0;              ///< #W_A observed
};

}  // namespace vfsim::post
