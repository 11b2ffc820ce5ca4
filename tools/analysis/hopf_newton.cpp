#include "analysis/hopf_newton.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include <Eigen/SparseLU>

#include <vfsim/error.hpp>

#include "analysis/coupled_linearisation.hpp"
#include "analysis/coupled_static.hpp"

namespace vfsim::analysis {

namespace {

using Complex = std::complex<double>;
using ComplexSparse = Eigen::SparseMatrix<Complex, Eigen::ColMajor, int>;

/// The equilibrium at the model's pressure, continued from u (which receives it), and its
/// linearisation. Throws vfsim::Error.
CoupledLinearisation linearised_at(Model& m, const Vector& u_static, Vector& u, int& iterations) {
    const CoupledResult eq = solve_coupled_static_or_picard(m, u_static, u);
    if (!eq.converged) throw Error("the flow-loaded equilibrium was not found: " + eq.failure);
    iterations = static_cast<int>(eq.residuals.size()) - 1;
    u = eq.u;
    return linearise_coupled(m, u);
}

/// The bordered matrix [[T(λ), T_λ φ], [cᴴ, 0]] with c = φ, of size n + 1.
ComplexSparse bordered(const CoupledLinearisation& L, Complex lambda, const Eigen::VectorXcd& phi) {
    const Eigen::Index n = L.K.rows();
    std::vector<Eigen::Triplet<Complex, int>> t;
    t.reserve(L.K.nonZeros() + L.C.nonZeros() + L.M.nonZeros() + 2 * n);
    auto add = [&](const SparseMatrix& A, Complex f) {
        for (int k = 0; k < A.outerSize(); ++k)
            for (SparseMatrix::InnerIterator it(A, k); it; ++it)
                t.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), f * it.value());
    };
    add(L.K, 1.0);
    add(L.C, lambda);
    add(L.M, lambda * lambda);
    const Eigen::VectorXcd b = L.C.cast<Complex>() * phi + 2.0 * lambda * (L.M.cast<Complex>() * phi);
    for (Eigen::Index i = 0; i < n; ++i) {
        t.emplace_back(static_cast<int>(i), static_cast<int>(n), b[i]);
        t.emplace_back(static_cast<int>(n), static_cast<int>(i), std::conj(phi[i]));
    }
    ComplexSparse B(n + 1, n + 1);
    B.setFromTriplets(t.begin(), t.end());
    B.makeCompressed();
    return B;
}

Eigen::VectorXcd apply_T(const CoupledLinearisation& L, Complex lambda, const Eigen::VectorXcd& phi) {
    return L.K.cast<Complex>() * phi + lambda * (L.C.cast<Complex>() * phi) +
           lambda * lambda * (L.M.cast<Complex>() * phi);
}

}  // namespace

HopfResult hopf_newton(const ModelAtPressure& model_at, const Vector& u_static, Vector u, double p0, double p_lo,
                       double p_hi, const HopfSettings& s) {
    HopfResult res;
    double p = p0;
    try {
        for (int k = 0; k < s.max_iterations; ++k) {
            HopfIterate it;
            it.p_sub = p;
            // T along the equilibrium branch at p ± δ (central differences in p).
            const double delta = s.rel_step * std::max(p, 1.0);
            Vector u_plus = u, u_minus = u;
            int iters = 0;
            const CoupledLinearisation Lp = linearised_at(model_at(p + delta), u_static, u_plus, iters);
            const CoupledLinearisation Lm = linearised_at(model_at(p - delta), u_static, u_minus, iters);
            const CoupledLinearisation L = linearised_at(model_at(p), u_static, u, it.equilibrium_iterations);
            const StabilityResult st = solve_stability(L, s.stability);
            if (!st.converged) throw Error(st.failure);
            Complex lambda(st.growth_rate, 0.0);
            for (Complex w : st.omega)  // the least stable ω itself (the sorted front)
                if (w.real() == st.growth_rate) {
                    lambda = w;
                    break;
                }
            Eigen::VectorXcd phi = st.mode;
            // Newton on the eigenpair (bordered system) to round-off.
            Eigen::SparseLU<ComplexSparse> lu;
            const Eigen::Index n = L.K.rows();
            for (int r = 0; r < 4; ++r) {
                phi /= phi.norm();
                lu.compute(bordered(L, lambda, phi));
                if (lu.info() != Eigen::Success) throw Error("the bordered Hopf matrix is singular");
                Eigen::VectorXcd rhs(n + 1);
                rhs.head(n) = -apply_T(L, lambda, phi);
                rhs[n] = 0.0;  // cᴴφ − 1 = 0 with c = φ of unit norm
                const Eigen::VectorXcd d = lu.solve(rhs);
                phi += d.head(n);
                lambda += d[n];
                if (std::abs(d[n]) <= 1e-14 * std::abs(lambda)) break;
            }
            phi /= phi.norm();
            lu.compute(bordered(L, lambda, phi));
            if (lu.info() != Eigen::Success) throw Error("the bordered Hopf matrix is singular");
            // dλ/dp: T φ' + T_λ φ λ' = −T_p φ, cᴴφ' = 0.
            const Eigen::VectorXcd Tp_phi =
                (apply_T(Lp, lambda, phi) - apply_T(Lm, lambda, phi)) / (2 * delta);  // M does not depend on p
            Eigen::VectorXcd rhs(n + 1);
            rhs.head(n) = -Tp_phi;
            rhs[n] = 0.0;
            const Eigen::VectorXcd dx = lu.solve(rhs);
            const Complex dlambda = dx[n];
            it.growth_rate = lambda.real();
            it.frequency_hz = std::abs(lambda.imag()) / (2 * std::numbers::pi);
            it.slope = dlambda.real();
            if (!(std::abs(it.slope) > 0) || !std::isfinite(it.slope))
                throw Error("the growth rate does not change with p_sub (d Re λ / dp = 0)");
            it.step = -lambda.real() / it.slope;
            res.iterates.push_back(it);
            const double p_next = p + it.step;
            if (std::abs(it.step) <= s.tolerance * std::max(p, 1.0)) {
                res.converged = true;
                res.p_onset = p_next;
                res.f_onset_hz = std::abs((lambda + dlambda * it.step).imag()) / (2 * std::numbers::pi);
                res.u_onset = u;
                return res;
            }
            if (!(p_next > p_lo && p_next < p_hi)) {
                res.failure = "Newton left the bracket [" + std::to_string(p_lo) + ", " + std::to_string(p_hi) +
                              "] Pa (iterate " + std::to_string(p_next) + " Pa)";
                return res;
            }
            p = p_next;
        }
        res.failure =
            "Newton on the Hopf conditions did not converge in " + std::to_string(s.max_iterations) + " iterations";
    } catch (const Error& e) {
        res.failure = std::string("Newton on the Hopf conditions at p_sub = ") + std::to_string(p) + " Pa: " + e.what();
    }
    return res;
}

}  // namespace vfsim::analysis
