// The low-rank contact correction of contact_update.hpp.
#include "fem/contact_update.hpp"

#include <cmath>
#include <map>
#include <utility>

#include <vfsim/error.hpp>

namespace vfsim {

ContactUpdate::ContactUpdate(System& sys) : sys_(sys) {
    const int dim = sys.dim();
    const DofMap& dofs = sys.dofs();
    const std::vector<char>& fixed = sys.constrained();
    const std::vector<OrientedFacet>& facets = sys.facets();
    const std::vector<ContactTerm>& terms = sys.contacts();
    for (int t = 0; t < static_cast<int>(terms.size()); ++t) {
        const ContactTerm& term = terms[t];
        std::map<int, std::map<int, double>> mass;  // node b → node a → Σ_f |f| m_ab
        for (int fi : term.facets) {
            const OrientedFacet& f = facets[fi];
            const auto n = f.nodes();
            const double own = dim == 2 ? 1.0 / 3.0 : 1.0 / 6.0, other = dim == 2 ? 1.0 / 6.0 : 1.0 / 12.0;
            for (int r = 0; r < dim; ++r)
                for (int q = 0; q < dim; ++q) mass[n[q]][n[r]] += f.measure * (r == q ? own : other);
        }
        for (int b : term.nodes) {
            Item it;
            it.term = t, it.node = b;
            for (const auto& [a, m_ab] : mass[b])
                for (int i = 0; i < dim; ++i) {
                    const int dof = dofs.dof(a, i);
                    if (fixed[dof] || term.normal[i] == 0) continue;
                    it.dofs.push_back(dof);
                    it.w.push_back(m_ab * term.normal[i]);
                }
            for (int k = 0; k < dim; ++k) {
                const int dof = dofs.dof(b, k);
                it.normal_dofs[k] = fixed[dof] || term.normal[k] == 0 ? -1 : dof;
            }
            items_.push_back(std::move(it));
        }
    }
    slope0_.assign(items_.size(), 0.0);  // the static state has no contact
}

double ContactUpdate::slope(const Item& it) const { return sys_.contacts()[it.term].nodal_dp[it.node]; }

double ContactUpdate::v_dot(const Item& it, const Eigen::VectorXd& x) const {
    const Vec3& n = sys_.contacts()[it.term].normal;
    double s = 0;
    for (int k = 0; k < 3; ++k)
        if (it.normal_dofs[k] >= 0) s += n[k] * x[it.normal_dofs[k]];
    return s;
}

void ContactUpdate::factorised() noexcept {
    for (size_t j = 0; j < items_.size(); ++j) {
        slope0_[j] = slope(items_[j]);
        items_[j].have_z = false;
    }
}

void ContactUpdate::set_slopes_at_factorisation(const std::vector<double>& slopes) {
    if (slopes.size() != slope0_.size())
        throw Error("the checkpoint's contact slopes (" + std::to_string(slopes.size()) +
                    " values) do not fit this model's " + std::to_string(slope0_.size()) + " contact nodes");
    slope0_ = slopes;
    for (Item& it : items_) it.have_z = false;
}

void ContactUpdate::correct(KluSolver& solver, Eigen::VectorXd& d) noexcept {
    active_.clear(), c_.clear();
    for (size_t j = 0; j < items_.size(); ++j) {
        const double c = slope(items_[j]) - slope0_[j];
        if (c != 0 && !items_[j].w.empty()) active_.push_back(static_cast<int>(j)), c_.push_back(c);
    }
    const int m = static_cast<int>(active_.size());
    if (m == 0) return;
    const auto n = d.size();
    for (int j : active_) {
        Item& it = items_[j];
        if (it.have_z) continue;
        if (it.z.size() != n) it.z.resize(n);  // once per node over the run
        it.z.setZero();
        for (size_t q = 0; q < it.dofs.size(); ++q) it.z[it.dofs[q]] = it.w[q];
        solver.solve(it.z);
        it.have_z = true;
    }
    // (I + C VᵀZ) h = C Vᵀy by Gaussian elimination with partial pivoting (a_ row-major, g_ → h)
    if (a_.size() < static_cast<size_t>(m) * m) a_.resize(static_cast<size_t>(m) * m);
    g_.resize(m);
    for (int r = 0; r < m; ++r) {
        const Item& row = items_[active_[r]];
        g_[r] = c_[r] * v_dot(row, d);
        for (int q = 0; q < m; ++q) a_[r * m + q] = (r == q ? 1.0 : 0.0) + c_[r] * v_dot(row, items_[active_[q]].z);
    }
    for (int k = 0; k < m; ++k) {
        int p = k;
        for (int r = k + 1; r < m; ++r)
            if (std::abs(a_[r * m + k]) > std::abs(a_[p * m + k])) p = r;
        if (!(std::abs(a_[p * m + k]) > 0)) return;  // singular: keep J₀'s answer (the refresh rule decides)
        if (p != k) {
            for (int q = 0; q < m; ++q) std::swap(a_[k * m + q], a_[p * m + q]);
            std::swap(g_[k], g_[p]);
        }
        for (int r = k + 1; r < m; ++r) {
            const double f = a_[r * m + k] / a_[k * m + k];
            if (f == 0) continue;
            for (int q = k; q < m; ++q) a_[r * m + q] -= f * a_[k * m + q];
            g_[r] -= f * g_[k];
        }
    }
    for (int k = m - 1; k >= 0; --k) {
        double s = g_[k];
        for (int q = k + 1; q < m; ++q) s -= a_[k * m + q] * g_[q];
        g_[k] = s / a_[k * m + k];
    }
    for (int q = 0; q < m; ++q) d.noalias() -= g_[q] * items_[active_[q]].z;
}

}  // namespace vfsim
