#pragma once
/// @file stress.hpp
/// The total Cauchy stress of a cell and scalar measures of it, shared by the stress
/// postprocessors (von_mises, stress_invariants). Header-only.
///
///     σ = σ_el + σ_v            (Pa, 3×3 incl. σ_zz; physics-spec §3.3)
///
/// from the region's own laws through the step view (its bulk arrays, cell_tensors() of
/// vfsim/postprocessor.hpp), so no postprocessor re-implements a law.
#include <vfsim/postprocessor.hpp>

namespace vfsim::post {

/// σ = σ_el + σ_v of cell c (Pa) from the views' bulk arrays (vfsim/postprocessor.hpp
/// cell_tensors()), as six Voigt components.
inline void total_stress_voigt(const double* el, const double* v, int c, double* sigma) {
    for (int p = 0; p < 6; ++p) sigma[p] = el[6 * c + p] + v[6 * c + p];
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
