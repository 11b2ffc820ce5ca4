// NodeMass (fem/node_mass.hpp): M a node by node against Eigen's product with the transpose of
// the same CSC matrix, bit for bit, in 2D and 3D; and the matrices it must refuse.
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "fem/node_mass.hpp"

using vfsim::NodeMass;
using Sparse = NodeMass::Sparse;

namespace {

/// M_s ⊗ I_dim on `nodes` nodes: a symmetric scalar matrix with the diagonal and a few random
/// couplings per node, values of very different magnitudes (so a different order of the sums
/// would show in the last bits), on its own nonzeros only.
Sparse kron_mass(int nodes, int dim, std::mt19937& g) {
    std::uniform_int_distribution<int> pick(0, nodes - 1);
    std::uniform_real_distribution<double> value(-1.0, 1.0), exponent(-8.0, 8.0);
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < nodes; ++i) {
        const double d = std::pow(10.0, exponent(g));
        for (int c = 0; c < dim; ++c) t.emplace_back(dim * i + c, dim * i + c, d);
        for (int k = 0; k < 5; ++k) {
            const int j = pick(g);
            if (j == i) continue;
            const double m = value(g) * std::pow(10.0, exponent(g));
            for (int c = 0; c < dim; ++c) {
                t.emplace_back(dim * i + c, dim * j + c, m);
                t.emplace_back(dim * j + c, dim * i + c, m);
            }
        }
    }
    Sparse M(dim * nodes, dim * nodes);
    M.setFromTriplets(t.begin(), t.end());
    M.makeCompressed();
    return M;
}

template <int Dim>
void same_as_eigen(int nodes, unsigned seed) {
    std::mt19937 g(seed);
    const Sparse M = kron_mass(nodes, Dim, g);
    NodeMass nm;
    REQUIRE(nm.build(M, Dim));
    std::uniform_real_distribution<double> value(-1.0, 1.0), exponent(-6.0, 6.0);
    Eigen::VectorXd a(M.cols());
    for (int k = 0; k < a.size(); ++k) a[k] = value(g) * std::pow(10.0, exponent(g));
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(M.cols()), got = Eigen::VectorXd::Zero(M.cols());
    expected.noalias() += M.transpose() * a;
    nm.add_product<Dim>(a, got);
    int differ = 0;
    for (int k = 0; k < a.size(); ++k) differ += expected[k] != got[k];
    CHECK(differ == 0);
    // It adds to R (as the assembly's +=): twice is 2 M a.
    nm.add_product<Dim>(a, got);
    CHECK((got - 2 * expected).lpNorm<Eigen::Infinity>() <= 1e-15 * expected.lpNorm<Eigen::Infinity>() * 4);
}

}  // namespace

TEST_CASE("NodeMass: M a bitwise Eigen's transposed product, 2D and 3D", "[node_mass]") {
    same_as_eigen<2>(200, 1);
    same_as_eigen<2>(7, 2);
    same_as_eigen<3>(150, 3);
}

TEST_CASE("NodeMass: refuses a matrix that is not M_s ⊗ I_dim bit for bit", "[node_mass]") {
    std::mt19937 g(4);
    Sparse M = kron_mass(30, 2, g);
    NodeMass nm;
    SECTION("a y value one ulp off its x value") {
        const int k = M.outerIndexPtr()[7];  // column 7 = y of node 3
        M.valuePtr()[k] = std::nextafter(M.valuePtr()[k], 1e300);
        CHECK_FALSE(nm.build(M, 2));
        CHECK(nm.empty());
    }
    SECTION("a coupling of x to y") {
        Sparse C = M;
        C.coeffRef(0, 3) = 1.0;  // x of node 0 with y of node 1
        C.coeffRef(3, 0) = 1.0;
        C.makeCompressed();
        CHECK_FALSE(nm.build(C, 2));
    }
    SECTION("a size that is not a multiple of dim") { CHECK_FALSE(nm.build(M, 3)); }
    SECTION("the matrix itself") { CHECK(nm.build(M, 2)); }
}
