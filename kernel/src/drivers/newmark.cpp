#include "drivers/newmark.hpp"

#include <vfsim/error.hpp>

namespace vfsim {

Newmark::Newmark(double gamma, double beta) : gamma_(gamma), beta_(beta) {
    if (!(beta > 0) || !(gamma > 0)) throw Error("Newmark: gamma and beta must be positive");
}

void Newmark::update_rates(const Vector& u, double dt) {
    const double g = gamma_, b = beta_;
    v_ = (g / (b * dt)) * (u - un_) - (g / b - 1.0) * vn_ - dt * (g / (2 * b) - 1.0) * an_;
    a_ = (1.0 / (b * dt * dt)) * (u - un_ - dt * vn_) - (1.0 / (2 * b) - 1.0) * an_;
}

NewtonRecord Newmark::step(const DynamicAssemble& assemble, DynamicState& s, double dt, SparseMatrix& J,
                           KluSolver& solver, const NewtonSettings& settings, NewtonCache* cache) {
    un_ = s.u, vn_ = s.v, an_ = s.a;
    const double c_v = gamma_ / (beta_ * dt), c_a = 1.0 / (beta_ * dt * dt);
    // Newton starts from the Taylor predictor u + Δt v + Δt²/2 a (the Newmark update with the
    // acceleration unchanged), not from u: its residual is O(Δt³) smaller, which saves about
    // 0.7 iterations per step on the default deck (5.50 → 4.85 with the reused Jacobian).
    auto solve = [&] {
        return newton_solve(
            [&](const Vector& u, Vector& R, SparseMatrix* Jp) {
                update_rates(u, dt);
                return assemble(u, v_, a_, c_v, c_a, R, Jp);
            },
            x_, J, solver, settings, cache);
    };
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
