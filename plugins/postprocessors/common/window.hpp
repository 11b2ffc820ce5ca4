#pragma once
/// @file window.hpp
/// Building blocks shared by the postprocessor plugins (header-only).
///
/// Averaging window. The reference runs (shared/reference/README.md) average over
///
///     W_A = { n : n ≥ ⌊N_t/2⌋ },   N_t = total_steps + 1 stored samples, n = 0 … N_t − 1
///
/// for EVERY measure (f0, amplitude, stresses, dissipation, contact). With N_t = 10 001 this is
/// n = 5000 … 10 000 (5001 samples, t = 0.25 … 0.5 s). physics-spec §7 also names the variant
/// W_B = the last ⌊N_t/2⌋ samples (n ≥ ⌊N_t/2⌋ + 1) for f0, amplitude and the contact
/// scalars; the reference's closed quotient 938/5001 shows it used W_A, so vfsim does too.
///
/// Region averages use the reference cell areas A_c (m², per unit depth):
///
///     x̄(t) = Σ_{c∈region} A_c x_c(t) / Σ_{c∈region} A_c
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <vfsim/error.hpp>
#include <vfsim/postprocessor.hpp>

#include "state.hpp"

namespace vfsim::post {

/// First sample ⌊N_t/2⌋ of W_A, N_t = total_steps + 1.
inline int window_start(int total_steps) { return (total_steps + 1) / 2; }

/// Is the view's level in W_A?
inline bool in_window(const StepView& s) { return s.step() >= window_start(s.total_steps()); }

/// Trapezoid-rule time average ∫ y dt / (t_last − t_first) of samples (t_n, y_n) added in
/// time order; O(1) memory. With a single sample the average is that sample; none → NaN.
class TrapezoidMean {
public:
    void add(double t, double y) {
        if (n_ == 0) {
            t_first_ = t;
        } else {
            integral_ += 0.5 * (y + y_last_) * (t - t_last_);
        }
        t_last_ = t, y_last_ = y;
        ++n_;
    }
    long count() const { return n_; }
    double integral() const { return integral_; }  ///< ∫ y dt (unit of y · s)
    double mean() const {
        if (n_ == 0) return std::numeric_limits<double>::quiet_NaN();
        if (n_ == 1) return y_last_;
        return integral_ / (t_last_ - t_first_);
    }
    void save(StateWriter& w) const { w.pod(n_), w.pod(t_first_), w.pod(t_last_), w.pod(y_last_), w.pod(integral_); }
    void load(StateReader& r) {
        n_ = r.pod<long>();
        t_first_ = r.pod<double>(), t_last_ = r.pod<double>(), y_last_ = r.pod<double>(), integral_ = r.pod<double>();
    }

private:
    long n_ = 0;
    double t_first_ = 0, t_last_ = 0, y_last_ = 0, integral_ = 0;
};

/// The cells of one named region and their reference areas A_c (m²).
struct RegionCells {
    std::vector<int> cells;
    std::vector<double> area;  ///< A_c, same order as cells (m²)
    double total_area = 0;     ///< Σ A_c (m²)

    /// Area-weighted average Σ A_c x_c / Σ A_c of per-cell values x (indexed by cell id).
    double average(const std::vector<double>& x) const {
        double s = 0;
        for (size_t i = 0; i < cells.size(); ++i) s += area[i] * x[cells[i]];
        return s / total_area;
    }
    void save(StateWriter& w) const { w.vec(cells), w.vec(area), w.pod(total_area); }
    void load(StateReader& r) {
        cells = r.vec<int>();
        area = r.vec<double>();
        total_area = r.pod<double>();
        if (cells.size() != area.size()) throw Error("cannot restart: inconsistent region state in the checkpoint");
    }
};

/// Cells of `region` in the view; throws vfsim::Error naming `who` and the regions present
/// when the region has no cells.
inline RegionCells find_region(const StepView& s, const std::string& region, const std::string& who) {
    RegionCells r;
    std::set<std::string> present;
    for (int c = 0, nc = s.num_cells(); c < nc; ++c) {
        const std::string& name = s.cell_region(c);
        present.insert(name);
        if (name != region) continue;
        r.cells.push_back(c);
        r.area.push_back(s.cell_measure(c));
        r.total_area += s.cell_measure(c);
    }
    if (r.cells.empty() || !(r.total_area > 0)) {
        std::string list;
        for (const auto& n : present) list += (list.empty() ? "" : ", ") + n;
        throw Error(who + ": region '" + region +
                    "' has no cells (of positive area); regions in the mesh: " + (list.empty() ? "none" : list));
    }
    return r;
}

}  // namespace vfsim::post
