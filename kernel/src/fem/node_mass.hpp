#pragma once
// The product M a of the consistent mass matrix, node by node. M = M_s ⊗ I_dim: it couples
// the same component of two nodes only, with one value m_ij for all components, and the
// unknowns are interleaved per node (dof = dim·node + i, fem/dof_map.hpp). So one pass over the
// scalar nodal matrix M_s gives all dim components of a node's row at once: half (2D) or a
// third (3D) of the index and value loads of the sparse product, and dim independent sums in
// flight instead of one chain of additions per row. Each component's sum has the terms, the
// order and the zero start of Eigen's product with the transpose of M's CSC storage (one dot
// product per row, M being symmetric), so the result is the same bit for bit.
#include <vector>

#include <Eigen/Sparse>

namespace vfsim {

class NodeMass {
public:
    using Sparse = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

    /// From M on its own nonzeros (symmetric; columns sorted). Returns false, and stays empty,
    /// unless M is M_s ⊗ I_dim bit for bit on the interleaved numbering.
    bool build(const Sparse& M, int dim) {
        start_.clear(), neighbour_.clear(), value_.clear(), dim_ = 0;
        if (dim < 1 || M.cols() % dim != 0 || M.rows() != M.cols() || !M.isCompressed()) return false;
        const int* outer = M.outerIndexPtr();
        const int* inner = M.innerIndexPtr();
        const double* val = M.valuePtr();
        const int nodes = static_cast<int>(M.cols()) / dim;
        start_.reserve(nodes + 1);
        start_.push_back(0);
        for (int node = 0; node < nodes; ++node) {
            const int x = dim * node, count = outer[x + 1] - outer[x];
            for (int i = 1; i < dim; ++i)
                if (outer[x + i + 1] - outer[x + i] != count) return fail();
            for (int k = 0; k < count; ++k) {
                const int row = inner[outer[x] + k];
                if (row % dim != 0) return fail();
                for (int i = 1; i < dim; ++i)
                    if (inner[outer[x + i] + k] != row + i || val[outer[x + i] + k] != val[outer[x] + k]) return fail();
                neighbour_.push_back(row);
                value_.push_back(val[outer[x] + k]);
            }
            start_.push_back(static_cast<int>(neighbour_.size()));
        }
        dim_ = dim;
        return true;
    }

    bool empty() const { return dim_ == 0; }

    /// R += M a (R and a of size dim·nodes). Dim must be the dim of build().
    template <int Dim>
    void add_product(const Eigen::VectorXd& a, Eigen::VectorXd& R) const {
        const double* x = a.data();
        double* r = R.data();
        const int nodes = static_cast<int>(start_.size()) - 1;
        for (int node = 0; node < nodes; ++node) {
            double s[Dim] = {};
            for (int k = start_[node]; k < start_[node + 1]; ++k) {
                const double m = value_[k];
                const double* xj = x + neighbour_[k];
                for (int i = 0; i < Dim; ++i) s[i] += m * xj[i];
            }
            for (int i = 0; i < Dim; ++i) r[Dim * node + i] += s[i];
        }
    }

private:
    bool fail() {
        start_.clear(), neighbour_.clear(), value_.clear(), dim_ = 0;
        return false;
    }
    int dim_ = 0;
    std::vector<int> start_;      ///< per node: its entries [start_[n], start_[n + 1])
    std::vector<int> neighbour_;  ///< the x unknown of the coupled node, ascending per node
    std::vector<double> value_;   ///< m_ij (kg/m in 2D, kg in 3D)
};

}  // namespace vfsim
