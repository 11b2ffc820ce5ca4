#include "run/step_view.hpp"

#include <cmath>
#include <map>

#include <vfsim/cell_block.hpp>

namespace vfsim {

namespace {
// The block arrays are written before they are read: growing them only when a group is larger
// than any before avoids the zero fill of resize() that alternating sizes cost at every level
// (a memset of every array, 0.7 % of a CL0.25 run by callgrind).
template <typename T>
T* at_least(std::vector<T>& v, size_t n) {
    if (v.size() < n) v.resize(n);
    return v.data();
}
}  // namespace

SystemStepView::SystemStepView(const System& sys, const SignalBus& signals, const ContactBlocks& contacts,
                               int total_steps, double dt)
    : sys_(sys), signals_(signals), contacts_(contacts), total_(total_steps), dt_(dt) {}

void SystemStepView::set_level(int step, double t, const Vector& u, const Vector& v) {
    step_ = step, t_ = t, u_ = &u, v_ = &v;
    elastic_ready_ = viscous_ready_ = false;
    contact_ready_.assign(contacts_.blocks().size(), 0);
    contact_p_.resize(contacts_.blocks().size());
}

CellNodes SystemStepView::cell_nodes(int c) const {
    CellNodes cn;
    cn.n = sys_.mesh().nodes_per_cell();
    for (int k = 0; k < cn.n; ++k) cn.node[k] = sys_.mesh().cells[c][k];
    return cn;
}

const std::string& SystemStepView::cell_region(int c) const { return sys_.regions()[sys_.cell_region()[c]].name; }

Mat3 SystemStepView::elastic_cauchy_stress(int c) const { return from_voigt(elastic_cauchy_stresses() + 6 * c); }
Mat3 SystemStepView::viscous_stress(int c) const { return from_voigt(viscous_stresses() + 6 * c); }
Mat3 SystemStepView::strain_rate(int c) const { return from_voigt(strain_rates() + 6 * c); }

const double* SystemStepView::elastic_cauchy_stresses() const {
    if (!elastic_ready_) evaluate_elastic();
    return sigma_el_.data();
}

const double* SystemStepView::viscous_stresses() const {
    if (!viscous_ready_) evaluate_viscous();
    return sigma_v_.data();
}

const double* SystemStepView::strain_rates() const {
    if (!viscous_ready_) evaluate_viscous();
    return rate_.data();
}

// The block interfaces of each group are found once (dynamic_cast), not per level. A
// PlaneStrainBlock counts only as the companion of a MaterialBlock (cell_block.hpp).
void SystemStepView::group_cells() const {
    if (!material_groups_.empty() || num_cells() == 0) return;
    // Groups in order of first appearance, so the evaluation order does not depend on addresses.
    std::map<const Material*, size_t> mi;
    std::map<const Viscosity*, size_t> vi;
    for (int c = 0; c < num_cells(); ++c) {
        const Material* m = &sys_.material(c);
        auto [im, fresh_m] = mi.emplace(m, material_groups_.size());
        if (fresh_m) {
            MaterialGroup g{m, dynamic_cast<const MaterialBlock*>(m), nullptr, {}};
            if (g.block && dim() == 2) g.plane_strain = dynamic_cast<const PlaneStrainBlock*>(m);
            material_groups_.push_back(std::move(g));
        }
        material_groups_[im->second].cells.push_back(c);
        const Viscosity* v = sys_.regions()[sys_.cell_region()[c]].viscosity.get();
        if (!v) {
            inviscid_cells_.push_back(c);
            continue;
        }
        auto [iv, fresh_v] = vi.emplace(v, viscosity_groups_.size());
        if (fresh_v) viscosity_groups_.push_back({v, dynamic_cast<const ViscosityBlock*>(v), {}});
        viscosity_groups_[iv->second].cells.push_back(c);
    }
}

// The history arguments of a block of `cells` with committed values at the level (the law
// writes its new values to the scratch, which is discarded).
void SystemStepView::block_history(const std::vector<int>& cells, const double*& h, double*& h_new,
                                   const int*& offset) const {
    at_least(block_history_, cells.size());
    for (size_t k = 0; k < cells.size(); ++k) block_history_[k] = sys_.history_offset(cells[k]);
    h = sys_.history().data(), h_new = history_scratch_.data(), offset = block_history_.data();
}

// 2D, a law with the plane-strain block and S_zz: the in-plane block of F and 2×2 algebra,
// σ = F S Fᵀ / det F in the plane and σ_zz = S_zz / det F (F_zz = 1, no z shears). False if
// the block refuses a state (the caller then evaluates the cells one by one).
bool SystemStepView::plane_strain_elastic(const PlaneStrainBlock& block, bool history,
                                          const std::vector<int>& cells) const {
    const size_t n = cells.size();
    at_least(block_in_, 4 * n);
    at_least(block_out_, 4 * n);
    sys_.deformation_gradients(cells.data(), static_cast<int>(n), *u_, true, block_in_.data());
    MaterialCells<2> in;
    in.n = static_cast<int>(n), in.F = block_in_.data();
    if (history) block_history(cells, in.history, in.history_new, in.history_offset);
    CellStresses<2> out;
    out.S = block_out_.data();
    double* const S_zz = block_out_.data() + 3 * n;
    if (block.stress_cells_zz(in, out, S_zz) != Status::ok) return false;
    for (size_t k = 0; k < n; ++k) {
        const double *f = &block_in_[4 * k], *S = &block_out_[3 * k];
        const double J = f[0] * f[3] - f[1] * f[2];
        const double a00 = f[0] * S[0] + f[1] * S[2], a01 = f[0] * S[2] + f[1] * S[1];  // F S
        const double a10 = f[2] * S[0] + f[3] * S[2], a11 = f[2] * S[2] + f[3] * S[1];
        double* sigma = &sigma_el_[6 * static_cast<size_t>(cells[k])];  // xx, yy, zz, xy, yz, xz
        sigma[0] = (a00 * f[0] + a01 * f[1]) / J;
        sigma[1] = (a10 * f[2] + a11 * f[3]) / J;
        sigma[2] = S_zz[k] / J;
        sigma[3] = (a00 * f[2] + a01 * f[3]) / J;
        sigma[4] = sigma[5] = 0.0;
    }
    return true;
}

// σ_el = F S Fᵀ / det F of every cell, at the committed history of the level. A group whose
// block call refuses a state is evaluated cell by cell, so only the refused cells are NaN.
// The blocks are used even when the assembly is told to go cell by cell
// (System::allow_block_evaluation): conformance makes both give the same stresses.
void SystemStepView::evaluate_elastic() const {
    group_cells();
    sigma_el_.resize(6 * static_cast<size_t>(num_cells()));
    if (history_scratch_.size() != sys_.history().size()) history_scratch_.resize(sys_.history().size());
    for (const MaterialGroup& g : material_groups_) {
        const Material* law = g.law;
        const std::vector<int>& cells = g.cells;
        const bool history = law->history_size() > 0;
        if (g.plane_strain && plane_strain_elastic(*g.plane_strain, history, cells)) continue;
        const int n = static_cast<int>(cells.size());
        at_least(block_in_, 9 * static_cast<size_t>(n));
        at_least(block_out_, 6 * static_cast<size_t>(n));
        sys_.deformation_gradients(cells.data(), n, *u_, false, block_in_.data());
        bool block_ok = false;
        if (g.block) {
            MaterialCells<3> in;
            in.n = n, in.F = block_in_.data();
            if (history) block_history(cells, in.history, in.history_new, in.history_offset);
            CellStresses<3> out;
            out.S = block_out_.data();
            block_ok = g.block->stress_cells(in, out) == Status::ok;
        }
        for (int k = 0; k < n; ++k) {
            const int c = cells[k];
            double* sigma = &sigma_el_[6 * static_cast<size_t>(c)];
            const Mat3 F = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&block_in_[9 * k]);
            Mat3 S;
            if (block_ok) {
                S = from_voigt(&block_out_[6 * k]);
            } else {
                StressPoint p;
                p.F = F;
                if (history) {
                    const int h = sys_.history_offset(c);
                    p.history = sys_.history().data() + h;
                    p.history_new = history_scratch_.data() + h;
                }
                if (law->stress(p, S, nullptr) != Status::ok) {
                    for (int q = 0; q < 6; ++q) sigma[q] = NAN;
                    continue;
                }
            }
            to_voigt(F * S * F.transpose() / F.determinant(), sigma);
        }
    }
    elastic_ready_ = true;
}

