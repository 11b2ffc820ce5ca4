#pragma once
// The cells of a mesh grouped by their laws for block evaluation (vfsim/cell_block.hpp, ABI
// 2.2): one block per (elastic law, viscous law) pair, its cells in mesh order, laid out in
// consecutive slots of flat arrays. Per assembly: the kinematics of every cell into its slot
// (F, ε̇; inlined, dimension a compile-time constant), one call per block into each law, and the
// stresses and tangents back per slot. Built once by System::finalize, only when every law of
// every region has the block interface; the arrays are allocated there, so an assembly
// allocates nothing.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <utility>
#include <vector>

#include <vfsim/cell_block.hpp>
#include <vfsim/material.hpp>
#include <vfsim/viscosity.hpp>

#include "fem/p1_element.hpp"

namespace vfsim::cells {

template <int Dim>
struct CellBlocks {
    static constexpr int nv = P1Elements<Dim>::voigt;
    static constexpr int nf = Dim * Dim;
    struct Block {
        const MaterialBlock* material = nullptr;
        const ViscosityBlock* viscosity = nullptr;  ///< null: the region has no viscous law
        int begin = 0, end = 0;                     ///< its slots [begin, end)
    };
    std::vector<Block> blocks;                ///< empty: the laws are evaluated cell by cell
    std::vector<int> cell_slot;               ///< slot of each cell
    std::vector<int> slot_cell;               ///< cell of each slot
    std::vector<int> slot_history;            ///< per slot: offset into the history arrays (-1: none)
    std::vector<unsigned char> cell_viscous;  ///< per cell: its region has a viscous law
    bool has_history = false;
    // Per slot, in the layouts of cell_block.hpp: F (1), S (Pa) and ∂S/∂E (Pa), ε̇ (1/s), σ_v (Pa)
    // and ∂σ_v/∂ε̇ (Pa·s).
    std::vector<double> F, S, C, rate, Sv, Dv;
    /// What the last evaluation left in the slots: F of every cell, and ε̇ of every cell (every
    /// block has a viscous law and a velocity was given). Cleared by each assembly before it
    /// evaluates (System::assemble), set by a successful evaluate_blocks.
    bool slots_hold_F = false, slots_hold_rate = false;
    bool all_viscous = false;  ///< every block has a viscous law (vacuously true without blocks)

    bool enabled() const { return !blocks.empty(); }

