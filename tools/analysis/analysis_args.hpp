#pragma once
// The command line of the analysis commands (`vfsim modal`, later `vfsim onset`): a deck, -o DIR,
// --set key=value, --quiet as for `vfsim run`, plus options of the analysis.
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace vfsim::analysis {

struct AnalysisArgs {
    std::string deck, out;
    std::vector<std::string> overrides;
    bool quiet = false;
    bool help = false;
    std::map<std::string, std::string> values;  ///< the analysis' own options, by name (e.g. "-n")
};

/// Parse argv (after the command). `options` lists the analysis' options that take a value
/// (each as it is typed, e.g. "-n", "--p-min"). Throws std::invalid_argument on a usage error.
AnalysisArgs parse_analysis_args(int argc, char** argv, const std::vector<std::string>& options);

/// A whole number ≥ 1 from an option's text; throws std::invalid_argument naming the option.
int positive_count(const std::string& option, const std::string& text);
/// A finite real number from an option's text; throws std::invalid_argument naming the option.
double real_value(const std::string& option, const std::string& text);

/// Runs an analysis and maps what it throws to the exit statuses of `vfsim run` (output folder
/// busy 7, output error 6, anything else an input error 1), printing the message.
int with_run_exit_statuses(const std::function<int()>& analysis);

}  // namespace vfsim::analysis
