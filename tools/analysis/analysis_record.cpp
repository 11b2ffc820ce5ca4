#include "analysis/analysis_record.hpp"

namespace vfsim::analysis {

namespace fs = std::filesystem;

fs::path analysis_folder(const AnalysisArgs& args, const std::string& suffix) {
    if (!args.out.empty()) return fs::path(args.out);
    return fs::path("results") / (fs::path(args.deck).stem().string() + suffix);
}

double seconds_since(AnalysisRecord::Clock::time_point t) {
    return std::chrono::duration<double>(AnalysisRecord::Clock::now() - t).count();
}

AnalysisRecord::AnalysisRecord(const fs::path& out, const Deck& deck, const std::string& analysis,
                               const std::function<void(const fs::path&)>& remove_own_results,
                               Clock::time_point started)
    : out_(out), claim_(out), started_(started), log(out / "run.log", false) {
    remove_previous_results(out_);
    remove_own_results(out_);
    deck.write_resolved(out_ / "deck.resolved.toml");
    summary.set("status", "running");
    summary.set("analysis", analysis);
}

StaticState AnalysisRecord::solve_static(Model& m) {
    const auto t = Clock::now();
    StaticState st = solve_static_state(m);
    timing.set("static_s", seconds_since(t));
    summary.set("static_newton_iterations", st.newton_iterations);
    if (!st.converged) {
        log.line("vfsim: " + st.failure);
        summary.set("failure", st.failure);
    }
    return st;
}

int AnalysisRecord::fail(const std::string& failure, int exit_code) {
    log.line("vfsim: " + failure);
    summary.set("failure", failure);
    return finish("failed", exit_code);
}

int AnalysisRecord::finish(const std::string& status, int exit_code) {
    summary.set("status", status);
    timing.set("wall_time_s", seconds_since(started_));
    timing.write(out_ / "timing.json");
    summary.write(out_ / "summary.json");  // last, as for `vfsim run`
    return exit_code;
}

}  // namespace vfsim::analysis
