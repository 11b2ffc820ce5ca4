#pragma once
// Precomputed data of the P1 elements of one space dimension: Dim = 2, triangles in plane
// strain with 2-node line facets; Dim = 3, tetrahedra with 3-node triangle facets. Built once
// per mesh (System's constructor and finalize()); the assembly then reads only these arrays,
// with the dimension a compile-time constant of its loops.
#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()
#include <vfsim/types.hpp>

#include "fem/dof_map.hpp"
#include "mesh/mesh.hpp"

namespace vfsim {

template <int Dim>
struct P1Elements {
    static_assert(Dim == 2 || Dim == 3, "P1 triangles (2D) or tetrahedra (3D)");
    static constexpr int cell_nodes = Dim + 1;            ///< 3 or 4
    static constexpr int cell_dofs = Dim * cell_nodes;    ///< 6 or 12
    static constexpr int facet_nodes = Dim;               ///< 2 or 3
    static constexpr int facet_dofs = Dim * facet_nodes;  ///< 4 or 9
    /// Components of a symmetric tensor in Voigt order: 3 (xx, yy, xy) or 6 (xx, yy, zz, xy, yz, xz).
    static constexpr int voigt = Dim == 2 ? 3 : 6;
    using VecD = Eigen::Matrix<double, Dim, 1>;

    // Cells.
    std::vector<double> measure;                                  ///< area (m²) or volume (m³)
    std::vector<std::array<VecD, cell_nodes>> grad;               ///< ∇N_a (1/m), constant per cell
    std::vector<std::array<int, cell_dofs>> cell_dof;             ///< local → global unknown
    std::vector<std::array<int, cell_dofs * cell_dofs>> cell_nz;  ///< local block → value index
    // Facets (System::facets() order).
    std::vector<std::array<int, facet_dofs>> facet_dof;
    std::vector<std::array<int, facet_dofs * facet_dofs>> facet_nz;

    /// Measures, shape gradients and unknowns of every cell of `mesh` (positively oriented).
    void build_cells(const Mesh& mesh, const DofMap& dofs) {
        const int nc = mesh.num_cells();
        measure.resize(nc);
        grad.resize(nc);
        cell_dof.resize(nc);
        for (int c = 0; c < nc; ++c) {
            const auto& t = mesh.cells[c];
            if constexpr (Dim == 2) {
                const Vec3& x0 = mesh.nodes[t[0]];
                const Vec3& x1 = mesh.nodes[t[1]];
                const Vec3& x2 = mesh.nodes[t[2]];
                const double A2 = (x1 - x0).x() * (x2 - x0).y() - (x1 - x0).y() * (x2 - x0).x();
                measure[c] = 0.5 * A2;
                // ∇N_a = (rotated opposite edge) / 2A
                grad[c][0] = VecD(x1.y() - x2.y(), x2.x() - x1.x()) / A2;
                grad[c][1] = VecD(x2.y() - x0.y(), x0.x() - x2.x()) / A2;
                grad[c][2] = VecD(x0.y() - x1.y(), x1.x() - x0.x()) / A2;
            } else {
                const Vec3 e1 = mesh.nodes[t[1]] - mesh.nodes[t[0]];
                const Vec3 e2 = mesh.nodes[t[2]] - mesh.nodes[t[0]];
                const Vec3 e3 = mesh.nodes[t[3]] - mesh.nodes[t[0]];
                const double V6 = e1.dot(e2.cross(e3));  // 6 V
                measure[c] = V6 / 6.0;
                // ∇N_a for a = 1, 2, 3: the rows of [e1 e2 e3]⁻¹, i.e. the cross products of the
                // other two edges over 6V; ∇N_0 makes the gradients sum to zero.
                grad[c][1] = e2.cross(e3) / V6;
                grad[c][2] = e3.cross(e1) / V6;
                grad[c][3] = e1.cross(e2) / V6;
                grad[c][0] = -(grad[c][1] + grad[c][2] + grad[c][3]);
            }
            for (int a = 0; a < cell_nodes; ++a)
                for (int i = 0; i < Dim; ++i) cell_dof[c][Dim * a + i] = dofs.dof(t[a], i);
        }
    }

    /// F = I + Σ_a u_a ⊗ ∇N_a (1), embedded in 3×3 (F_zz = 1 in 2D).
    Mat3 deformation_gradient(int c, const Eigen::VectorXd& u) const {
        Mat3 F = Mat3::Identity();
        const auto& g = grad[c];
        const auto& dof = cell_dof[c];
        for (int a = 0; a < cell_nodes; ++a)
            for (int i = 0; i < Dim; ++i)
                for (int J = 0; J < Dim; ++J) F(i, J) += u[dof[Dim * a + i]] * g[a][J];
        return F;
    }

    /// ε̇ = sym Σ_a v_a ⊗ ∇N_a (1/s), 3×3 (zero z row and column in 2D).
    Mat3 strain_rate(int c, const Eigen::VectorXd& v) const {
        Mat3 L = Mat3::Zero();
        const auto& g = grad[c];
        const auto& dof = cell_dof[c];
        for (int a = 0; a < cell_nodes; ++a)
            for (int i = 0; i < Dim; ++i)
                for (int J = 0; J < Dim; ++J) L(i, J) += v[dof[Dim * a + i]] * g[a][J];
        return 0.5 * (L + L.transpose());
    }
};

}  // namespace vfsim
