#include "analysis/stability_solver.hpp"

#include <algorithm>
#include <numbers>

#include <Spectra/GenEigsSolver.h>

#include "solve/klu_solver.hpp"

namespace vfsim::analysis {

namespace {

/// y = A⁻¹B x for Spectra (OpType of GenEigsSolver), on a KLU factorisation of K_c.
class InverseFirstOrder {
public:
    using Scalar = double;
    explicit InverseFirstOrder(const CoupledLinearisation& L) : L_(L), n_(L.K.rows()) {}
    bool factor() { return solver_.factor(L_.K); }
    Eigen::Index rows() const { return 2 * n_; }
    Eigen::Index cols() const { return 2 * n_; }
    void perform_op(const double* x_in, double* y_out) const {
        const Eigen::Map<const Eigen::VectorXd> x1(x_in, n_), x2(x_in + n_, n_);
        work_ = -(L_.C * x1 + L_.M * x2);
        solver_.solve(work_);
        Eigen::Map<Eigen::VectorXd>(y_out, n_) = work_;
        Eigen::Map<Eigen::VectorXd>(y_out + n_, n_) = x1;
    }

private:
    const CoupledLinearisation& L_;
    Eigen::Index n_;
    mutable KluSolver solver_;
    mutable Eigen::VectorXd work_;
};

}  // namespace

StabilityResult solve_stability(const CoupledLinearisation& L, const StabilitySettings& s) {
    StabilityResult r;
    InverseFirstOrder op(L);
    if (!op.factor()) {
        r.failure = "the coupled stiffness K_c is singular (a zero eigenvalue: static instability)";
        return r;
    }
    const int n2 = static_cast<int>(op.rows());
    const int nev = std::min(s.eigenvalues, n2 - 3);
    const int ncv = std::min(n2, std::max(2 * nev + 1, 30));
    Spectra::GenEigsSolver<InverseFirstOrder> eigs(op, nev, ncv);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, s.max_restarts, s.tolerance);
    if (eigs.info() != Spectra::CompInfo::Successful) {
        r.failure = "the Arnoldi iteration did not converge to " + std::to_string(nev) + " eigenvalues";
        return r;
    }
    const Eigen::VectorXcd mu = eigs.eigenvalues();
    int least = 0;
    for (int k = 0; k < mu.size(); ++k) {
        r.omega.push_back(1.0 / mu[k]);
        if (r.omega[k].real() > r.omega[least].real()) least = k;
    }
    const Eigen::Index n = L.K.rows();
    r.mode = eigs.eigenvectors().col(least).head(n);
    r.mode.normalize();
    std::sort(r.omega.begin(), r.omega.end(), [](auto a, auto b) { return a.real() > b.real(); });
    r.growth_rate = r.omega.front().real();
    r.frequency_hz = std::abs(r.omega.front().imag()) / (2 * std::numbers::pi);
    r.converged = true;
    return r;
}

}  // namespace vfsim::analysis
