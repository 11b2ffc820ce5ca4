// The floor of a time step (issue 16): a lean kernel written only to measure what the same
// problem costs without the framework — the deck's mesh, the same KLU (the same ordering),
// precomputed shape gradients and scatter maps, the swelling Saint Venant–Kirchhoff +
// Kelvin–Voigt law, the follower pressure and the cubic-penalty contact written out for the
// dimension at compile time, the linear membrane as each facet's constant stiffness
// (floor_surfaces.hpp), no plugin called while timing. It times, in µs (median of batches):
//
//   residual      R = M ü + f_visc(u̇) + f_el(u) + f_m(u) + f_p(u) + f_c(u)   (Dirichlet rows zero)
//   residual+J    the same and J = c_a M + c_v C + K_m + K_el(u) + K_p(u) + K_c(u)
//                 (c_a M + c_v C + K_m, the membrane being linear, precomputed once)
//   solve         one solve with the reused factors
//   refactor      one numeric refactorisation of J (KluSolver::factor, as vfsim calls it)
//
// and checks that its residual and Jacobian are vfsim's (System::assemble of the deck's whole
// system, with the flow's pressures of the static state and a contact plane lowered so that
// nodes penetrate) on one state, to round-off: a floor that computed something else would not
// be a floor. The timings use the flow's pressures and the deck's own plane (no node in
// contact at the static state), as an open-phase step sees them. The flow's own evaluation,
// once per step, is not in the floor. bench/run_bench.py turns the figures into
// "floor ms per step" for vfsim's own iteration counts:
//   floor = (it + 1)·residual + f·(residual+J − residual + refactor) + it·solve
// with it solves and f factorisations per step.
//
//   build/bench/bench_floor_kernel DECK [--set key=value ...] [--json] [--check] [--batches N]
//
// --check: only the comparison with vfsim (exit 1 if the relative difference exceeds 1e-12).
// The law must be swelling_svk or swelling_svk_power with kelvin_voigt in every region, the
// surface laws linear (the epithelium membrane) and the contact law (one block at most)
// cubic_penalty.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <vfsim/error.hpp>

#include "drivers/static_solve.hpp"
#include "fem/node_mass.hpp"
#include "floor_surfaces.hpp"
#include "input/deck.hpp"
#include "plugins/loader.hpp"
#include "run/outputs.hpp"
#include "run/simulation.hpp"

using namespace vfsim;

namespace {

/// Law constants of one region: S = c [λ tr(Ē) I + 2μ Ē], Ē = a E + ½(a − 1) I₃, σ_v = η ε̇.
struct FloorLaw {
    double lambda = 0, mu = 0;  ///< Pa
    double a = 1, c = 1;        ///< v^(−2/3), stiffness factor c_v (1)
    double eta = 0;             ///< Pa·s
};

template <int Dim>
struct FloorKernel {
    static constexpr int nn = Dim + 1, nd = Dim * nn, nv = Dim == 2 ? 3 : 6;
    using MatD = Eigen::Matrix<double, Dim, Dim>;
    using VecD = Eigen::Matrix<double, Dim, 1>;
    int n = 0;    ///< unknowns; R has one more entry (n), where constrained rows scatter to
    int nnz = 0;  ///< values of J; one more (nnz) takes the constrained rows' entries
    std::vector<double> area;
    std::vector<std::array<VecD, nn>> grad;
    std::vector<std::array<int, nd>> dof, rdof;  ///< gather / scatter (constrained → n)
    std::vector<std::array<int, nd * nd>> nz;    ///< scatter of the cell block (constrained rows → nnz)
    std::vector<FloorLaw> law;                   ///< per cell
    std::vector<int> constrained;
    SparseMatrix mass;         ///< M without the zeros of the Jacobian's pattern (for M a)
    NodeMass node_mass;        ///< M a node by node
    std::vector<double> base;  ///< c_a M + c_v C_visc + K_m with identity Dirichlet rows, + trash slot
    floor_bench::FloorSurfaces<Dim> surf;

