#pragma once
/// @file viscosity.hpp
/// Viscous (rate) stress of a region, added to the elastic law of the same region.
///
/// The kernel passes the small strain rate ε̇ = sym ∇u̇ (1/s), 3×3 (with zero z row/column in
/// 2D plane strain), and integrates σ_v : ε(δu) over the reference volume. The law returns σ_v (Pa) and,
/// on request, D = ∂σ_v/∂ε̇ (Pa·s) as a 9×9 tensor with minor symmetries.
#include <vfsim/types.hpp>

namespace vfsim {

class Viscosity {
public:
    virtual ~Viscosity();
    virtual Status stress(const Mat3& strain_rate, Mat3& sigma_v, Tensor4* D) const noexcept = 0;
};

}  // namespace vfsim