// ε̇ and σ_v of every cell (σ_v = 0 in a region without a viscous law).
void SystemStepView::evaluate_viscous() const {
    group_cells();
    const size_t nc = static_cast<size_t>(num_cells());
    rate_.resize(6 * nc);
    sys_.strain_rates(*v_, rate_.data());
    sigma_v_.resize(6 * nc);
    for (int c : inviscid_cells_)
        for (int p = 0; p < 6; ++p) sigma_v_[6 * static_cast<size_t>(c) + p] = 0.0;
    for (const ViscosityGroup& g : viscosity_groups_) {
        const std::vector<int>& cells = g.cells;
        const int n = static_cast<int>(cells.size());
        bool block_ok = false;
        if (g.block) {
            at_least(block_in_, 6 * static_cast<size_t>(n));
            at_least(block_out_, 6 * static_cast<size_t>(n));
            for (int k = 0; k < n; ++k)
                for (int p = 0; p < 6; ++p) block_in_[6 * k + p] = rate_[6 * static_cast<size_t>(cells[k]) + p];
            RateCells<3> in;
            in.n = n, in.rate = block_in_.data();
            CellStresses<3> out;
            out.S = block_out_.data();
            block_ok = g.block->stress_cells(in, out) == Status::ok;
        }
        for (int k = 0; k < n; ++k) {
            double* sigma = &sigma_v_[6 * static_cast<size_t>(cells[k])];
            if (block_ok) {
                for (int p = 0; p < 6; ++p) sigma[p] = block_out_[6 * k + p];
                continue;
            }
            Mat3 S;
            if (g.law->stress(from_voigt(&rate_[6 * static_cast<size_t>(cells[k])]), S, nullptr) == Status::ok)
                to_voigt(S, sigma);
            else
                for (int p = 0; p < 6; ++p) sigma[p] = NAN;
        }
    }
    viscous_ready_ = true;
}

double SystemStepView::density(int c) const { return sys_.density(c); }

int SystemStepView::num_contact_facets(int k) const {
    return static_cast<int>(sys_.contacts()[contacts_.blocks()[k].term].facets.size());
}

ContactFacet SystemStepView::contact_facet(int k, int i) const {
    const OrientedFacet& of = sys_.facets()[sys_.contacts()[contacts_.blocks()[k].term].facets[i]];
    ContactFacet f;
    f.a = of.a, f.b = of.b, f.cell = of.cell, f.length = of.measure;
    if (!contact_ready_[k]) contacts_.node_pressures(sys_, k, *u_, contact_p_[k]), contact_ready_[k] = 1;
    f.pressure_a = contact_p_[k][of.a];
    f.pressure_b = contact_p_[k][of.b];
    return f;
}

}  // namespace vfsim