    void build(const System& sys, const Deck& deck, const std::vector<FloorLaw>& region_law, double c_v, double c_a) {
        const int nc = sys.mesh().num_cells();
        n = sys.num_dofs();
        const SparseMatrix& P = sys.pattern();
        nnz = static_cast<int>(P.nonZeros());
        mass = sys.mass().pruned(0.0);  // M a on M's own nonzeros (vfsim's System does the same)
        node_mass.build(mass, Dim);
        const SparseMatrix& M = sys.mass();  // on the Jacobian's pattern, for base
        area.resize(nc), grad.resize(nc), dof.resize(nc), rdof.resize(nc), nz.resize(nc), law.resize(nc);
        const auto& fixed = sys.constrained();
        for (int d = 0; d < n; ++d)
            if (fixed[d]) constrained.push_back(d);
        auto value_index = [&](int row, int col) {
            const int* begin = P.innerIndexPtr() + P.outerIndexPtr()[col];
            const int* end = P.innerIndexPtr() + P.outerIndexPtr()[col + 1];
            return static_cast<int>(std::lower_bound(begin, end, row) - P.innerIndexPtr());
        };
        for (int c = 0; c < nc; ++c) {
            area[c] = sys.cell_measure(c);
            law[c] = region_law[sys.cell_region()[c]];
            for (int a = 0; a < nn; ++a) {
                const Vec3 g = sys.shape_gradient(c, a);
                for (int J = 0; J < Dim; ++J) grad[c][a][J] = g[J];
                for (int i = 0; i < Dim; ++i) dof[c][Dim * a + i] = sys.dofs().dof(sys.mesh().cells[c][a], i);
            }
            for (int p = 0; p < nd; ++p) rdof[c][p] = fixed[dof[c][p]] ? n : dof[c][p];
            for (int p = 0; p < nd; ++p)
                for (int q = 0; q < nd; ++q)
                    nz[c][nd * p + q] = fixed[dof[c][p]] ? nnz : value_index(dof[c][p], dof[c][q]);
        }
        // The constant part of J: c_a M + c_v C_visc (C_visc = Σ A B0ᵀ D_v B0), Dirichlet rows identity.
        base.assign(nnz + 1, 0.0);
        for (int k = 0; k < nnz; ++k) base[k] = c_a * M.valuePtr()[k];
        for (int c = 0; c < nc; ++c) {
            Eigen::Matrix<double, nv, nd> B0 = Eigen::Matrix<double, nv, nd>::Zero();
            for (int a = 0; a < nn; ++a) {
                const auto& g = grad[c][a];
                for (int p = 0; p < Dim; ++p) B0(p, Dim * a + p) = g[p];
                if constexpr (Dim == 2) {
                    B0(2, 2 * a) = g[1], B0(2, 2 * a + 1) = g[0];
                } else {
                    B0(3, 3 * a) = g[1], B0(3, 3 * a + 1) = g[0];
                    B0(4, 3 * a + 1) = g[2], B0(4, 3 * a + 2) = g[1];
                    B0(5, 3 * a) = g[2], B0(5, 3 * a + 2) = g[0];
                }
            }
            Eigen::Matrix<double, nv, 1> dv = Eigen::Matrix<double, nv, 1>::Constant(law[c].eta);
            dv.template tail<nv - Dim>() *= 0.5;
            const Eigen::Matrix<double, nd, nd> Ce = (c_v * area[c]) * B0.transpose() * dv.asDiagonal() * B0;
            for (int k = 0; k < nd * nd; ++k) base[nz[c][k]] += Ce(k / nd, k % nd);
        }
        surf.build(sys, deck, n, nnz, value_index);
        surf.add_constant(base);
        for (int col = 0; col < n; ++col)
            for (int k = P.outerIndexPtr()[col]; k < P.outerIndexPtr()[col + 1]; ++k) {
                const int row = P.innerIndexPtr()[k];
                if (fixed[row]) base[k] = row == col ? 1.0 : 0.0;
            }
    }

