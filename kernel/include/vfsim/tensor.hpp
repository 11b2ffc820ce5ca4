#pragma once
/// @file tensor.hpp
/// Tensor helpers for constitutive laws (header-only, part of the plugin SDK), so a law does
/// not rewrite the identity tensors, the Lamé parameters or the 9×9 index arithmetic.
///
/// Storage (types.hpp): a fourth-order tensor T is a 9×9 matrix with T(3i+j, 3k+l) = T_ijkl;
/// a 3×3 matrix A is flattened row-major as vec(A)_{3i+j} = A_ij (use `index(i, j)`), so for a
/// tangent with minor symmetries T·vec(A) = vec(T : A) for symmetric A.
///
///     λ = Eν / ((1+ν)(1−2ν)),   μ = E / (2(1+ν))                 (Pa, from E in Pa, ν in 1)
///     E_GL = ½(FᵀF − I)                                           (Green–Lagrange strain, 1)
///     S_SVK = λ tr(E) I + 2μ E                                     (Pa)
///     (I⊗I)_ijkl = δ_ij δ_kl,   𝕀_ijkl = ½(δ_ik δ_jl + δ_il δ_jk)  (1; 𝕀 : A = sym A)
///     C_iso = λ I⊗I + 2μ 𝕀                                         (Pa; ∂S_SVK/∂E)
///     (A ⊙ B)_ijkl = ½(A_ik B_jl + A_il B_jk)                       (symmetrised product)
///
/// so e.g. a compressible neo-Hookean tangent is λ C⁻¹⊗C⁻¹ + 2(μ − λ ln J) C⁻¹⊙C⁻¹.
#include <vfsim/types.hpp>

namespace vfsim::tensor {

/// Flat index 3i + j of entry (i, j) of a 3×3 matrix in the 9×9 storage.
constexpr int index(int i, int j) { return 3 * i + j; }

/// Lamé's first parameter λ (Pa) from Young's modulus E (Pa) and Poisson's ratio ν ∈ (−1, ½).
inline double lame_lambda(double E, double nu) { return E * nu / ((1 + nu) * (1 - 2 * nu)); }
/// Shear modulus μ (Pa) from E (Pa) and ν.
inline double lame_mu(double E, double nu) { return E / (2 * (1 + nu)); }

/// sym A = ½(A + Aᵀ).
inline Mat3 sym(const Mat3& A) { return 0.5 * (A + A.transpose()); }

/// Green–Lagrange strain E = ½(FᵀF − I) (1) of a deformation gradient F.
inline Mat3 green_lagrange(const Mat3& F) { return 0.5 * (F.transpose() * F - Mat3::Identity()); }

/// Saint Venant–Kirchhoff stress S = λ tr(E) I + 2μ E (Pa) for a Green strain E and λ, μ (Pa).
inline Mat3 svk_stress(const Mat3& E, double lambda, double mu) {
    return lambda * E.trace() * Mat3::Identity() + 2.0 * mu * E;
}

/// A ⊗ B: (A⊗B)_ijkl = A_ij B_kl.
inline Tensor4 dyad(const Mat3& A, const Mat3& B) {
    Tensor4 T;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) T(index(i, j), index(k, l)) = A(i, j) * B(k, l);
    return T;
}

/// A ⊙ B: (A⊙B)_ijkl = ½(A_ik B_jl + A_il B_jk), minor-symmetric in kl (and in ij for A = B
/// symmetric); 𝕀 = I ⊙ I.
inline Tensor4 symmetric_product(const Mat3& A, const Mat3& B) {
    Tensor4 T;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) T(index(i, j), index(k, l)) = 0.5 * (A(i, k) * B(j, l) + A(i, l) * B(j, k));
    return T;
}

/// I ⊗ I (1).
inline Tensor4 identity_dyad() {
    Tensor4 T = Tensor4::Zero();
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) T(index(i, i), index(k, k)) = 1.0;
    return T;
}

/// 𝕀 = ½(δ_ik δ_jl + δ_il δ_jk) (1): 𝕀 : A = sym A.
inline Tensor4 symmetric_identity() {
    Tensor4 I4 = Tensor4::Zero();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            I4(index(i, j), index(i, j)) += 0.5;
            I4(index(i, j), index(j, i)) += 0.5;
        }
    return I4;
}

/// C_iso = λ I⊗I + 2μ 𝕀 (Pa), the tangent of svk_stress.
inline Tensor4 isotropic_tangent(double lambda, double mu) {
    Tensor4 C = Tensor4::Zero();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            C(index(i, i), index(j, j)) += lambda;
            // 2μ 𝕀_ijkl = μ(δ_ik δ_jl + δ_il δ_jk)
            C(index(i, j), index(i, j)) += mu;
            C(index(i, j), index(j, i)) += mu;
        }
    return C;
}

/// T : A, (T:A)_ij = Σ_kl T_ijkl A_kl.
inline Mat3 contract(const Tensor4& T, const Mat3& A) {
    Mat3 R = Mat3::Zero();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) R(i, j) += T(index(i, j), index(k, l)) * A(k, l);
    return R;
}

}  // namespace vfsim::tensor
