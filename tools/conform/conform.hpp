#pragma once
// `vfsim conform LIB.so [--type NAME]`: the conformance suite every plugin must pass
// (design.md §8, anchors.md §3.5). The library is loaded through the real PluginManager, each
// type it registers is instantiated from its declared defaults plus its example values
// (TypeEntry::example), and the generic checks of its kind are run, then run again for
// spread_sets parameter sets drawn from the declared ranges (spread.hpp; seeded, --seed):
//
//   material     tangent dP/dF vs central differences (P = F S, error falling at second order),
//                S = 0 at F = I without eigenstrain, S = Sᵀ, tangent symmetries, objectivity
//                S(QF) = S(F), small-strain limit = linear elasticity with the law's E and ν,
//                Status::inadmissible for det F ≤ 0 / NaN / inf, densities, reentrancy
//   viscosity    σ_v(0) = 0, σ_v symmetric, dissipation σ_v:ε̇ ≥ 0, rate tangent vs FD,
//                NaN refused, reentrancy
//   surface law  tangent vs FD, zero force under rigid translation, Σ nodal forces = 0,
//                NaN refused, reentrancy
//   flow         on analytic converging–diverging channels: Bernoulli invariant upstream of
//                separation, monotone pressure, p = p_sup from separation on, vanishing
//                pressure jump at separation under refinement, shift invariance, no flow
//                without a pressure drop, finite results on closure, NaN refused, reentrancy
//                the closed form of physics-spec §4 on the diverging part (separation where
//                A ≤ A_exit/2, Bernoulli with the jet area up to it, p_sup after); the
//                optional pressure derivative ∂p/∂x (vfsim::PressureDerivative) vs FD
//   contact      zero for δ ≤ 0, C² at δ = 0 (fitted exponents of p, p′, p″), tangent vs FD,
//                monotone, reentrancy
//   postprocessor  on a synthetic 2D run: unique column and result names, finite columns,
//                results finite or NaN, nothing written past the row, determinism (also on
//                two threads), restart equivalence through save_state/load_state
//
// Every tolerance is relative to a scale of the law itself (its reference tangent, its
// pressure drop, its pressure at a reference penetration), never absolute.
#include <string>
#include <vector>

#include <vfsim/registry.hpp>

namespace vfsim::conform {

enum class Outcome { pass, fail, not_applicable };

/// One row of the report.
struct CheckResult {
    std::string name;       ///< e.g. "tangent dP/dF vs central differences"
    std::string tolerance;  ///< the criterion, with its scale
    std::string measured;   ///< the measured value
    Outcome outcome = Outcome::pass;
};

/// The checks of one registered type.
struct TypeReport {
    const TypeEntry* entry = nullptr;
    std::string parameters;          ///< "E = 2500, nu = 0.4, ..." as instantiated
    std::string scale;               ///< the law's scale the tolerances refer to
    std::vector<std::string> notes;  ///< what was sampled (states, parameter sets, seed)
    std::vector<CheckResult> checks;
    int failures() const;
};

/// Declared defaults plus the type's example values, validated with the deck's rules.
/// Throws vfsim::Error naming what is missing or invalid.
ParamValues instantiation_values(const TypeEntry& e);

/// Runs every check of the entry's kind (never throws for a misbehaving plugin that stays
/// within its noexcept contract; configuration errors become failed rows).
TypeReport check_type(const TypeEntry& e);

/// The report as a text table.
std::string format_report(const TypeReport& r);

/// Exit status of `vfsim conform` when a check failed (0 = all passed, 1 = input error,
/// 2 = usage error; 4 is taken by an interrupted run).
inline constexpr int exit_conformance_failure = 5;

/// `vfsim conform LIB.so [--type NAME]`; argv holds the arguments after "conform".
int conform_command(int argc, char** argv);

}  // namespace vfsim::conform
