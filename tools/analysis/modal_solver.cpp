#include "analysis/modal_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Spectra/SymGEigsShiftSolver.h>
#include <Eigen/Eigenvalues>
#include <vfsim/error.hpp>

#include "analysis/klu_shift_invert.hpp"

namespace vfsim::analysis {

double frequency_hz(double lambda) {
    return std::copysign(std::sqrt(std::abs(lambda)), lambda) / (2 * std::numbers::pi);
}

namespace {

/// Every eigenpair by a dense solver: for systems too small for a Krylov subspace.
void dense_modes(const SparseMatrix& K, const SparseMatrix& M, int modes, ModalResult& r) {
    const Eigen::MatrixXd Kd(K), Md(M);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kd, Md);
    if (es.info() != Eigen::Success) {
        r.failure = "the dense generalised eigensolver failed (is the mass matrix positive definite?)";
        return;
    }
    r.eigenvalues = es.eigenvalues().head(modes);
    r.shapes = es.eigenvectors().leftCols(modes);
    r.converged = true;
}

}  // namespace

ModalResult solve_modes(const ReducedSolid& s, const ModalSettings& settings) {
    ModalResult r;
    const int n = static_cast<int>(s.K.rows());
    if (settings.modes < 1) throw Error("the number of modes must be at least 1");
    if (s.asymmetry > 1e-8) {
        r.failure = "the tangent stiffness is not symmetric (relative asymmetry " + std::to_string(s.asymmetry) +
                    "); the symmetric modal solver does not apply";
        return r;
    }
    const int modes = std::min(settings.modes, n);
    // The symmetric part: removes round-off asymmetry of the assembled tangent (≤ 1e-8).
    SparseMatrix K = s.K;
    if (s.asymmetry > 0) {
        K = SparseMatrix(0.5 * (s.K + SparseMatrix(s.K.transpose())));
        r.symmetric_part_used = 1;
    }
    K.makeCompressed();
    r.shift = settings.shift;
    if (std::isnan(r.shift)) r.shift = -1e-6 * K.diagonal().sum() / s.M.diagonal().sum();
    const int ncv = std::min(n, std::max(2 * modes + 1, 20));
    if (ncv <= modes) {
        dense_modes(K, s.M, modes, r);
        return r;
    }
    KluShiftInvert op(K, s.M);
    MassProduct bop(s.M);
    Spectra::SymGEigsShiftSolver<KluShiftInvert, MassProduct, Spectra::GEigsMode::ShiftInvert> eigs(op, bop, modes, ncv,
                                                                                                    r.shift);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, settings.max_restarts, settings.tolerance,
                 Spectra::SortRule::SmallestAlge);
    r.restarts = static_cast<int>(eigs.num_iterations());
    r.operations = static_cast<int>(eigs.num_operations());
    if (eigs.info() != Spectra::CompInfo::Successful) {
        r.failure = "the shift-invert Lanczos did not converge to " + std::to_string(modes) + " modes in " +
                    std::to_string(settings.max_restarts) + " restarts (tolerance " +
                    std::to_string(settings.tolerance) + ")";
        return r;
    }
    r.eigenvalues = eigs.eigenvalues();
    r.shapes = eigs.eigenvectors();
    r.converged = true;
    return r;
}

}  // namespace vfsim::analysis
