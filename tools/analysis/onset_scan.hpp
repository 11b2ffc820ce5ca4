#pragma once
// The phonation onset pressure (models spec §4.5): the subglottal pressure at which the least
// stable eigenvalue of the linearised fold–flow system crosses into the right half-plane.
// At each p_sub of a scan the flow-loaded equilibrium is solved (Newton, Picard as fallback,
// continued from the previous pressure's state) and linearised; the first bracket where the
// growth rate changes from < 0 to ≥ 0 is refined by Newton on the Hopf conditions
// (hopf_newton.hpp), started at the secant root of the scan's bracket; its root is accepted
// when the growth rate changes sign across [p* − tol/2, p* + tol/2] inside the bracket. When
// Newton fails or that check does not hold (or on request), the Illinois variant of regula
// falsi on the growth rate refines the bracket to |Δp| ≤ tol instead.
#include <functional>
#include <string>
#include <vector>

#include "analysis/hopf_newton.hpp"
#include "analysis/stability_solver.hpp"
#include "run/model.hpp"

namespace vfsim::analysis {

/// How the bracket of the scan is refined.
enum class OnsetRefinement {
    newton,  ///< Newton on the Hopf conditions (hopf_newton.hpp), checked by a 'tolerance' bracket around its root
    regula_falsi,  ///< Illinois regula falsi on the growth rate to a 'tolerance' bracket
};

struct OnsetSettings {
    double p_min = 100, p_max = 2500, p_step = 100;  ///< Pa: the scan
    double tolerance = 0.01;                         ///< Pa: width of the final bracket
    StabilitySettings stability;
    OnsetRefinement refinement = OnsetRefinement::newton;
    HopfSettings hopf;  ///< its `stability` is replaced by the one above
};

struct StabilityPoint {
    double p_sub = 0;  ///< Pa
    bool ok = false;
    std::string failure;
    double growth_rate = 0;   ///< Re ω of the least stable mode (1/s)
    double frequency_hz = 0;  ///< its |Im ω| / 2π (Hz)
    int newton_iterations = 0;
};

struct OnsetResult {
    bool found = false;
    std::string failure;  ///< why no onset (none in the range, a failed point)
    std::vector<StabilityPoint> scan, refinement;
    std::vector<HopfIterate> newton;        ///< the Newton iterates (empty with regula falsi)
    std::string refined_by;                 ///< "newton", or "regula_falsi" (also: why Newton was not used)
    double p_onset = 0;                     ///< Pa
    double f_onset_hz = 0;                  ///< Hz
    double bracket_lo = 0, bracket_hi = 0;  ///< Pa: the final bracket
    Vector u_onset;                         ///< the equilibrium at the onset pressure (m)
};

/// The stability of the equilibrium at p_sub; `u` is the start (continuation) and receives the
/// equilibrium. Contact is refused (the point's failure says so).
StabilityPoint stability_at(Model& m, const Vector& u_static, Vector& u, const StabilitySettings& s);

OnsetResult find_onset(const ModelAtPressure& model_at, const Vector& u_static, const OnsetSettings& s);

}  // namespace vfsim::analysis
