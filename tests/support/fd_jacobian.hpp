#pragma once
// Dense central-difference Jacobian of an assembled residual, for comparison with the
// assembled sparse tangent. Dirichlet rows of the FD matrix are taken from the assembled one
// (their residual is identically zero, their tangent row the identity).
#include <Eigen/Dense>
#include <functional>
#include <vector>

namespace vfsim::testing {

/// residual(u, R) fills R at u; h is the absolute step (units of u).
inline Eigen::MatrixXd fd_jacobian(const std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>& residual,
                                   const Eigen::VectorXd& u, double h, const Eigen::MatrixXd& assembled,
                                   const std::vector<char>& constrained) {
    const auto n = u.size();
    Eigen::MatrixXd J(n, n);
    Eigen::VectorXd Rp, Rm, up = u, um = u;
    for (Eigen::Index j = 0; j < n; ++j) {
        up[j] += h, um[j] -= h;
        residual(up, Rp);
        residual(um, Rm);
        J.col(j) = (Rp - Rm) / (2 * h);
        up[j] = um[j] = u[j];
    }
    for (Eigen::Index i = 0; i < n; ++i)
        if (constrained[i]) J.row(i) = assembled.row(i);
    return J;
}

}  // namespace vfsim::testing
