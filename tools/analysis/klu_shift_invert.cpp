#include "analysis/klu_shift_invert.hpp"

#include <vfsim/error.hpp>

namespace vfsim::analysis {

void KluShiftInvert::set_shift(double sigma) {
    A_ = K_ - sigma * M_;
    A_.makeCompressed();
    if (!solver_.factor(A_)) throw Error("K − σM is singular at the shift σ = " + std::to_string(sigma) + " rad²/s²");
}

void KluShiftInvert::perform_op(const double* x_in, double* y_out) const {
    work_ = Eigen::Map<const Eigen::VectorXd>(x_in, rows());
    solver_.solve(work_);
    Eigen::Map<Eigen::VectorXd>(y_out, rows()) = work_;
}

void MassProduct::perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<Eigen::VectorXd>(y_out, rows()).noalias() = M_ * Eigen::Map<const Eigen::VectorXd>(x_in, rows());
}

}  // namespace vfsim::analysis
