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

/// The reference code's stop threshold for one step (N/m in 2D, N in 3D), physics-spec §5.3 and
/// Appendix A item 11. Its Newton vector stacks [R_u; u̇; ü] in CGS units and starts from
/// (uⁿ, u̇ⁿ, üⁿ), where the two rate rows are
///     u̇ⁿ − u̇_N(uⁿ) = (γ/β) u̇ⁿ + Δt (γ/(2β) − 1) üⁿ,   üⁿ − ü_N(uⁿ) = u̇ⁿ/(βΔt) + üⁿ/(2β)
/// (2u̇ⁿ and 2üⁿ + 4u̇ⁿ/Δt for γ = ½, β = ¼) and vanish after the first iteration. It stops when
/// ‖R_u‖ ≤ max(1e-8, 1e-10 ‖r₀‖) in its units, which in SI is
///     ‖R‖ ≤ max(abs_tol, rel_tol · force_unit · ‖r₀‖_CGS),   ‖r₀‖_CGS = 100 ‖[rate rows]‖ (cm, not m)
/// with force_unit = 1e-3 N/m per dyn/cm (2D, per unit depth) or 1e-5 N per dyn (3D). The rows
/// R_u(uⁿ) of r₀ are left out: they are the nodal masses times the acceleration row, which for a
/// density of 1000 kg/m³ and mm-sized cells (≈ 1e-3 g/cm per node) is an estimated share of ‖r₀‖
/// below 1e-5. v, a: velocity (m/s) and acceleration
/// (m/s²) of level n; dt in s.
double reference_threshold(const Vector& v, const Vector& a, double dt, double gamma, double beta, double abs_tol,
                           double rel_tol, double force_unit);

class Newmark {
public:
    Newmark(double gamma, double beta);
    /// Judge every step's convergence by reference_threshold() instead of the Newton settings'
    /// own test (‖R‖ ≤ abs_tol or rel_tol ‖R₀‖): [newton] convergence = "reference".
    void use_reference_convergence(double force_unit) { reference_force_unit_ = force_unit; }
    /// Advance `s` by dt. On failure `s` is left at the old level and the record says why.
    NewtonRecord step(const DynamicAssemble& assemble, DynamicState& s, double dt, SparseMatrix& J, KluSolver& solver,
                      const NewtonSettings& settings, NewtonCache* cache = nullptr);
    double gamma() const { return gamma_; }
    double beta() const { return beta_; }

private:
    void update_rates(const Vector& u, double dt);  // fills v_, a_ from u and the old level
    double gamma_, beta_;
    double reference_force_unit_ = 0;  ///< > 0: the reference code's convergence test
    Vector un_, vn_, an_, v_, a_, x_;
};

}  // namespace vfsim
