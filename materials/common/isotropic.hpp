#pragma once
/// @file isotropic.hpp
/// Isotropic elasticity building blocks shared by the material laws (header-only).
///
///     λ = Eν / ((1+ν)(1−2ν)),   μ = E / (2(1+ν))                    (Pa, from E in Pa, ν in 1)
///     (I⊗I)_ijkl = δ_ij δ_kl,   𝕀_ijkl = ½(δ_ik δ_jl + δ_il δ_jk)   (symmetric identity)
///     C = λ I⊗I + 2μ 𝕀                                             (Pa)
///
/// Fourth-order tensors use the 9×9 storage of types.hpp, T(3i+j, 3k+l) = T_ijkl, with both
/// minor symmetries, so that T·vec(A) = T : A for a symmetric A (vec = row-major 3i+j).
#include <vfsim/types.hpp>

namespace vfsim::laws {

/// Lamé parameters (Pa) from Young's modulus E (Pa) and Poisson ratio ν.
inline double lame_lambda(double E, double nu) { return E * nu / ((1 + nu) * (1 - 2 * nu)); }
inline double lame_mu(double E, double nu) { return E / (2 * (1 + nu)); }

/// 𝕀 = ½(δ_ik δ_jl + δ_il δ_jk): 𝕀 : A = sym(A) (dimensionless).
inline Tensor4 symmetric_identity() {
    Tensor4 I4 = Tensor4::Zero();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            I4(3 * i + j, 3 * i + j) += 0.5;
            I4(3 * i + j, 3 * j + i) += 0.5;
        }
    return I4;
}

/// C = λ I⊗I + 2μ 𝕀 as a 9×9 tensor (Pa).
inline Tensor4 isotropic_tangent(double lambda, double mu) {
    Tensor4 C = Tensor4::Zero();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            C(3 * i + i, 3 * j + j) += lambda;
            // 2μ 𝕀_ijkl = μ(δ_ik δ_jl + δ_il δ_jk)
            C(3 * i + j, 3 * i + j) += mu;
            C(3 * i + j, 3 * j + i) += mu;
        }
    return C;
}

}  // namespace vfsim::laws
