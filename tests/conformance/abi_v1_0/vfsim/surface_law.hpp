#pragma once
/// @file surface_law.hpp
/// A law living on a facet group (e.g. an epithelium membrane on the fluid-facing surface).
///
/// Called once per 2-node facet a→b with its reference geometry and nodal displacements.
/// Returns the facet's contribution to the internal-force residual (N/m, per unit depth,
/// ordered [a_x, a_y, b_x, b_y]) and optionally its 4×4 tangent (N/m²).
#include <vfsim/types.hpp>

namespace vfsim {

struct Facet {
    Vec2 Xa, Xb;  ///< reference coordinates of the two nodes (m)
    Vec2 normal;  ///< reference unit outward normal (1)
};

using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat4 = Eigen::Matrix<double, 4, 4>;

class SurfaceLaw {
public:
    virtual ~SurfaceLaw();
    virtual Status facet_force(const Facet& f, const Vec2& ua, const Vec2& ub, Vec4& r, Mat4* K) const noexcept = 0;
};

}  // namespace vfsim