    /// Groups the cells by their laws; leaves the blocks empty (cell by cell) unless every
    /// material and every viscosity of the regions has the block interface.
    /// cell_viscosity[c] may be null (no viscous law); history_offset is empty or per cell (-1: none).
    void build(const std::vector<const Material*>& cell_material, const std::vector<const Viscosity*>& cell_viscosity,
               const std::vector<int>& history_offset) {
        blocks.clear();
        const int nc = static_cast<int>(cell_material.size());
        std::map<std::pair<const Material*, const Viscosity*>, int> index;
        std::vector<std::vector<int>> members;
        for (int c = 0; c < nc; ++c) {
            const Material* m = cell_material[c];
            const Viscosity* v = cell_viscosity[c];
            if (!dynamic_cast<const MaterialBlock*>(m) || (v && !dynamic_cast<const ViscosityBlock*>(v))) {
                blocks.clear();
                return;
            }
            auto [it, added] = index.emplace(std::make_pair(m, v), static_cast<int>(blocks.size()));
            if (added) {
                Block b;
                b.material = dynamic_cast<const MaterialBlock*>(m);
                b.viscosity = v ? dynamic_cast<const ViscosityBlock*>(v) : nullptr;
                blocks.push_back(b);
                members.emplace_back();
            }
            members[it->second].push_back(c);
        }
        cell_slot.assign(nc, -1);
        cell_viscous.assign(nc, 0);
        for (int c = 0; c < nc; ++c) cell_viscous[c] = cell_viscosity[c] != nullptr;
        slot_cell.clear();
        slot_history.clear();
        has_history = false;
        for (size_t b = 0; b < blocks.size(); ++b) {
            blocks[b].begin = static_cast<int>(slot_cell.size());
            for (int c : members[b]) {
                cell_slot[c] = static_cast<int>(slot_cell.size());
                slot_cell.push_back(c);
                const int h = history_offset.empty() ? -1 : history_offset[c];
                slot_history.push_back(h);
                has_history = has_history || h >= 0;
            }
            blocks[b].end = static_cast<int>(slot_cell.size());
        }
        all_viscous = true;
        for (const Block& b : blocks) all_viscous = all_viscous && b.viscosity;
        F.assign(static_cast<size_t>(nc) * nf, 0.0);
        S.assign(static_cast<size_t>(nc) * nv, 0.0);
        C.assign(static_cast<size_t>(nc) * nv * nv, 0.0);
        rate.assign(static_cast<size_t>(nc) * nv, 0.0);
        Sv.assign(static_cast<size_t>(nc) * nv, 0.0);
        Dv.assign(static_cast<size_t>(nc) * nv * nv, 0.0);
    }
};

/// True when no x[0..n) is Inf or NaN (its exponent bits are not all set). One integer OR per
/// value and no branch, so it vectorises: a std::isfinite branch per value was a tenth of the
/// block pass.
inline bool all_finite(const double* x, int n) {
    constexpr std::uint64_t exponent = 0x7ff0000000000000ULL;
    std::uint64_t bad = 0;
    for (int k = 0; k < n; ++k) {
        std::uint64_t b;
        std::memcpy(&b, x + k, sizeof b);
        bad |= static_cast<std::uint64_t>((b & exponent) == exponent);
    }
    return bad == 0;
}

/// The gradient sums of cell c from one gather of its ∇N and unknowns: with F, F = I + Σ_a u_a ⊗ ∇N_a
/// (1) into f[Dim·i + J]; with the rate, ε̇ = sym Σ_a v_a ⊗ ∇N_a (1/s) in Voigt order into r.
/// Summed in the order of P1Elements::deformation_gradient and strain_rate, so the values are
/// the same bit for bit, and in local arrays stored only at the end: f and r may alias u, v or
/// the gradients as far as the compiler knows, so summing in place stored and reloaded every term.
template <int Dim, bool WithF, bool WithRate>
inline void gradient_sums(const P1Elements<Dim>& el, int c, const Eigen::VectorXd* u, const Eigen::VectorXd* v,
                          double* f, double* r) {
    const auto& g = el.grad[c];
    const auto& dof = el.cell_dof[c];
    double F[Dim * Dim];
    double L[Dim][Dim] = {};
    if constexpr (WithF)
        for (int i = 0; i < Dim; ++i)
            for (int J = 0; J < Dim; ++J) F[Dim * i + J] = i == J ? 1.0 : 0.0;
    for (int a = 0; a < Dim + 1; ++a)
        for (int i = 0; i < Dim; ++i) {
            const int d = dof[Dim * a + i];
            for (int J = 0; J < Dim; ++J) {
                if constexpr (WithF) F[Dim * i + J] += (*u)[d] * g[a][J];
                if constexpr (WithRate) L[i][J] += (*v)[d] * g[a][J];
            }
        }
    if constexpr (WithF)
        for (int k = 0; k < Dim * Dim; ++k) f[k] = F[k];
    if constexpr (WithRate) {
        constexpr auto pairs = voigt_pairs<Dim>();
        for (int p = 0; p < P1Elements<Dim>::voigt; ++p) {
            const int I = pairs[p][0], J = pairs[p][1];
            r[p] = 0.5 * (L[I][J] + L[J][I]);
        }
    }
}

/// F (1) of cell c for displacement u into f (gradient_sums).
template <int Dim>
inline void deformation_gradient(const P1Elements<Dim>& el, int c, const Eigen::VectorXd& u, double* f) {
    gradient_sums<Dim, true, false>(el, c, &u, nullptr, f, nullptr);
}

/// ε̇ (1/s, Voigt) of cell c for velocity v into r (gradient_sums).
template <int Dim>
inline void strain_rate(const P1Elements<Dim>& el, int c, const Eigen::VectorXd& v, double* r) {
    gradient_sums<Dim, false, true>(el, c, nullptr, &v, nullptr, r);
}

/// F and ε̇ of cell c from one gather (gradient_sums).
template <int Dim>
inline void kinematics(const P1Elements<Dim>& el, int c, const Eigen::VectorXd& u, const Eigen::VectorXd& v, double* f,
                       double* r) {
    gradient_sums<Dim, true, true>(el, c, &u, &v, f, r);
}

/// The kinematics of every cell for displacement u (m) and velocity v (m/s; null: no viscous
/// terms), and one call per block into its laws at eigen_load `load`, with tangents when
/// `tangent`. False when a law refused a state or returned a non-finite stress: the caller then
/// evaluates cell by cell, which names the cell as before.
template <int Dim>
bool evaluate_blocks(const P1Elements<Dim>& el, CellBlocks<Dim>& w, const double* history, double* history_new,
                     const Eigen::VectorXd& u, const Eigen::VectorXd* v, double load, bool tangent) {
    constexpr int nv = CellBlocks<Dim>::nv, nf = CellBlocks<Dim>::nf;
    for (const auto& b : w.blocks) {
        const bool viscous = b.viscosity && v;
        if (viscous)
            for (int s = b.begin; s < b.end; ++s)
                kinematics<Dim>(el, w.slot_cell[s], u, *v, &w.F[nf * s], &w.rate[nv * s]);
        else
            for (int s = b.begin; s < b.end; ++s) deformation_gradient<Dim>(el, w.slot_cell[s], u, &w.F[nf * s]);
        MaterialCells<Dim> in;
        in.n = b.end - b.begin;
        in.eigen_load = load;
        in.F = &w.F[nf * b.begin];
        if (w.has_history) {
            in.history = history;
            in.history_new = history_new;
            in.history_offset = &w.slot_history[b.begin];
        }
        CellStresses<Dim> out;
        out.S = &w.S[nv * b.begin];
        out.C = tangent ? &w.C[nv * nv * b.begin] : nullptr;
        if (b.material->stress_cells(in, out) != Status::ok) return false;
        if (!all_finite(&w.S[nv * b.begin], nv * (b.end - b.begin))) return false;
        if (!viscous) continue;
        RateCells<Dim> rin;
        rin.n = in.n;
        rin.rate = &w.rate[nv * b.begin];
        CellStresses<Dim> vout;
        vout.S = &w.Sv[nv * b.begin];
        vout.C = tangent ? &w.Dv[nv * nv * b.begin] : nullptr;
        if (b.viscosity->stress_cells(rin, vout) != Status::ok) return false;
    }
    w.slots_hold_F = true;
    w.slots_hold_rate = v && w.all_viscous;
    return true;
}

}  // namespace vfsim::cells
