#pragma once
/// @file isotropic.hpp
/// Isotropic elasticity building blocks of the shipped material laws: the SDK's tensor
/// helpers (vfsim/tensor.hpp, the same ones an out-of-tree law uses) under the names the laws
/// use.
///
///     λ = Eν / ((1+ν)(1−2ν)),   μ = E / (2(1+ν))                    (Pa, from E in Pa, ν in 1)
///     (I⊗I)_ijkl = δ_ij δ_kl,   𝕀_ijkl = ½(δ_ik δ_jl + δ_il δ_jk)   (symmetric identity)
///     C = λ I⊗I + 2μ 𝕀                                             (Pa)
///
/// Fourth-order tensors use the 9×9 storage of types.hpp, T(3i+j, 3k+l) = T_ijkl, with both
/// minor symmetries, so that T·vec(A) = T : A for a symmetric A (vec = row-major 3i+j).
#include <vfsim/tensor.hpp>

namespace vfsim::laws {

using vfsim::tensor::isotropic_tangent;
using vfsim::tensor::lame_lambda;
using vfsim::tensor::lame_mu;
using vfsim::tensor::symmetric_identity;

}  // namespace vfsim::laws
