#pragma once
// Parameter sets of a type drawn from its declared ranges (the "parameter spread" of
// `vfsim conform`): a law is checked at its example values and at these, so a defect that
// shows only away from the example (a tangent wrong only when swollen, v ≠ 1) is found.
//
// Rules, per declared parameter (x0 = the example value, else the default):
//   real, range [lo, hi] finite on both sides    uniform on the middle 90 %, [lo + w/20, hi − w/20]
//   real, otherwise, x0 ≠ 0                       x0 · 2^U, U uniform on [−1, 1] (x0/2 … 2 x0),
//                                                 redrawn until inside the declared range
//   real, otherwise, x0 = 0                       uniform on [−1, 1] (in the parameter's unit),
//                                                 redrawn until inside the declared range
//   string with choices (one_of)                  one of the choices, uniformly
//   integer, boolean, free string, real list      kept at x0
// A required parameter without an example value cannot be instantiated at all (the example
// check fails first). The draws use the suite's seed (checks.hpp), so a report repeats.
#include <random>
#include <string>
#include <vector>

#include <vfsim/registry.hpp>

namespace vfsim::conform {

/// Parameter sets drawn per type besides the example (each is a full run of the kind's checks).
inline constexpr int spread_sets = 6;

struct ParameterSet {
    ParamValues values;
    std::string text;  ///< "E = 1930, nu = 0.213, ..." (the drawn parameters only)
};

/// True when some declared parameter is drawn by the rules above (else every set would repeat
/// the example).
bool has_spread(const TypeEntry& e);

/// `count` sets around `base` (the validated example values) by the rules above.
std::vector<ParameterSet> parameter_spread(const TypeEntry& e, const ParamValues& base, int count, std::mt19937_64& g);

/// A parameter value as a deck would write it: 2500, 0.4, "linear", true, [1, 2].
std::string value_text(const ParamValue& v);

}  // namespace vfsim::conform
