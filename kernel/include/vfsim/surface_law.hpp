#pragma once
/// @file surface_law.hpp
/// A law living on a facet group (e.g. a thin membrane bonded to the fluid-facing surface).
///
/// Called once per boundary facet with its reference geometry and nodal displacements. A
/// facet has `dim` nodes: a 2-node line a→b of a 2D (plane-strain) model, or a 3-node
/// triangle a, b, c of a 3D model. Nodal vectors are stored node-major with `dim` components
/// per node, [a_x, a_y, b_x, b_y] in 2D and [a_x, a_y, a_z, b_x, …, c_z] in 3D: n = dim·dim
/// entries are used (4 or 9) of the fixed capacity of 9; the rest are ignored by the kernel.
///
/// The law returns the facet's contribution to the internal-force residual r (N/m per unit
/// depth in 2D, N in 3D) and optionally its tangent K = ∂r/∂u (N/m² in 2D, N/m in 3D; only
/// the leading n × n block is used).
#include <array>

#include <vfsim/types.hpp>

namespace vfsim {

/// Nodal values of one facet, node-major; FacetVector::size() is the capacity, Facet::size()
/// the part in use. Unaligned (see types.hpp): these cross the plugin boundary.
using FacetVector = Eigen::Matrix<double, 9, 1, Eigen::DontAlign>;
using FacetMatrix = Eigen::Matrix<double, 9, 9, Eigen::DontAlign>;

struct Facet {
    int dim = 2;  ///< space dimension = nodes of the facet: 2 (line) or 3 (triangle)
    /// Reference node coordinates (m); z = 0 in 2D, where X[2] is unused.
    std::array<Vec3, 3> X{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    Vec3 normal = Vec3::Zero();  ///< reference unit outward normal (1); z = 0 in 2D
    int nodes() const { return dim; }
    int size() const { return dim * dim; }  ///< entries of r and rows/columns of K in use
};

class SurfaceLaw {
public:
    virtual ~SurfaceLaw();
    /// r (and K if non-null) for nodal displacements u (m, same layout as r). Must be
    /// reentrant; returns Status::inadmissible for non-finite input, never throws. Entries of
    /// r and K beyond Facet::size() may be left as they are.
    virtual Status facet_force(const Facet& f, const FacetVector& u, FacetVector& r, FacetMatrix* K) const noexcept = 0;
    /// Whether the law is written for facets of a `dim`-dimensional model (2 or 3). The kernel
    /// refuses a surface of any other dimension when the deck is read, and `vfsim conform`
    /// checks the law in each dimension it handles.
    virtual bool handles_dimension(int dim) const noexcept { return dim == 2 || dim == 3; }
};

/// Optional (plugin ABI 2.5): a surface law evaluated on all the facets of a group in one call.
/// A SurfaceLaw may also derive from SurfaceBlock; the kernel finds it with dynamic_cast, so a
/// library without it loads and runs as before (one facet_force() per facet). A per-facet call
/// is latency-bound (a square root and divisions in a chain, a virtual call around them); a
/// loop over the facets inside the law lets the facets' chains overlap.
///
///     class MyMembrane final : public vfsim::SurfaceLaw, public vfsim::SurfaceBlock { ... };
///
/// Contract: for each facet k < n the block returns what facet_force() returns for the same
/// facet and displacements, bit for bit (`vfsim conform` checks it), with s = f[k].size()
/// entries per facet (all facets of one call have one dim): u_k at u + s·k (m), r_k at r + s·k
/// (N/m in 2D, N in 3D) and, if K is non-null, the s × s tangent row-major at K + s·s·k (N/m²
/// in 2D, N/m in 3D). The first facet whose status is not ok ends the call with that status
/// (the kernel then calls facet_force() facet by facet, which names it). Reentrant, never throws.
class SurfaceBlock {
public:
    virtual ~SurfaceBlock();
    virtual Status facet_forces(int n, const Facet* f, const double* u, double* r, double* K) const noexcept = 0;
};

}  // namespace vfsim
