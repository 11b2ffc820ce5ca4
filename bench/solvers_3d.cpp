// Sparse direct solvers on a 3D vfsim Jacobian (issue 12, "Speed"): KLU (AMD / COLAMD, with
// and without BTF), UMFPACK and CHOLMOD (supernodal, on the symmetric part) on the time-step
// tangent of a deck's model at its static swollen state. Prints per solver: the analysis, a
// fresh numeric factorisation, a refactorisation (KLU: the same pivots) and a solve, in ms
// (median of `reps`), and the factor's nonzeros.
//
//   build/bench/bench_solvers_3d inputs/decks/m5_3d_swelling.toml [reps]
//
// The matrix is the one the Newmark steps factorise: K(u_static) + c_v C + c_a M with the
// deck's Δt (β = ¼, γ = ½), Dirichlet rows and columns as the kernel leaves them.
#include <suitesparse/cholmod.h>
#include <suitesparse/klu.h>
#include <suitesparse/umfpack.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "drivers/static_solve.hpp"
#include "input/deck.hpp"
#include "plugins/loader.hpp"
#include "run/simulation.hpp"

using namespace vfsim;

namespace {

double median_ms(int reps, const std::function<void()>& f) {
    std::vector<double> t;
    for (int r = 0; r < reps; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

// KLU's user ordering (ordering = 3): METIS nested dissection of the block's pattern, which
// is symmetric for a finite-element tangent, through CHOLMOD (Debian's CHOLMOD links METIS).
int metis_order(int n, int* Ap, int* Ai, int* perm, klu_common* kc) {
    auto* cc = static_cast<cholmod_common*>(kc->user_data);
    cholmod_sparse M{};
    M.nrow = M.ncol = static_cast<size_t>(n);
    M.nzmax = static_cast<size_t>(Ap[n]);
    M.p = Ap, M.i = Ai, M.x = nullptr, M.nz = nullptr, M.z = nullptr;
    M.stype = 1;  // the pattern is symmetric: the upper part describes it
    M.itype = CHOLMOD_INT, M.xtype = CHOLMOD_PATTERN, M.dtype = CHOLMOD_DOUBLE;
    M.sorted = 1, M.packed = 1;
    if (!cholmod_metis(&M, nullptr, 0, 1, perm, cc)) return 0;
    return Ap[n] * 10;  // KLU only uses this as a first guess of the factor's size
}

void klu_case(const SparseMatrix& A, const Vector& b, int ordering, int btf, int reps) {
    klu_common c;
    klu_defaults(&c);
    c.ordering = ordering;
    c.btf = btf;
    cholmod_common cc;
    cholmod_start(&cc);
    if (ordering == 3) c.user_order = metis_order, c.user_data = &cc;
    const int n = static_cast<int>(A.rows());
    int* Ap = const_cast<int*>(A.outerIndexPtr());
    int* Ai = const_cast<int*>(A.innerIndexPtr());
    double* Ax = const_cast<double*>(A.valuePtr());
    klu_symbolic* S = nullptr;
    klu_numeric* N = nullptr;
    const double t_an = median_ms(reps, [&] {
        if (S) klu_free_symbolic(&S, &c);
        S = klu_analyze(n, Ap, Ai, &c);
    });
    const double t_fac = median_ms(reps, [&] {
        if (N) klu_free_numeric(&N, &c);
        N = klu_factor(Ap, Ai, Ax, S, &c);
    });
    const double t_ref = median_ms(reps, [&] { klu_refactor(Ap, Ai, Ax, S, N, &c); });
    Vector x = b;
    const double t_sol = median_ms(reps, [&] {
        x = b;
        klu_solve(S, N, n, 1, x.data(), &c);
    });
    const double res = (A * x - b).norm() / b.norm();
    std::printf("%-28s %9.2f %9.2f %9.2f %9.2f %12ld   %.1e\n",
                ("KLU " +
                 std::string(ordering == 0   ? "AMD"
                             : ordering == 1 ? "COLAMD"
                                             : "METIS") +
                 (btf ? " +BTF" : " no BTF"))
                    .c_str(),
                t_an, t_fac, t_ref, t_sol, static_cast<long>(N->lnz + N->unz), res);
    klu_free_numeric(&N, &c);
    klu_free_symbolic(&S, &c);
    cholmod_finish(&cc);
}

void umfpack_case(const SparseMatrix& A, const Vector& b, int ordering, int reps) {
    const int n = static_cast<int>(A.rows());
    const int* Ap = A.outerIndexPtr();
    const int* Ai = A.innerIndexPtr();
    const double* Ax = A.valuePtr();
    double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
    umfpack_di_defaults(control);
    control[UMFPACK_ORDERING] = ordering;
    void *S = nullptr, *N = nullptr;
    const double t_an = median_ms(reps, [&] {
        if (S) umfpack_di_free_symbolic(&S);
        umfpack_di_symbolic(n, n, Ap, Ai, Ax, &S, control, info);
    });
    const double t_fac = median_ms(reps, [&] {
        if (N) umfpack_di_free_numeric(&N);
        umfpack_di_numeric(Ap, Ai, Ax, S, &N, control, info);
    });
    const double lu = info[UMFPACK_LNZ] + info[UMFPACK_UNZ];
    Vector x(n);
    const double t_sol =
        median_ms(reps, [&] { umfpack_di_solve(UMFPACK_A, Ap, Ai, Ax, x.data(), b.data(), N, control, info); });
    const double res = (A * x - b).norm() / b.norm();
    std::printf("%-28s %9.2f %9.2f %9s %9.2f %12.0f   %.1e\n",
                ordering == UMFPACK_ORDERING_METIS ? "UMFPACK METIS" : "UMFPACK (default)", t_an, t_fac, "-", t_sol, lu,
                res);
    umfpack_di_free_numeric(&N);
    umfpack_di_free_symbolic(&S);
}

void cholmod_case(const SparseMatrix& A, const Vector& b, int reps) {
    // The symmetric part (A + Aᵀ)/2: its factor is what a symmetric solver would use, so the
    // solve is timed; the residual against A shows how far the symmetric part is from A.
    SparseMatrix Sym = SparseMatrix(0.5 * (SparseMatrix(A.transpose()) + A));
    Sym.makeCompressed();
    cholmod_common c;
    cholmod_start(&c);
    c.supernodal = CHOLMOD_SUPERNODAL;
    cholmod_sparse M;
    M.nrow = M.ncol = Sym.rows();
    M.nzmax = Sym.nonZeros();
    M.p = const_cast<int*>(Sym.outerIndexPtr());
    M.i = const_cast<int*>(Sym.innerIndexPtr());
    M.x = Sym.valuePtr();
    M.nz = nullptr, M.z = nullptr;
    M.stype = 1;  // use the upper part
    M.itype = CHOLMOD_INT, M.xtype = CHOLMOD_REAL, M.dtype = CHOLMOD_DOUBLE;
    M.sorted = 1, M.packed = 1;
    cholmod_factor* L = nullptr;
    const double t_an = median_ms(reps, [&] {
        if (L) cholmod_free_factor(&L, &c);
        L = cholmod_analyze(&M, &c);
    });
    const double t_fac = median_ms(reps, [&] { cholmod_factorize(&M, L, &c); });
    cholmod_dense B;
    B.nrow = Sym.rows(), B.ncol = 1, B.nzmax = Sym.rows(), B.d = Sym.rows();
    B.x = const_cast<double*>(b.data()), B.z = nullptr, B.xtype = CHOLMOD_REAL, B.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* X = nullptr;
    const double t_sol = median_ms(reps, [&] {
        if (X) cholmod_free_dense(&X, &c);
        X = cholmod_solve(CHOLMOD_A, L, &B, &c);
    });
    Eigen::Map<Vector> x(static_cast<double*>(X->x), Sym.rows());
    const double res = (A * x - b).norm() / b.norm();
    std::printf("%-28s %9.2f %9.2f %9s %9.2f %12.0f   %.1e (vs A)\n", "CHOLMOD supernodal (sym)", t_an, t_fac, "-",
                t_sol, c.lnz, res);
    cholmod_free_dense(&X, &c);
    cholmod_free_factor(&L, &c);
    cholmod_finish(&c);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s DECK [reps]\n", argv[0]);
        return 2;
    }
    const int reps = argc > 2 ? std::stoi(argv[2]) : 5;
    PluginManager pm;
    pm.load_default_folders();
    Deck deck = Deck::load(argv[1]);
    load_deck_plugins(pm, deck);
    const int load_steps = static_cast<int>(deck.root()["static"]["load_steps"].value_or(int64_t{1}));
    const double dt = deck.root()["time"]["dt"].value_or(5e-5);
    Simulation sim(pm, std::move(deck));
    System& sys = sim.system();
    Vector u;
    SparseMatrix J = sys.pattern();
    KluSolver solver;
    NewtonSettings ns;
    if (!solve_static(sys, u, load_steps, J, solver, ns).converged) {
        std::fprintf(stderr, "static solve failed\n");
        return 3;
    }
    Vector v = Vector::Zero(sys.num_dofs()), a = v, R(sys.num_dofs());
    AssemblyRequest q{&u, &v, &a, 2.0 / dt, 4.0 / (dt * dt)};
    sys.assemble(q, R, &J);
    Vector b = Vector::Ones(sys.num_dofs());
    std::printf("%d unknowns, %ld nonzeros in J (dt = %g s)\n\n", sys.num_dofs(), static_cast<long>(J.nonZeros()), dt);
    std::printf("%-28s %9s %9s %9s %9s %12s   %s\n", "solver", "analyse", "factor", "refactor", "solve", "nnz(L+U)",
                "rel. residual");
    klu_case(J, b, 0, 1, reps);
    klu_case(J, b, 1, 1, reps);
    klu_case(J, b, 3, 0, reps);
    umfpack_case(J, b, UMFPACK_ORDERING_AMD, reps);
    umfpack_case(J, b, UMFPACK_ORDERING_METIS, reps);
    cholmod_case(J, b, reps);
    return 0;
}
