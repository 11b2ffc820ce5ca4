#pragma once
// The numbering of the unknowns: node n, component i (0 = x, 1 = y, 2 = z) ↔ one entry of
// the global vectors u, u̇, ü, R (m, m/s, m/s², N/m in 2D or N in 3D). The only place in the
// kernel that knows how unknowns are laid out; everything else asks it.
//
// Layout: interleaved, dof(n, i) = dim·n + i, so a node's components sit together (a small
// bandwidth for the sparse factorisation) and 2D results are those of the earlier 2·n + i.
#include <array>
#include <string>

#include <Eigen/Core>
#include <vfsim/types.hpp>

namespace vfsim {

class DofMap {
public:
    DofMap() = default;
    /// `dim` components (2 or 3) on each of `num_nodes` nodes; throws vfsim::Error otherwise.
    DofMap(int dim, int num_nodes);

    int dim() const { return dim_; }
    int num_nodes() const { return num_nodes_; }
    int size() const { return dim_ * num_nodes_; }  ///< number of unknowns

    /// The unknown of component i (0 ≤ i < dim) of node n.
    int dof(int node, int comp) const { return dim_ * node + comp; }
    /// The node and component of an unknown (the inverse of dof()).
    int node_of(int d) const { return d / dim_; }
    int component_of(int d) const { return d % dim_; }

    /// A node's vector from a global vector (z = 0 in 2D).
    Vec3 node_vector(const Eigen::VectorXd& x, int node) const {
        const int d = dim_ * node;
        return Vec3(x[d], x[d + 1], dim_ == 3 ? x[d + 2] : 0.0);
    }
    /// The same with the dimension known at compile time (the assembly's hot loops).
    template <int Dim>
    Eigen::Matrix<double, Dim, 1> node_block(const Eigen::VectorXd& x, int node) const {
        return x.segment<Dim>(Dim * node);
    }

    /// Components named by letters ("x", "yz", "xyz" …) as flags; throws vfsim::Error naming
    /// the letter for a letter other than x, y, z, and for 'z' on a 2D model.
    std::array<bool, 3> components(const std::string& letters) const;

private:
    int dim_ = 2;
    int num_nodes_ = 0;
};

}  // namespace vfsim
