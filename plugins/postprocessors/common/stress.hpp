#pragma once
/// @file stress.hpp
/// The total Cauchy stress of a cell and scalar measures of it, shared by the stress
/// postprocessors (von_mises, stress_invariants). Header-only.
///
///     σ = σ_el + σ_v            (Pa, 3×3 incl. σ_zz; physics-spec §3.3)
///
/// from the region's own laws through the step view, so no postprocessor re-implements a law.
#include <vector>

#include <vfsim/postprocessor.hpp>

namespace vfsim::post {

/// σ_el + σ_v of cell c at the view's level (Pa).
inline Mat3 total_cauchy_stress(const StepView& s, int c) { return s.elastic_cauchy_stress(c) + s.viscous_stress(c); }

/// A per-cell tensor of the view.
enum class CellTensor { elastic_cauchy_stress, viscous_stress, strain_rate };

/// That tensor of every cell at the view's level, six Voigt components per cell, [6c + p] with p
/// in the order xx, yy, zz, xy, yz, xz: the view's own store where it keeps one (the bulk calls
/// of ABI 2.4, one virtual call per level), else gathered into `scratch` from the per-cell calls.
inline const double* cell_tensors(const StepView& s, CellTensor which, std::vector<double>& scratch) {
    const double* bulk = which == CellTensor::elastic_cauchy_stress ? s.elastic_cauchy_stresses()
                         : which == CellTensor::viscous_stress      ? s.viscous_stresses()
                                                                    : s.strain_rates();
    if (bulk) return bulk;
    static constexpr int pair[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}};
    const int nc = s.num_cells();
    scratch.resize(6 * static_cast<size_t>(nc));
    for (int c = 0; c < nc; ++c) {
        const Mat3 t = which == CellTensor::elastic_cauchy_stress ? s.elastic_cauchy_stress(c)
                       : which == CellTensor::viscous_stress      ? s.viscous_stress(c)
                                                                  : s.strain_rate(c);
        for (int p = 0; p < 6; ++p) scratch[6 * static_cast<size_t>(c) + p] = t(pair[p][0], pair[p][1]);
    }
    return scratch.data();
}

/// The principal invariants of a 3×3 stress (models spec §5 StressI1/I2/I3Field):
/// I₁ = tr σ (Pa), I₂ = ½[(tr σ)² − tr(σ²)] (Pa²), I₃ = det σ (Pa³).
struct StressInvariants {
    double i1 = 0, i2 = 0, i3 = 0;
};

inline StressInvariants stress_invariants(const Mat3& sigma) {
    const double tr = sigma.trace();
    return {tr, 0.5 * (tr * tr - (sigma * sigma).trace()), sigma.determinant()};
}

/// Hydrostatic pressure −tr σ / 3 (Pa, positive in compression; models spec §5 StressHydrostaticField).
inline double hydrostatic_pressure(const Mat3& sigma) { return -sigma.trace() / 3.0; }

}  // namespace vfsim::post
