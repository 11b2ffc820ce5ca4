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
    x_ = s.u;
    NewtonRecord rec = newton_solve(
        [&](const Vector& u, Vector& R, SparseMatrix* Jp) {
            update_rates(u, dt);
            return assemble(u, v_, a_, c_v, c_a, R, Jp);
        },
        x_, J, solver, settings, cache);
    if (!rec.converged) return rec;
    update_rates(x_, dt);
    s.u = x_, s.v = v_, s.a = a_;
    s.t += dt;
    s.step += 1;
    return rec;
}

}  // namespace vfsim
