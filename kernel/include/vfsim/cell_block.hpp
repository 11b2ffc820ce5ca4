#pragma once
/// @file cell_block.hpp
/// Optional (plugin ABI 2.2; PlaneStrainBlock 2.3): evaluation of a region's elastic or viscous law on a block of
/// cells in one call, on contiguous arrays, with the space dimension a compile-time constant.
///
/// A Material or Viscosity may also derive from MaterialBlock or ViscosityBlock. The kernel
/// finds the interface with dynamic_cast (as vfsim::PressureDerivative of ABI 2.1), so the
/// vtables of Material and Viscosity are those of ABI 2.1 and a library with only the per-cell
/// interface loads and runs as before. The assembly takes the block path only when every law of
/// every region has the block interface; otherwise it calls the per-cell interface for every
/// cell, exactly as an ABI 2.1 kernel does.
///
///     class MyLaw final : public vfsim::Material, public vfsim::MaterialBlock { ... };
///
/// Contract: for each point the block returns what the per-cell stress() returns for the same
/// state, read in the components below; `vfsim conform` checks it (S and the tangent against
/// stress() at plane-strain and 3D states, a block against its points one by one). In 2D the
/// plane-strain state is the in-plane block of F with F_zz = 1 and F_iz = F_zi = 0 implied,
/// and of S and the tangent only the in-plane components are returned (S_zz is not used by
/// the solve; the postprocessors get it from a PlaneStrainBlock, the 3D block or stress()).
///
/// Voigt order (tensor components, no doubled shears): 2D xx, yy, xy; 3D xx, yy, zz, xy, yz, xz.
/// The tangent of point k is the nv × nv matrix D(p, q) = C(pair p, pair q), row-major at
/// C + nv·nv·k, i.e. the entries of the 9×9 tangent the kernel reads (material.hpp,
/// viscosity.hpp); a block law must therefore have the minor symmetries the kernel assumes.
#include <array>

#include <vfsim/types.hpp>

namespace vfsim {

/// Components of a symmetric Dim×Dim tensor in Voigt order: 3 (2D) or 6 (3D).
template <int Dim>
constexpr int voigt_size() {
    static_assert(Dim == 2 || Dim == 3, "plane strain (2) or 3D (3)");
    return Dim == 2 ? 3 : 6;
}

/// (I, J) of each Voigt component p in the order above: 2D xx, yy, xy; 3D xx, yy, zz, xy, yz, xz.
template <int Dim>
constexpr std::array<std::array<int, 2>, voigt_size<Dim>()> voigt_pairs() {
    if constexpr (Dim == 2)
        return {{{0, 0}, {1, 1}, {0, 1}}};
    else
        return {{{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}}};
}

/// The six 3D Voigt components of a symmetric 3×3 tensor into v (its upper triangle, I ≤ J).
inline void to_voigt(const Mat3& t, double* v) {
    constexpr auto pairs = voigt_pairs<3>();
    for (int p = 0; p < 6; ++p) v[p] = t(pairs[p][0], pairs[p][1]);
}

/// The symmetric 3×3 tensor of six 3D Voigt components.
inline Mat3 from_voigt(const double* v) {
    Mat3 t;
    t << v[0], v[3], v[5], v[3], v[1], v[4], v[5], v[4], v[2];
    return t;
}

/// Input of a material block: the deformation gradients of n cells.
template <int Dim>
struct MaterialCells {
    int n = 0;                ///< number of points (cells) in the block
    double eigen_load = 1.0;  ///< load-stepping factor ℓ ∈ [0, 1] of the eigenstrain (1), as StressPoint
    /// n × Dim·Dim: F_iJ of point k at F[Dim·Dim·k + Dim·i + J] (1); 2D: the in-plane block.
    const double* F = nullptr;
    /// History (Material::history_size() values per point, null for a law without): point k's
    /// committed values at history + history_offset[k], the new ones to history_new +
    /// history_offset[k], with the commit/discard rules of StressPoint.
    const double* history = nullptr;
    double* history_new = nullptr;
    const int* history_offset = nullptr;
};

/// Input of a viscosity block: the small strain rates ε̇ (1/s) of n cells.
template <int Dim>
struct RateCells {
    int n = 0;  ///< number of points (cells) in the block
    /// n × voigt_size<Dim>(): ε̇ of point k in Voigt order at rate[nv·k] (1/s; tensor shears).
    const double* rate = nullptr;
};

/// Output of a block: stresses and, on request, tangents of n points.
template <int Dim>
struct CellStresses {
    /// n × voigt_size<Dim>(): the stress of point k in Voigt order at S[nv·k] (Pa): the 2nd
    /// Piola–Kirchhoff S of a material, σ_v of a viscosity.
    double* S = nullptr;
    /// Null (no tangent wanted), or n × nv·nv: point k's D(p, q) row-major at C[nv·nv·k + nv·p + q]:
    /// ∂S/∂E (Pa) of a material, ∂σ_v/∂ε̇ (Pa·s) of a viscosity.
    double* C = nullptr;
};

/// Optional block interface of a Material (ABI 2.2).
class MaterialBlock {
public:
    virtual ~MaterialBlock();
    /// S and optionally the tangent of every point of a plane-strain (2D) or 3D block. Returns
    /// the first status that is not ok, as stress() would return it for that point (the outputs
    /// of the other points are then unspecified); never throws; reentrant.
    virtual Status stress_cells(const MaterialCells<2>& in, CellStresses<2>& out) const noexcept = 0;
    virtual Status stress_cells(const MaterialCells<3>& in, CellStresses<3>& out) const noexcept = 0;
};

/// Optional block interface of a Viscosity (ABI 2.2).
class ViscosityBlock {
public:
    virtual ~ViscosityBlock();
    /// σ_v and optionally D of every point of a 2D (zero z row and column implied) or 3D block;
    /// the status rules of MaterialBlock::stress_cells.
    virtual Status stress_cells(const RateCells<2>& in, CellStresses<2>& out) const noexcept = 0;
    virtual Status stress_cells(const RateCells<3>& in, CellStresses<3>& out) const noexcept = 0;
};

/// Optional companion of a MaterialBlock (ABI 2.3; the kernel uses it only on a law that is
/// also a MaterialBlock): the plane-strain block with the out-of-plane stress as well. The 2D
/// solve does not use S_zz, but the postprocessing does (σ_zz = S_zz / det F in
/// StepView::elastic_cauchy_stress, e.g. for von Mises); without this interface the kernel
/// evaluates it through the law's 3D block with 3×3 algebra, or through stress() per cell.
///
///     class MyLaw final : public vfsim::Material, public vfsim::MaterialBlock,
///                         public vfsim::PlaneStrainBlock { ... };
///
/// Contract: S and the tangent exactly as MaterialBlock::stress_cells(MaterialCells<2>) returns
/// them (out.C may be null: no tangent wanted), and S_zz[k] (Pa) what stress() returns as
/// S(2, 2) at point k's plane-strain state. Only a law whose out-of-plane shears S_xz, S_yz are
/// zero at every plane-strain state may have it (an isotropic law, or one whose anisotropy lies
/// in the plane): the kernel takes σ_xz = σ_yz = 0. The status rules of
/// MaterialBlock::stress_cells (J ≤ 0 or a non-finite F refuses the block). `vfsim conform`
/// checks all of it.
class PlaneStrainBlock {
public:
    virtual ~PlaneStrainBlock();
    virtual Status stress_cells_zz(const MaterialCells<2>& in, CellStresses<2>& out, double* S_zz) const noexcept = 0;
};

}  // namespace vfsim
