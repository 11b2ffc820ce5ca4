#pragma once
/// @file types.hpp
/// Small fixed-size types shared by the kernel and every plugin.
///
/// Units: vfsim works in SI throughout (m, kg, s, N, Pa). 2D quantities are per unit depth
/// (plane strain): an "area" of the model is m², a facet "length" is m, a nodal force is N/m;
/// in 3D a cell measure is m³, a facet measure m², a nodal force N.
///
/// ABI: these types cross the plugin boundary, so none may depend on alignment or on the
/// instruction set a library was built for. Fixed-size Eigen types whose size is a multiple
/// of 16 bytes (2-vectors, 2×2 matrices, …) would be over-aligned, and a plugin built with
/// -mavx2 would then disagree with a kernel built without about their layout: those are
/// declared Eigen::DontAlign. Vec3, Mat3 and Tensor4 (24, 72, 648 bytes) are never over-aligned.
#include <Eigen/Core>
#include <Eigen/LU>  // determinant(), inverse() of the small fixed-size tensors

namespace vfsim {

using Vec2 = Eigen::Matrix<double, 2, 1, Eigen::DontAlign>;
using Mat2 = Eigen::Matrix<double, 2, 2, Eigen::DontAlign>;
/// A point or a vector in space (m, m/s, …); a 2D model has z = 0.
using Vec3 = Eigen::Vector3d;
/// 3×3 tensor (plane strain embeds the 2×2 in-plane block with F_zz = 1).
using Mat3 = Eigen::Matrix3d;
/// Fourth-order tensor stored as 9×9: T(3*I+J, 3*K+L) = ∂S_IJ/∂E_KL.
/// Laws return it with both minor symmetries (symmetrised in KL).
using Tensor4 = Eigen::Matrix<double, 9, 9>;

/// Outcome of a hot-path evaluation. Hot paths never throw; the driver turns a bad status
/// into a clean Newton failure with a message.
enum class Status : int {
    ok = 0,
    inadmissible = 1,  ///< e.g. det F ≤ 0, NaN input
    failed = 2,        ///< any other failure of the law
};

inline const char* to_string(Status s) {
    switch (s) {
        case Status::ok: return "ok";
        case Status::inadmissible: return "inadmissible state (det F <= 0 or NaN input)";
        default: return "law evaluation failed";
    }
}

}  // namespace vfsim
