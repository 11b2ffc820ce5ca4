// The sparse LU's two orderings (solve/klu_solver): both solve a 3D problem to round-off, METIS
// nested dissection leaves less fill than AMD on a 3D grid (why the 3D default is METIS), and a
// snapshot restores the METIS factorisation bit for bit, as checkpoints need; and a new pattern
// in the old matrix's storage gets a new analysis (the pattern is compared by content).
#include <catch2/catch.hpp>

#include <cstring>
#include <vector>

#include <Eigen/SparseCore>

#include "solve/klu_solver.hpp"

using namespace vfsim;
using Sparse = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

namespace {

/// A non-symmetric 7-point operator on an n³ grid (symmetric pattern, as a finite-element
/// tangent has): diagonally dominant, so any pivot order is stable.
Sparse grid_operator(int n, double skew) {
    std::vector<Eigen::Triplet<double>> t;
    auto id = [n](int i, int j, int k) { return (k * n + j) * n + i; };
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const int r = id(i, j, k);
                t.emplace_back(r, r, 7.0);
                const int nb[3][3] = {{i + 1, j, k}, {i, j + 1, k}, {i, j, k + 1}};
                for (const auto& q : nb) {
                    if (q[0] >= n || q[1] >= n || q[2] >= n) continue;
                    const int c = id(q[0], q[1], q[2]);
                    t.emplace_back(r, c, -1.0 + skew);
                    t.emplace_back(c, r, -1.0 - skew);
                }
            }
    Sparse A(n * n * n, n * n * n);
    A.setFromTriplets(t.begin(), t.end());
    A.makeCompressed();
    return A;
}

}  // namespace

TEST_CASE("METIS and AMD orderings solve a 3D operator to round-off; METIS fills less", "[klu][ordering]") {
    const Sparse A = grid_operator(14, 0.2);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0);
    long fill[2] = {0, 0};
    for (int o = 0; o < 2; ++o) {
        KluSolver s;
        s.set_ordering(o == 0 ? LuOrdering::amd : LuOrdering::metis);
        REQUIRE(s.factor(A));
        Eigen::VectorXd x = b;
        s.solve(x);
        CHECK((A * x - b).norm() <= 1e-13 * b.norm());
        fill[o] = s.factor_nonzeros();
    }
    INFO("nnz(L+U): AMD " << fill[0] << ", METIS " << fill[1]);
    CHECK(fill[1] < fill[0]);
}

TEST_CASE("a restored METIS factorisation solves bit for bit as the original", "[klu][ordering]") {
    Sparse A = grid_operator(8, 0.1);
    KluSolver original;
    original.set_ordering(LuOrdering::metis);
    REQUIRE(original.factor(A));
    const Sparse A2 = grid_operator(8, 0.3);  // same pattern: a refactorisation with the old pivots
    std::copy(A2.valuePtr(), A2.valuePtr() + A2.nonZeros(), A.valuePtr());
    REQUIRE(original.factor(A));
    const KluSnapshot snap = original.snapshot();

    Sparse A_restart = grid_operator(8, 0.0);
    KluSolver restored;
    restored.set_ordering(LuOrdering::metis);
    restored.restore(A_restart, snap);
    Eigen::VectorXd b1 = Eigen::VectorXd::LinSpaced(A.rows(), 1.0, 2.0), b2 = b1;
    original.solve(b1);
    restored.solve(b2);
    CHECK(std::memcmp(b1.data(), b2.data(), sizeof(double) * static_cast<std::size_t>(b1.size())) == 0);
    CHECK(restored.factor_nonzeros() == original.factor_nonzeros());
}

TEST_CASE("a different pattern in the same storage is analysed anew", "[klu]") {
    // Two 3×3 matrices with 7 nonzeros each but different patterns; the second is written into
    // the first's arrays, so the matrix object (and its addresses) stays the same.
    auto make = [](const std::vector<Eigen::Triplet<double>>& t) {
        Sparse A(3, 3);
        A.setFromTriplets(t.begin(), t.end());
        A.makeCompressed();
        return A;
    };
    Sparse A = make({{0, 0, 4}, {1, 1, 4}, {2, 2, 4}, {0, 1, 1}, {1, 0, 1}, {1, 2, 1}, {2, 1, 1}});
    const Sparse B = make({{0, 0, 4}, {1, 1, 4}, {2, 2, 4}, {0, 2, 1}, {2, 0, 1}, {1, 2, 2}, {2, 1, 1}});
    REQUIRE(A.nonZeros() == B.nonZeros());
    KluSolver s;
    REQUIRE(s.factor(A));
    const int* outer = A.outerIndexPtr();
    std::copy(B.outerIndexPtr(), B.outerIndexPtr() + 4, A.outerIndexPtr());
    std::copy(B.innerIndexPtr(), B.innerIndexPtr() + B.nonZeros(), A.innerIndexPtr());
    std::copy(B.valuePtr(), B.valuePtr() + B.nonZeros(), A.valuePtr());
    REQUIRE(A.outerIndexPtr() == outer);
    REQUIRE(s.factor(A));
    Eigen::VectorXd b(3), x(3);
    b << 1.0, -2.0, 0.5;
    x = b;
    s.solve(x);
    CHECK((B * x - b).norm() <= 1e-14 * b.norm());
}
