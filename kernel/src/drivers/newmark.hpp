#pragma once
// Newmark-β time stepping (γ, β from the deck; γ = ½, β = ¼ is the average-acceleration rule).
//   u̇ⁿ⁺¹ = γ/(βΔt) (uⁿ⁺¹ − uⁿ) − (γ/β − 1) u̇ⁿ − Δt (γ/(2β) − 1) üⁿ
//   üⁿ⁺¹ = 1/(βΔt²) (uⁿ⁺¹ − uⁿ − Δt u̇ⁿ) − (1/(2β) − 1) üⁿ
// Each step solves R(uⁿ⁺¹, u̇ⁿ⁺¹(uⁿ⁺¹), üⁿ⁺¹(uⁿ⁺¹)) = 0 by Newton from the guess uⁿ⁺¹ = uⁿ,
// with the Jacobian c_a M + c_v C + K, c_a = 1/(βΔt²), c_v = γ/(βΔt).
#include <functional>
#include <string>

#include "fem/system.hpp"
#include "solve/newton.hpp"

namespace vfsim {

/// Displacement (m), velocity (m/s) and acceleration (m/s²) at one time level.
struct DynamicState {
    Vector u, v, a;
    double t = 0;  ///< s
    int step = 0;
};

/// R and (if J non-null) the Jacobian at (u, u̇, ü) with the integrator coefficients c_v, c_a.
using DynamicAssemble = std::function<std::string(const Vector& u, const Vector& v, const Vector& a, double c_v,
                                                  double c_a, Vector& R, SparseMatrix* J)>;

class Newmark {
public:
    Newmark(double gamma, double beta);
    /// Advance `s` by dt. On failure `s` is left at the old level and the record says why.
    NewtonRecord step(const DynamicAssemble& assemble, DynamicState& s, double dt, SparseMatrix& J, KluSolver& solver,
                      const NewtonSettings& settings, NewtonCache* cache = nullptr);
    double gamma() const { return gamma_; }
    double beta() const { return beta_; }

private:
    void update_rates(const Vector& u, double dt);  // fills v_, a_ from u and the old level
    double gamma_, beta_;
    Vector un_, vn_, an_, v_, a_, x_;
};

}  // namespace vfsim
