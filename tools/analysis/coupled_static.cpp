#include "analysis/coupled_static.hpp"

#include <algorithm>

#include <vfsim/error.hpp>

#include "io/summary.hpp"
#include "run/outputs.hpp"

namespace vfsim::analysis {

void prepare_couplings(Model& m, const Vector& u_static) {
    Summary scratch;
    RunResults results(scratch);
    m.couplings.setup(*m.system, u_static, m.settings.dt, results, m.constants);
    m.contacts.place_planes(*m.system, m.constants);
    std::string why;
    if (!m.couplings.start(*m.system, u_static, 0.0, m.signals, why)) throw Error(why);
}

bool apply_flow_pressures(Model& m, const Vector& u, std::string& why) {
    if (!m.couplings.evaluate(*m.system, u, 1, 0.0, m.settings.dt, m.signals, why)) return false;
    m.couplings.commit(*m.system);
    return true;
}

bool static_residual(System& sys, const Vector& u, Vector& R, SparseMatrix* J, std::string& why) {
    AssemblyRequest q;
    q.u = &u;
    q.with_pressure = true;
    q.with_contact = true;
    const AssemblyStatus st = sys.assemble(q, R, J);
    if (!st.ok()) why = st.where;
    return st.ok();
}

namespace {

/// The surface unknowns whose motion changes a coupling's pressure (every component of every
/// node of every coupling surface), unconstrained only.
std::vector<int> surface_unknowns(const Model& m) {
    const System& sys = *m.system;
    std::vector<char> mark(sys.num_dofs(), 0);
    for (const CouplingBlock& b : m.couplings.blocks())
        for (int n : b.surface.nodes)
            for (int i = 0; i < sys.dim(); ++i) {
                const int d = sys.dofs().dof(n, i);
                if (!sys.constrained()[d]) mark[d] = 1;
            }
    std::vector<int> out;
    for (int d = 0; d < sys.num_dofs(); ++d)
        if (mark[d]) out.push_back(d);
    return out;
}

std::vector<std::vector<double>> save_pressures(const System& sys) {
    std::vector<std::vector<double>> p;
    for (const PressureTerm& t : sys.pressures()) p.push_back(t.nodal_pressure);
    return p;
}

void load_pressures(System& sys, const std::vector<std::vector<double>>& p) {
    for (size_t i = 0; i < p.size(); ++i) sys.pressures()[i].nodal_pressure = p[i];
}

/// J += ∂f_pres/∂p · ∂p/∂u (forward differences of the couplings; the load's p-linearity is exact).
bool add_coupling_block(Model& m, const Vector& u, const std::vector<int>& cols, double h, SparseMatrix& J,
                        std::string& why) {
    System& sys = *m.system;
    const auto p0 = save_pressures(sys);
    auto zero = p0;
    for (auto& v : zero) std::fill(v.begin(), v.end(), 0.0);
    Vector R0, Rp;
    load_pressures(sys, zero);
    if (!static_residual(sys, u, R0, nullptr, why)) return false;
    std::vector<Eigen::Triplet<double, int>> t;
    Vector up = u;
    for (int j : cols) {
        up[j] = u[j] + h;
        if (!apply_flow_pressures(m, up, why)) return false;
        up[j] = u[j];
        auto dp = save_pressures(sys);
        for (size_t k = 0; k < dp.size(); ++k)
            for (size_t n = 0; n < dp[k].size(); ++n) dp[k][n] = (dp[k][n] - p0[k][n]) / h;
        load_pressures(sys, dp);
        if (!static_residual(sys, u, Rp, nullptr, why)) return false;
        const Vector col = Rp - R0;
        for (int i = 0; i < col.size(); ++i)
            if (col[i] != 0.0) t.emplace_back(i, j, col[i]);
    }
    load_pressures(sys, p0);
    SparseMatrix C(J.rows(), J.cols());
    C.setFromTriplets(t.begin(), t.end());
    J = SparseMatrix(J + C);
    J.makeCompressed();
    return true;
}

/// ∂f_pres/∂p of one pressure term at u: per mesh node n of the term's facets, the rows and
/// values of the residual's column for a unit pressure at n (N/m per Pa in 2D). Nodes are
/// probed together when no row receives load from two of them: a greedy colouring of the
/// facet graph's square (distance-2), 3 colours on a 2D chain.
bool pressure_load_columns(System& sys, int term, const Vector& u, const Vector& R0,
                           std::vector<std::vector<std::pair<int, double>>>& cols, std::string& why) {
    const int n_nodes = static_cast<int>(sys.mesh().nodes.size());
    const PressureTerm& t = sys.pressures()[term];
    std::vector<std::vector<int>> nb(n_nodes);  // facet neighbours (and the node itself)
    for (int f : t.facets) {
        const auto& nodes = sys.facets()[f].nodes();
        for (int a = 0; a < sys.dim(); ++a)
            for (int b = 0; b < sys.dim(); ++b) nb[nodes[a]].push_back(nodes[b]);
    }
    std::vector<int> members;
    for (int n = 0; n < n_nodes; ++n)
        if (!nb[n].empty()) {
            std::sort(nb[n].begin(), nb[n].end());
            nb[n].erase(std::unique(nb[n].begin(), nb[n].end()), nb[n].end());
            members.push_back(n);
        }
    std::vector<int> colour(n_nodes, -1);
    int n_colours = 0;
    for (int n : members) {
        std::vector<char> used(n_colours + 1, 0);
        for (int m1 : nb[n])
            for (int m2 : nb[m1])
                if (colour[m2] >= 0) used[colour[m2]] = 1;
        int c = 0;
        while (used[c]) ++c;
        colour[n] = c;
        n_colours = std::max(n_colours, c + 1);
    }
    cols.assign(n_nodes, {});
    std::vector<int> owner(n_nodes);
    Vector Rc;
    for (int c = 0; c < n_colours; ++c) {
        std::vector<double>& p = sys.pressures()[term].nodal_pressure;
        std::fill(p.begin(), p.end(), 0.0);
        std::fill(owner.begin(), owner.end(), -1);
        for (int n : members)
            if (colour[n] == c) {
                p[n] = 1.0;
                for (int m1 : nb[n]) owner[m1] = n;  // the one node of colour c that loads m1's rows
            }
        if (!static_residual(sys, u, Rc, nullptr, why)) return false;
        std::fill(p.begin(), p.end(), 0.0);
        for (int m1 = 0; m1 < n_nodes; ++m1) {
            if (owner[m1] < 0) continue;
            for (int i = 0; i < sys.dim(); ++i) {
                const int r = sys.dofs().dof(m1, i);
                const double v = Rc[r] - R0[r];
                if (v != 0.0) cols[owner[m1]].emplace_back(r, v);
            }
        }
    }
    return true;
}

/// J += ∂f_pres/∂p · ∂p/∂u with the plugins' ∂p/∂x (vfsim::PressureDerivative).
bool add_plugin_coupling_block(Model& m, const Vector& u, SparseMatrix& J, std::string& why) {
    System& sys = *m.system;
    const auto p0 = save_pressures(sys);
    auto zero = p0;
    for (auto& v : zero) std::fill(v.begin(), v.end(), 0.0);
    load_pressures(sys, zero);
    Vector R0;
    if (!static_residual(sys, u, R0, nullptr, why)) return false;
    std::vector<Eigen::Triplet<double, int>> t;
    std::vector<PressureSensitivity> dp;
    std::vector<std::vector<std::pair<int, double>>> cols;
    const auto& blocks = m.couplings.blocks();
    for (int k = 0; k < static_cast<int>(blocks.size()); ++k) {
        const CouplingBlock& b = blocks[k];
        if (b.pressure_term < 0) continue;
        if (!m.couplings.pressure_derivative(sys, u, k, m.signals, dp, why)) return false;
        if (!pressure_load_columns(sys, b.pressure_term, u, R0, cols, why)) return false;
        for (const PressureSensitivity& e : dp) {
            const int d = sys.dofs().dof(b.surface.nodes[e.wrt], e.component);
            if (sys.constrained()[d]) continue;
            for (const auto& [r, v] : cols[b.surface.nodes[e.node]]) t.emplace_back(r, d, v * e.value);
        }
    }
    load_pressures(sys, p0);
    SparseMatrix C(J.rows(), J.cols());
    C.setFromTriplets(t.begin(), t.end());
    J = SparseMatrix(J + C);
    J.makeCompressed();
    return true;
}

}  // namespace

bool uses_plugin_flow_derivative(const Model& m) {
    const auto& blocks = m.couplings.blocks();
    for (int k = 0; k < static_cast<int>(blocks.size()); ++k)
        if (blocks[k].pressure_term >= 0 && (!m.couplings.has_pressure_derivative(k) || !blocks[k].inputs.empty()))
            return false;
    return true;
}

bool coupled_jacobian(Model& m, const Vector& u, SparseMatrix& J, std::string& why, double fd_step,
                      FlowDerivative mode) {
    if (!apply_flow_pressures(m, u, why)) return false;
    J = m.system->pattern();
    Vector R;
    if (!static_residual(*m.system, u, R, &J, why)) return false;
    if (mode == FlowDerivative::automatic && uses_plugin_flow_derivative(m))
        return add_plugin_coupling_block(m, u, J, why);
    return add_coupling_block(m, u, surface_unknowns(m), fd_step, J, why);
}

CoupledResult solve_coupled_static(Model& m, const Vector& u_static, const CoupledSettings& s) {
    CoupledResult r;
    System& sys = *m.system;
    r.u = u_static;
    Vector R;
    SparseMatrix J = sys.pattern();
    KluSolver solver;
    std::string why;
    double first = -1;
    for (int k = 0; k <= s.max_iterations; ++k) {
        if (!apply_flow_pressures(m, r.u, why) || !static_residual(sys, r.u, R, nullptr, why)) {
            r.failure = "iteration " + std::to_string(k) + ": " + why;
            return r;
        }
        const double norm = R.norm();
        r.residuals.push_back(norm);
        if (first < 0) first = norm;
        if (norm <= s.abs_tol || norm <= s.rel_tol * first) {
            r.converged = true;
            return r;
        }
        if (k == s.max_iterations) break;
        if (s.method == CoupledMethod::newton) {
            SparseMatrix Jk;
            if (!coupled_jacobian(m, r.u, Jk, why, s.fd_step, s.flow_derivative)) {
                r.failure = "iteration " + std::to_string(k) + ": " + why;
                return r;
            }
            // A solver of its own per Jacobian: KluSolver keeps the symbolic analysis while the
            // pattern's storage is the same object, and a new Jk may land at the old address with
            // a different pattern (the coupling block's nonzeros follow the separation node).
            KluSolver newton_solver;
            if (!newton_solver.factor(Jk)) {
                r.failure = "iteration " + std::to_string(k) + ": the coupled Jacobian is singular";
                return r;
            }
            Vector dx = -R;
            newton_solver.solve(dx);
            r.u += dx;
        } else {
            // Picard: the solid under the frozen pressures p(u^k) (follower load on its shape).
            NewtonSettings ns = m.settings.newton;
            ns.reuse_jacobian = false;
            ns.abs_tol = s.abs_tol * 1e-2;
            ns.rel_tol = 1e-14;
            const NewtonRecord rec = newton_solve(
                [&](const Vector& x, Vector& Rx, SparseMatrix* Jp) {
                    std::string w;
                    return static_residual(sys, x, Rx, Jp, w) ? std::string() : w;
                },
                r.u, J, solver, ns);
            r.solid_newton_iterations += rec.iterations;
            if (!rec.converged) {
                r.failure = "iteration " + std::to_string(k) + ": the solid solve failed: " + rec.failure;
                return r;
            }
        }
    }
    r.failure = "no convergence in " + std::to_string(s.max_iterations) + " iterations";
    return r;
}

CoupledResult solve_coupled_static_or_picard(Model& m, const Vector& u_static, const Vector& start) {
    CoupledSettings cs;
    CoupledResult eq = solve_coupled_static(m, start, cs);
    if (!eq.converged) {
        cs.method = CoupledMethod::picard;
        eq = solve_coupled_static(m, u_static, cs);
    }
    return eq;
}

}  // namespace vfsim::analysis
