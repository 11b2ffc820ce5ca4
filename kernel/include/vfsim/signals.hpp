#pragma once
/// @file signals.hpp
/// Signals: named scalars that plugins publish at every stored time level.
///
/// A coupling (a flow, an acoustic duct …) declares the signals it publishes, e.g.
/// {"flow_rate_m2_s", "m^2/s", "flow rate per unit depth"}; the kernel gives every
/// signal a slot, records it as a column of timeseries.csv, and lets other plugins read it by
/// name: a postprocessor (its setup() resolves the name) or another coupling (its inputs).
/// Naming a signal that no plugin publishes is an input error that lists the published ones.
///
/// Constants are the same idea for values fixed once, after the static state (a channel's
/// mid-plane position, say): they go to summary.json and may be named by other deck blocks,
/// e.g. a contact plane's position (`plane_from`).
#include <string>
#include <vector>

namespace vfsim {

/// Declaration of one signal or constant. The name carries the unit as every output key does
/// (`channel_width_m`, `flow_rate_m2_s`); `unit` repeats it in SI notation for the docs.
struct SignalSpec {
    std::string name;  ///< column / key name, snake_case with the unit at the end
    std::string unit;  ///< SI unit ("m", "m^2/s", "Pa", "1")
    std::string doc;   ///< one line
};

using SignalList = std::vector<SignalSpec>;

}  // namespace vfsim
