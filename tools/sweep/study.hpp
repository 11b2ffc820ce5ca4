#pragma once
// A parameter study (`vfsim sweep STUDY.toml`): a base deck, overrides for every case, a grid
// of values whose product makes the cases, and variants that each run the whole grid.
//
// The study file (TOML):
//
//   deck = "../decks/m5_swelling.toml"   # base deck, relative to the study file (required)
//   command = "run"                      # optional: the command each case runs: "run" (default),
//                                        # "modal" or "onset" (the analyses of tools/analysis)
//   set = ["time.t_end=0.5"]             # optional: --set overrides applied to every case
//   [grid]                               # optional: value lists; keys are --set keys
//   "params.v" = [1.0, 1.05, 1.10]       # (unquoted dotted keys, params.v = [...], work too)
//   "params.m_slope" = [0.0, -0.4]
//   [[variant]]                          # optional; each variant runs the whole grid;
//   name = "no_mass_change"              #   default: one variant "base" without overrides
//   set = ["model.density=\"reference\""]
//
// Overrides of a case, in the order they are applied: the study's `set`, the variant's `set`,
// then one "key=value" per grid key (so a variant may replace a study-wide value; setting a
// grid key anywhere else is an error, since the grid would always win).
//
// A reference case (optional): cases that read an earlier case's run folder, e.g. the damage
// field of the unswollen run that distributes the swelling (physics-spec-3d-growth.md A11):
//
//   [reference_case]
//   key = "region.0.cell_parameter_run"  # the --set key the sweep gives that case's folder
//   grid = { "params.v" = 1.0 }          # which case: this one's values with these replaced
//
// Each case whose values differ from `grid` depends on the case of the same variant with those
// values replaced: it gets `--set key="<DIR/cases/<reference>>"` (absolute), starts only once
// that case has completed, and fails without running when it failed. A case that is its own
// reference gets nothing. Every `grid` key must be a grid key and its value one of its values.
//
// Cases are ordered by variant (file order), then by the grid's product in lexicographic order
// of the keys as written (the first key varies slowest, values in the order listed). A case is
// named "<variant>__<k1>=<x1>__<k2>=<x2>…" with the last component of each key (the whole key
// when two keys share a last component), strings reduced to their last path component, and
// every character outside [A-Za-z0-9._+=-] replaced by '_'.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/table.hpp"

namespace vfsim::sweep {

/// One value of a grid key.
struct GridValue {
    std::string toml;  ///< the value as TOML text, used in "--set key=<toml>" ("1.05", "\"a.msh\"")
    std::string name;  ///< its form in a case name ("1.05", "a.msh"), not yet sanitized
    Cell cell;         ///< its form in study.csv / study.json
};

/// One key of the grid with its values in file order.
struct GridKey {
    std::string key;    ///< dotted --set key ("params.v")
    std::string label;  ///< short form in case names ("v")
    std::vector<GridValue> values;
};

struct Variant {
    std::string name;
    std::vector<std::string> set;  ///< overrides "key=value"
};

struct Case {
    std::string name;                      ///< folder name under DIR/cases
    std::string variant;                   ///< Variant::name
    std::vector<std::size_t> value_index;  ///< per grid key, the index of its value
    std::vector<std::string> overrides;    ///< everything passed as --set, in order
    /// Index (into Study::cases) of the case whose folder this one reads ([reference_case]), or -1.
    int reference = -1;
};

struct Study {
    std::filesystem::path file;  ///< the study file as given
    std::filesystem::path deck;  ///< the base deck: study folder / deck, lexically normal
    std::vector<std::string> set;
    std::vector<GridKey> grid;
    std::vector<Variant> variants;
    std::vector<Case> cases;

    std::string command = "run";  ///< what each case runs: "run", "modal" or "onset"
    std::string reference_key;    ///< [reference_case] key ("" without one)
};

/// Read and check a study file, and expand its cases. Throws vfsim::Error with file:line:col
/// for syntax errors, unknown keys (with a "did you mean"), values of the wrong kind, empty or
/// repeated grid values, repeated or malformed variant names, overrides of a grid key, a missing
/// base deck and two cases that would share a folder. The cases' decks are not loaded here.
Study load_study(const std::filesystem::path& file);

/// The key of an override "a.b = x" with each component trimmed ("a.b"); empty if malformed.
std::string override_key(const std::string& override_text);

}  // namespace vfsim::sweep
