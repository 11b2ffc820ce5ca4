#include "drivers/newmark.hpp"

#include <algorithm>
#include <cmath>

#include <vfsim/error.hpp>

namespace vfsim {

Newmark::Newmark(double gamma, double beta) : gamma_(gamma), beta_(beta) {
    if (!(beta > 0) || !(gamma > 0)) throw Error("Newmark: gamma and beta must be positive");
}

// One pass for both rates (it runs at every residual), in the operations and order of the
// vector expressions it replaced, so the values are theirs bit for bit (without FMA contraction:
// the build sets no -march):
//   v = (γ/(βΔt))(u − uⁿ) − (γ/β − 1) u̇ⁿ − (Δt (γ/(2β) − 1)) üⁿ
//   a = (1/(βΔt²))((u − uⁿ) − Δt u̇ⁿ) − (1/(2β) − 1) üⁿ      (the formulas of newmark.hpp)
void Newmark::update_rates(const Vector& u, double dt) {
    const double g = gamma_, b = beta_;
    const double cv = g / (b * dt), dv = g / b - 1.0, ev = dt * (g / (2 * b) - 1.0);
    const double ca = 1.0 / (b * dt * dt), da = 1.0 / (2 * b) - 1.0;
    const Eigen::Index n = u.size();
    v_.resize(n), a_.resize(n);
    const double *x = u.data(), *x0 = un_.data(), *v0 = vn_.data(), *a0 = an_.data();
    double *v = v_.data(), *a = a_.data();
    for (Eigen::Index i = 0; i < n; ++i) {
        const double du = x[i] - x0[i];
        v[i] = cv * du - dv * v0[i] - ev * a0[i];
        a[i] = ca * (du - dt * v0[i]) - da * a0[i];
    }
}

double reference_threshold(const Vector& v, const Vector& a, double dt, double gamma, double beta, double abs_tol,
                           double rel_tol, double force_unit) {
    double rows = 0;  // ‖[rate rows]‖² in SI, summed without temporaries
    for (Eigen::Index i = 0; i < v.size(); ++i) {
        const double rv = (gamma / beta) * v[i] + dt * (gamma / (2 * beta) - 1) * a[i];
        const double ra = v[i] / (beta * dt) + a[i] / (2 * beta);
        rows += rv * rv + ra * ra;
    }
    return std::max(abs_tol, rel_tol * force_unit * 100.0 * std::sqrt(rows));
}

NewtonRecord Newmark::step(const DynamicAssemble& assemble, DynamicState& s, double dt, SparseMatrix& J,
                           KluSolver& solver, const NewtonSettings& settings, NewtonCache* cache) {
    un_ = s.u, vn_ = s.v, an_ = s.a;
    const double c_v = gamma_ / (beta_ * dt), c_a = 1.0 / (beta_ * dt * dt);
    // The reference code's test is an absolute threshold for this step: its relative part is
    // relative to its own start vector, not to vfsim's R₀ at the predictor.
    NewtonSettings test = settings;
    if (reference_force_unit_ > 0) {
        test.abs_tol =
            reference_threshold(s.v, s.a, dt, gamma_, beta_, settings.abs_tol, settings.rel_tol, reference_force_unit_);
        test.rel_tol = 0;
    }
    auto solve = [&] {
        return newton_solve(
            [&](const Vector& u, Vector& R, SparseMatrix* Jp) {
                update_rates(u, dt);
                return assemble(u, v_, a_, c_v, c_a, R, Jp);
            },
            x_, J, solver, test, cache);
    };
    // Newton starts from the Taylor predictor u + Δt v + Δt²/2 a (the Newmark update with the
    // acceleration unchanged), not from u: its residual is O(Δt³) smaller, which saves about
    // 0.7 iterations per step on the default deck (5.50 → 4.85 with the reused Jacobian).
    x_ = s.u + dt * s.v + (0.5 * dt * dt) * s.a;
    NewtonRecord rec = solve();
    // A predictor outside the admissible states (a cell inverted by the extrapolation) is no
    // reason to fail the step: start again from the last state, as without a predictor.
    if (!rec.converged && rec.residuals.empty()) {
        x_ = s.u;
        rec = solve();
    }
    if (!rec.converged) return rec;
    update_rates(x_, dt);
    s.u = x_, s.v = v_, s.a = a_;
    s.t += dt;
    s.step += 1;
    return rec;
}

}  // namespace vfsim
