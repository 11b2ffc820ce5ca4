#pragma once
// Shared machinery of the conformance checks: central-difference studies with an order test,
// number formatting, deterministic random samples, and the per-kind check entry points.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <vfsim/cell_block.hpp>
#include <vfsim/material.hpp>
#include <vfsim/viscosity.hpp>

#include "conform/conform.hpp"

namespace vfsim::conform {

inline constexpr double eps_mach = std::numeric_limits<double>::epsilon();

/// "1.23e-04" (3 significant digits).
std::string sci(double x);
/// "ok", "inadmissible", "failed" (Status::… without the long text of to_string).
inline const char* status_name(Status s) {
    return s == Status::ok ? "Status::ok" : s == Status::inadmissible ? "Status::inadmissible" : "Status::failed";
}
/// Pass/fail row from a criterion.
CheckResult row(std::string name, std::string tolerance, std::string measured, bool ok);
CheckResult not_applicable(std::string name, std::string why);

/// Central-difference study of g(s) = f(x + s·d) against the analytic T·d.
///
///     D_h = (g(+h) − g(−h)) / (2h),   D_h − T·d = (h²/6) g'''(0) + O(h⁴)
///
/// on the ladder h_k = h_max·2^(−k) ≥ h_min. A consistent tangent gives an error that falls 4×
/// per halving until round-off (≈ ε·|g|/h) takes over; an inconsistent one stalls at its own
/// error. The criteria (applied by FdSummary):
///   1. best error over the ladder ≤ fd_tolerance·|T·d| (relative; absolute against the
///      caller's scale when T·d = 0);
///   2. every halving pair whose smaller-h error is ≥ 100× both the best error and the
///      round-off estimate ("truncation dominated") has an error ratio in [3, 5].
inline constexpr double fd_tolerance = 1e-6;
inline constexpr double fd_ratio_low = 3.0, fd_ratio_high = 5.0;

struct FdStudy {
    std::vector<double> h, error, roundoff;
    double exact_norm = 0;
    double best_error() const;
    /// error ratios of the truncation-dominated halving pairs (see above)
    std::vector<double> truncation_ratios() const;
};

FdStudy central_study(const std::function<Eigen::VectorXd(double)>& g, const Eigen::VectorXd& exact, double h_max,
                      double h_min);

/// Aggregates studies into the two rows "… FD error" and "… FD order".
struct FdSummary {
    double worst_relative = 0;  ///< max over studies of best error / max(|T·d|, floor)
    double ratio_min = INFINITY, ratio_max = -INFINITY;
    int pairs = 0, studies = 0;
    /// Where (state, direction) the worst error and the extreme ratios were measured.
    std::string worst_at, ratio_min_at, ratio_max_at;
    /// `floor` is the absolute scale used when |T·d| is tiny (same units as T·d); `where`
    /// names the state and direction of the study, shown for the worst one.
    void add(const FdStudy& s, double floor, const std::string& where = {});
    void rows(const std::string& what, std::vector<CheckResult>& out) const;
};

/// Reentrancy: runs `fn` (all evaluations of a check, flattened, status codes included) twice
/// in a row and then on `threads` threads at once; returns the row "reentrant …" that passes
/// when every run is bitwise identical to the first.
CheckResult reentrancy_row(const std::function<std::vector<double>()>& fn, int threads = 8);

/// Least-squares slope of log|y| over log x (the exponent a of y ≈ c·x^a); +inf when every y
/// is exactly zero.
double fitted_exponent(const std::vector<double>& x, const std::vector<double>& y);

/// Seed of every sample of the suite: states, directions and parameter sets (`--seed N`;
/// default 0x5eed = 24301, printed in the report, so a report can always be repeated).
inline constexpr std::uint64_t default_seed = 0x5eedULL;
std::uint64_t suite_seed();
void set_suite_seed(std::uint64_t seed);
/// A deterministic generator for the samples of every check (the suite's seed).
inline std::mt19937_64 sample_generator() { return std::mt19937_64(suite_seed()); }

/// Instance of the entry's kind from validated values (throws what the factory throws).
template <class T>
std::shared_ptr<T> make_instance(const TypeEntry& e, const ParamValues& v) {
    return std::static_pointer_cast<T>(e.make(v));
}

/// Real parameter `name` of `v` if it is declared as a real, else NaN.
double declared_real(const TypeEntry& e, const ParamValues& v, const std::string& name);

// The per-kind suites. Each appends its rows to r.checks and may set r.scale.
void check_material(const TypeEntry& e, const ParamValues& v, TypeReport& r);
void check_viscosity(const TypeEntry& e, const ParamValues& v, TypeReport& r);
void check_surface_law(const TypeEntry& e, const ParamValues& v, TypeReport& r);
void check_coupling(const TypeEntry& e, const ParamValues& v, TypeReport& r);
void check_contact(const TypeEntry& e, const ParamValues& v, TypeReport& r);
void check_postprocessor(const TypeEntry& e, const ParamValues& v, TypeReport& r);
void check_body_law(const TypeEntry& e, const ParamValues& v, TypeReport& r);

/// The optional block interfaces (block_checks.cpp): a Material's MaterialBlock against its
/// stress() at `states` (M: the law's tangent scale, Pa), a Viscosity's ViscosityBlock against
/// its stress() at `rates` (M: Pa·s, r0: 1/s); a not-applicable row for a law without one.
void check_material_block(const Material& m, const std::vector<Mat3>& states, double M, std::vector<CheckResult>& out);
void check_viscosity_block(const Viscosity& m, const std::vector<Mat3>& rates, double M, double r0,
                           std::vector<CheckResult>& out);

}  // namespace vfsim::conform
