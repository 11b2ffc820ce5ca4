#pragma once
// The frame every analysis command (`vfsim modal`, `vfsim onset`) writes its results in: the
// claimed output folder, its run log, the resolved deck, and summary.json / timing.json, which
// are written last so that a folder whose summary says "completed" is whole.
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>

#include "analysis/analysis_args.hpp"
#include "analysis/static_state.hpp"
#include "input/deck.hpp"
#include "io/summary.hpp"
#include "run/outputs.hpp"
#include "run/run_folder.hpp"
#include "run/simulation.hpp"

namespace vfsim::analysis {

/// DIR of `-o DIR`, or results/<deck name><suffix> (e.g. suffix "-modal") without -o.
std::filesystem::path analysis_folder(const AnalysisArgs& args, const std::string& suffix);

/// One analysis's output folder while the analysis runs.
class AnalysisRecord {
public:
    using Clock = std::chrono::steady_clock;

    /// Claims `out` (marker and lock, as a run's folder: a foreign folder is refused), removes a
    /// previous run's results and, through `remove_own_results`, the analysis's own files of an
    /// earlier analysis in `out`; opens run.log, writes deck.resolved.toml and marks
    /// summary.json's "status" as "running" with "analysis": `analysis`. `started` is when the
    /// command started (wall_time_s counts from it).
    AnalysisRecord(const std::filesystem::path& out, const Deck& deck, const std::string& analysis,
                   const std::function<void(const std::filesystem::path&)>& remove_own_results,
                   Clock::time_point started);

    const std::filesystem::path& folder() const { return out_; }

    /// The deck's static state (no flow, no contact) with `static_s` (s) in timing.json and
    /// `static_newton_iterations` in summary.json; a failure is logged and its reason recorded
    /// as the summary's "failure".
    StaticState solve_static(Model& m);

    /// Records `failure` (run.log and the summary's "failure") and finishes as "failed".
    int fail(const std::string& failure, int exit_code);

    /// Writes timing.json (with wall_time_s) and then summary.json with `status`; returns
    /// `exit_code` for the command to return.
    int finish(const std::string& status, int exit_code);

private:
    // Declared first: members are initialised in this order, and the folder must be claimed
    // before run.log is opened in it.
    std::filesystem::path out_;
    RunFolder claim_;
    Clock::time_point started_;

public:
    Summary summary;  ///< summary.json's entries
    Summary timing;   ///< timing.json's entries (s)
    RunLog log;
};

/// Seconds since `t`.
double seconds_since(AnalysisRecord::Clock::time_point t);

}  // namespace vfsim::analysis