    /// R (size n + 1) and, if K (size nnz + 1), the values of J. False on an inverted cell.
    bool evaluate(const Vector& u, const Vector& v, const Vector& acc, Vector& R, double* K) const {
        R.setZero();
        if (node_mass.empty())
            R.head(n).noalias() += mass.transpose() * acc;  // M symmetric: one dot product per row
        else
            node_mass.add_product<Dim>(acc, R);  // the same, node by node (fem/node_mass.hpp), as vfsim does
        if (K) std::memcpy(K, base.data(), sizeof(double) * (nnz + 1));
        const int nc = static_cast<int>(area.size());
        for (int c = 0; c < nc; ++c) {
            const auto& g = grad[c];
            const auto& d = dof[c];
            const FloorLaw& L = law[c];
            const double A = area[c];
            MatD F = MatD::Identity(), Lv = MatD::Zero();
            for (int a = 0; a < nn; ++a) {
                const VecD ua = u.segment<Dim>(d[Dim * a]);
                const VecD va = v.segment<Dim>(d[Dim * a]);
                F.noalias() += ua * g[a].transpose();
                Lv.noalias() += va * g[a].transpose();
            }
            if (!(F.determinant() > 0)) return false;
            const MatD E = 0.5 * (F.transpose() * F - MatD::Identity());
            const MatD Eb = L.a * E + (0.5 * (L.a - 1.0)) * MatD::Identity();
            const double tr = Eb.trace() + (Dim == 2 ? 0.5 * (L.a - 1.0) : 0.0);  // Ē_zz of plane strain
            const MatD S = L.c * (L.lambda * tr * MatD::Identity() + 2 * L.mu * Eb);
            const MatD sig = (0.5 * L.eta) * (Lv + Lv.transpose());
            const MatD P = A * (F * S + sig);
            const auto& rd = rdof[c];
            for (int a = 0; a < nn; ++a) {
                const VecD fa = P * g[a];
                for (int i = 0; i < Dim; ++i) R[rd[Dim * a + i]] += fa[i];
            }
            if (!K) continue;
            // A [Bᵀ D B + (∇N_a·S∇N_b) I], D = c a (λ I⊗I + 2μ 𝕀) in Voigt form (shears doubled in B).
            Eigen::Matrix<double, nv, nd> B;
            for (int a = 0; a < nn; ++a)
                for (int i = 0; i < Dim; ++i) {
                    const int col = Dim * a + i;
                    for (int p = 0; p < Dim; ++p) B(p, col) = F(i, p) * g[a][p];
                    if constexpr (Dim == 2) {
                        B(2, col) = F(i, 0) * g[a][1] + F(i, 1) * g[a][0];
                    } else {
                        B(3, col) = F(i, 0) * g[a][1] + F(i, 1) * g[a][0];
                        B(4, col) = F(i, 1) * g[a][2] + F(i, 2) * g[a][1];
                        B(5, col) = F(i, 0) * g[a][2] + F(i, 2) * g[a][0];
                    }
                }
            const double ca = A * L.c * L.a;
            Eigen::Matrix<double, nv, nd> DB;
            const Eigen::Matrix<double, 1, nd> trB = B.template topRows<Dim>().colwise().sum();
            for (int p = 0; p < Dim; ++p) DB.row(p) = ca * (L.lambda * trB + 2 * L.mu * B.row(p));
            DB.template bottomRows<nv - Dim>() = (ca * L.mu) * B.template bottomRows<nv - Dim>();
            Eigen::Matrix<double, nd, nd> Ke = B.transpose() * DB;
            const Eigen::Matrix<double, Dim, nn> G = [&] {
                Eigen::Matrix<double, Dim, nn> m;
                for (int a = 0; a < nn; ++a) m.col(a) = g[a];
                return m;
            }();
            const Eigen::Matrix<double, nn, nn> gSg = A * G.transpose() * S * G;
            for (int a = 0; a < nn; ++a)
                for (int b = 0; b < nn; ++b)
                    for (int i = 0; i < Dim; ++i) Ke(Dim * a + i, Dim * b + i) += gSg(a, b);
            const auto& map = nz[c];
            for (int k = 0; k < nd * nd; ++k) K[map[k]] += Ke(k / nd, k % nd);
        }
        surf.add(u, R, K);
        for (int dd : constrained) R[dd] = 0.0;
        return true;
    }
};

/// The law constants of each region from the deck's [[region]] tables (swelling_svk + kelvin_voigt).
std::vector<FloorLaw> region_laws(const Deck& deck, const System& sys) {
    const toml::array* regions = deck.root()["region"].as_array();
    std::vector<FloorLaw> out;
    for (size_t i = 0; i < sys.regions().size(); ++i) {
        const toml::table& r = *regions->at(i).as_table();
        const toml::table& m = *r["material"].as_table();
        const std::string type = m["type"].value_or(std::string());
        // swelling_svk (stiffness_law linear by default, or power) or swelling_svk_power (ν = 0.45 by default)
        const bool power = type == "swelling_svk_power" ||
                           (type == "swelling_svk" && m["stiffness_law"].value_or(std::string()) == "power");
        if ((type != "swelling_svk" && type != "swelling_svk_power") ||
            r["viscosity"]["type"].value_or(std::string()) != "kelvin_voigt" ||
            !sys.regions()[i].cell_materials.empty())
            throw Error("bench_floor_kernel: region " + sys.regions()[i].name +
                        ": the floor knows swelling_svk(_power) + kelvin_voigt only");
        const double E = m["E"].value_or(0.0), nu = m["nu"].value_or(type == "swelling_svk_power" ? 0.45 : 0.4),
                     v = m["v"].value_or(1.0), ms = m["m_slope"].value_or(0.0);
        FloorLaw L;
        L.lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
        L.mu = E / (2 * (1 + nu));
        const double cb = std::cbrt(v);
        L.a = 1.0 / (cb * cb);
        L.c = (power ? std::pow(v, ms) : ms * (v - 1.0) + 1.0) * cb;
        L.eta = r["viscosity"]["eta"].value_or(0.0);
        out.push_back(L);
    }
    return out;
}

/// Median over `batches` of the mean µs of `reps` calls.
double median_us(int batches, int reps, const std::function<void()>& f) {
    std::vector<double> t;
    for (int b = 0; b < batches; ++b) {
        const auto t0 = std::chrono::steady_clock::now();
        for (int r = 0; r < reps; ++r) f();
        t.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / reps);
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

template <int Dim>
int run(Simulation& sim, const Deck& deck, bool json, bool check_only, int batches) {
    System& sys = sim.system();
    const RunSettings& rs = sim.model().settings;
    const double dt = rs.dt > 0 ? rs.dt : 1.25e-5;
    const double gamma = rs.gamma > 0 ? rs.gamma : 0.5, beta = rs.beta > 0 ? rs.beta : 0.25;
    const double c_v = gamma / (beta * dt), c_a = 1.0 / (beta * dt * dt);
    const std::vector<FloorLaw> laws = region_laws(deck, sys);
    const int n = sys.num_dofs();

    // The static swollen equilibrium (as the time steps see it; u = 0 for --check), then the
    // flow's pressures and the contact plane of that state, as the run sets them up.
    Vector u = Vector::Zero(n);
    SparseMatrix J = sys.pattern();
    KluSolver solver;
    solver.set_ordering(rs.ordering);
    if (!check_only) {
        NewtonSettings ns;
        if (!solve_static(sys, u, std::max(rs.load_steps, 1), J, solver, ns).converged) {
            std::fprintf(stderr, "bench_floor_kernel: the static solve failed\n");
            return 3;
        }
    }
    Model& model = sim.model();
    {
        Summary scratch;
        RunResults results(scratch);
        model.couplings.setup(sys, u, dt, results, model.constants);
        model.contacts.place_planes(sys, model.constants);
        std::string why;
        if (!model.couplings.start(sys, u, 0.0, model.signals, why) ||
            !model.couplings.evaluate(sys, u, 1, dt, dt, model.signals, why)) {
            std::fprintf(stderr, "bench_floor_kernel: the flow failed at the static state: %s\n", why.c_str());
            return 3;
        }
        model.couplings.commit(sys);  // the flow's pressures onto the system's pressure terms
    }
    FloorKernel<Dim> fk;
    fk.build(sys, deck, laws, c_v, c_a);
    if (!sys.contacts().empty()) fk.surf.plane = sys.contacts()[0].plane;

    // The state: that equilibrium plus a small random perturbation, with random velocity and
    // acceleration so every term counts.
    std::mt19937 gen(16);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    double h = 1e300;  // a length below every cell's size
    for (int c = 0; c < sys.mesh().num_cells(); ++c) h = std::min(h, std::pow(sys.cell_measure(c), 1.0 / Dim));
    Vector v(n), acc(n);
    for (int d = 0; d < n; ++d) u[d] += 0.01 * h * U(gen), v[d] = 0.05 * U(gen), acc[d] = 100.0 * U(gen);
    for (int d : fk.constrained) u[d] = v[d] = acc[d] = 0;

    // Floor against vfsim on this state, at the current contact plane: max |ΔR|/max |R| and
    // max |ΔJ|/max |J|. Once at the deck's plane (no contact: the other terms are not hidden
    // behind the penalty's large values) and once with the plane lowered to 5 % of the contact
    // nodes' spread below the farthest one, so that nodes penetrate.
    Vector R(n + 1), Rref(n);
    std::vector<double> K(fk.nnz + 1);
    SparseMatrix Jref = sys.pattern();
    AssemblyRequest q{&u, &v, &acc, c_v, c_a};
    auto compare = [&](double& dR, double& dJ) {
        if (!fk.evaluate(u, v, acc, R, K.data())) throw Error("bench_floor_kernel: inverted cell in the test state");
        if (!sys.assemble(q, Rref, &Jref).ok())
            throw Error("bench_floor_kernel: vfsim's assembly failed on the test state");
        dR = std::max(dR, (R.head(n) - Rref).lpNorm<Eigen::Infinity>() / Rref.lpNorm<Eigen::Infinity>());
        double d = 0, Jmax = 0;
        for (int k = 0; k < fk.nnz; ++k) {
            d = std::max(d, std::abs(K[k] - Jref.valuePtr()[k]));
            Jmax = std::max(Jmax, std::abs(Jref.valuePtr()[k]));
        }
        dJ = std::max(dJ, d / Jmax);
    };
    double dR = 0, dJ = 0;
    compare(dR, dJ);
    int in_contact = 0, loaded = 0;
    if (fk.surf.nodal_pressure)
        for (double p : *fk.surf.nodal_pressure) loaded += p != 0;
    if (!sys.contacts().empty()) {
        const double plane = fk.surf.plane;
        double lo = INFINITY, hi = -INFINITY;
        for (size_t j = 0; j < fk.surf.contact_node.size(); ++j) {
            double xn = 0;
            for (int i = 0; i < Dim; ++i)
                xn += (sys.mesh().nodes[fk.surf.contact_node[j]][i] + u[fk.surf.contact_dof[j][i]]) * fk.surf.normal[i];
            lo = std::min(lo, xn), hi = std::max(hi, xn);
        }
        fk.surf.plane = sys.contacts()[0].plane = hi - 0.05 * (hi - lo);
        compare(dR, dJ);
        for (int node : fk.surf.contact_node) in_contact += fk.surf.pc[node] > 0;
        fk.surf.plane = sys.contacts()[0].plane = plane;
        fk.evaluate(u, v, acc, R, K.data());  // the timings' state again
    }
    const bool same = dR <= 1e-12 && dJ <= 1e-12;
    if (check_only) {
        std::printf(
            "%d unknowns, %zu membrane, %zu pressure (%d nodes loaded) and %zu contact facets (%d nodes in "
            "contact): floor vs vfsim, max |ΔR|/max |R| = %.2e, max |ΔJ|/max |J| = %.2e: %s\n",
            n, fk.surf.membrane.size(), fk.surf.pressure.size(), loaded, fk.surf.contact.size(), in_contact, dR, dJ,
            same ? "same to round-off" : "DIFFERENT");
        return same ? 0 : 1;
    }

    // Timings. Batches of about 20 ms each.
    auto reps_for = [](double us_guess) { return std::max(1, static_cast<int>(2e4 / us_guess)); };
    std::copy(K.begin(), K.begin() + fk.nnz, J.valuePtr());
    solver.factor(J);  // the symbolic analysis and a full factorisation of this pattern
    const double t_res = median_us(batches, reps_for(0.03 * n), [&] { fk.evaluate(u, v, acc, R, nullptr); });
    const double t_rj = median_us(batches, reps_for(0.1 * n), [&] { fk.evaluate(u, v, acc, R, K.data()); });
    // vfsim's own assembly of the same state, for the comparison term by term.
    const double t_vres = median_us(batches, reps_for(0.03 * n), [&] { sys.assemble(q, Rref, nullptr); });
    const double t_vrj = median_us(batches, reps_for(0.1 * n), [&] { sys.assemble(q, Rref, &Jref); });
    std::copy(K.begin(), K.begin() + fk.nnz, J.valuePtr());
    const double t_ref = median_us(batches, reps_for(0.5 * n), [&] { solver.factor(J); });
    Vector b = R.head(n);
    const double t_sol = median_us(batches, reps_for(0.05 * n), [&] {
        b = R.head(n);
        solver.solve(b);
    });
    if (json)
        std::printf(
            "{\"unknowns\": %d, \"cells\": %d, \"residual_us\": %.3f, \"residual_jacobian_us\": %.3f, "
            "\"solve_us\": %.3f, \"refactor_us\": %.3f, \"check_residual\": %.3e, \"check_jacobian\": %.3e, "
            "\"vfsim_residual_us\": %.3f, \"vfsim_residual_jacobian_us\": %.3f}\n",
            n, sys.mesh().num_cells(), t_res, t_rj, t_sol, t_ref, dR, dJ, t_vres, t_vrj);
    else
        std::printf(
            "%d unknowns, %d cells: residual %.1f µs, residual + Jacobian %.1f µs, solve %.1f µs, refactorisation "
            "%.1f µs (floor vs vfsim: %.1e in R, %.1e in J); vfsim's System::assemble of the same state: residual "
            "%.1f µs, residual + Jacobian %.1f µs\n",
            n, sys.mesh().num_cells(), t_res, t_rj, t_sol, t_ref, dR, dJ, t_vres, t_vrj);
    return same ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    std::string deck_file;
    std::vector<std::string> overrides;
    bool json = false, check_only = false;
    int batches = 15;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--set" && i + 1 < argc)
            overrides.push_back(argv[++i]);
        else if (a == "--json")
            json = true;
        else if (a == "--check")
            check_only = true;
        else if (a == "--batches" && i + 1 < argc)
            batches = std::stoi(argv[++i]);
        else if (deck_file.empty() && a[0] != '-')
            deck_file = a;
        else {
            std::fprintf(stderr, "usage: %s DECK [--set key=value ...] [--json] [--check] [--batches N]\n", argv[0]);
            return 2;
        }
    }
    if (deck_file.empty()) {
        std::fprintf(stderr, "usage: %s DECK [--set key=value ...] [--json] [--check] [--batches N]\n", argv[0]);
        return 2;
    }
    try {
        PluginManager pm;
        pm.load_default_folders();
        Deck deck = Deck::load(deck_file, overrides);
        load_deck_plugins(pm, deck);
        Deck copy = Deck::load(deck_file, overrides);  // Simulation takes the deck; the floor reads its laws
        Simulation sim(pm, std::move(deck));
        return sim.system().dim() == 3 ? run<3>(sim, copy, json, check_only, batches)
                                       : run<2>(sim, copy, json, check_only, batches);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_floor_kernel: %s\n", e.what());
        return 1;
    }
}
