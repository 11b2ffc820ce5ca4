#include "analysis/coupled_static.hpp"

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

}  // namespace

bool coupled_jacobian(Model& m, const Vector& u, SparseMatrix& J, std::string& why, double fd_step) {
    if (!apply_flow_pressures(m, u, why)) return false;
    J = m.system->pattern();
    Vector R;
    if (!static_residual(*m.system, u, R, &J, why)) return false;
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
            if (!coupled_jacobian(m, r.u, Jk, why, s.fd_step)) {
                r.failure = "iteration " + std::to_string(k) + ": " + why;
                return r;
            }
            if (!solver.factor(Jk)) {
                r.failure = "iteration " + std::to_string(k) + ": the coupled Jacobian is singular";
                return r;
            }
            Vector dx = -R;
            solver.solve(dx);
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

}  // namespace vfsim::analysis
