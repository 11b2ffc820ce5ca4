#pragma once
// The lowest modes of the linearised solid: K φ = λ M φ with λ = ω² (rad²/s²), by Spectra's
// shift-invert Lanczos (SymGEigsShiftSolver) on KLU. The shift σ lies below the spectrum
// (σ < 0), so the eigenvalues nearest to it are the lowest, zero (rigid) modes included, and
// K − σM stays non-singular for a free body.
#include <limits>
#include <string>

#include <Eigen/Core>

#include "analysis/linearised_solid.hpp"

namespace vfsim::analysis {

struct ModalSettings {
    int modes = 10;            ///< how many of the lowest modes
    double tolerance = 1e-10;  ///< Spectra's relative tolerance on the Ritz values
    int max_restarts = 1000;
    /// Shift σ (rad²/s²); NaN: −1e-6 × trace(K)/trace(M), well below the lowest eigenvalue of
    /// any body that is not extremely slender, and far from 0 in round-off terms.
    double shift = std::numeric_limits<double>::quiet_NaN();
};

struct ModalResult {
    bool converged = false;
    std::string failure;               ///< why not, when not converged
    Eigen::VectorXd eigenvalues;       ///< λ_i = ω_i² (rad²/s²), ascending
    Eigen::MatrixXd shapes;            ///< reduced mode shapes, column i for λ_i, M-orthonormal (φᵀMφ = 1)
    double shift = 0;                  ///< the shift used (rad²/s²)
    int restarts = 0, operations = 0;  ///< Spectra's iteration and operator-application counts
    int symmetric_part_used = 0;       ///< 1 when K was not exactly symmetric and (K + Kᵀ)/2 was used
};

/// Solve; K must be symmetric up to round-off (`s.asymmetry` ≤ 1e-8; otherwise the result
/// is refused with a failure message: a follower-loaded solid needs the non-symmetric solver).
ModalResult solve_modes(const ReducedSolid& s, const ModalSettings& settings);

/// f = sign(λ) √|λ| / 2π (Hz): a negative λ (an unstable static state) gives a negative value.
double frequency_hz(double lambda);

}  // namespace vfsim::analysis
