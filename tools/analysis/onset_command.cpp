#include "analysis/onset_command.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include <vfsim/error.hpp>

#include "analysis/analysis_args.hpp"
#include "analysis/analysis_record.hpp"
#include "analysis/coupled_static.hpp"
#include "analysis/onset_scan.hpp"
#include "io/atomic_file.hpp"
#include "run/simulation.hpp"

namespace vfsim::analysis {

namespace fs = std::filesystem;
using Clock = AnalysisRecord::Clock;

namespace {

const char* usage =
    R"(usage: vfsim onset DECK [--p-min P] [--p-max P] [--p-step P] [--refine newton|regula-falsi]
                   [-o DIR] [--set key=value]... [--quiet]

The phonation onset pressure: p_sub (Pa) where the least stable eigenvalue of the fold–flow
system linearised about its flow-loaded static equilibrium (viscosity, membrane and the flow's
derivative included, contact excluded) crosses zero. Scans p_sub from --p-min (default 100) to
--p-max (2500) in steps of --p-step (100), then refines the first bracket: by Newton on the Hopf
conditions (default; its root is checked by the sign change of the growth rate across ±0.005 Pa,
and regula falsi takes over when that fails) or by regula falsi to a 0.01 Pa bracket. Writes DIR
(default results/<deck name>-onset): summary.json (onset_pressure_pa, onset_frequency_hz,
onset_refined_by, …), scan.csv (growth rate and frequency of the least stable mode per p_sub;
phase scan, newton or refine), deck.resolved.toml, timing.json, run.log. Exit status: 0 success
(also when no onset lies in the range: "onset_found": false), 1 input error, 2 usage error,
3 solver failure (also a state in contact).
)";

std::string number(double x) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", x);
    return b;
}

/// One model per subglottal pressure: the deck reloaded with --set flow.p_sub=p.
class PressureModels {
public:
    PressureModels(PluginManager& pm, const AnalysisArgs& a, const Vector& u_static)
        : pm_(pm), args_(a), u_static_(u_static) {}
    Model& at(double p) {
        model_.reset();
        deck_.reset();
        auto sets = args_.overrides;
        sets.push_back("flow.p_sub=" + number(p));
        deck_ = std::make_unique<Deck>(Deck::load(args_.deck, sets));
        model_.emplace(build_model(pm_.registry(), *deck_));
        prepare_couplings(*model_, u_static_);
        return *model_;
    }

private:
    PluginManager& pm_;
    const AnalysisArgs& args_;
    const Vector& u_static_;
    std::unique_ptr<Deck> deck_;
    std::optional<Model> model_;
};

void write_scan_csv(const fs::path& file, const OnsetResult& r) {
    std::string out = "p_sub_pa,growth_rate_1_s,frequency_hz,newton_iterations,phase,status\n";
    auto rows = [&](const std::vector<StabilityPoint>& pts, const char* phase) {
        for (const StabilityPoint& p : pts) {
            char b[160];
            std::snprintf(b, sizeof b, "%.17g,%.10e,%.10e,%d,%s,%s\n", p.p_sub, p.growth_rate, p.frequency_hz,
                          p.newton_iterations, phase, p.ok ? "ok" : "failed");
            out += b;
        }
    };
    rows(r.scan, "scan");
    for (const HopfIterate& h : r.newton) {
        char b[200];
        std::snprintf(b, sizeof b, "%.17g,%.10e,%.10e,%d,newton,ok\n", h.p_sub, h.growth_rate, h.frequency_hz,
                      h.equilibrium_iterations);
        out += b;
    }
    rows(r.refinement, "refine");
    write_file_atomic(file, out);
}

int run_onset(const AnalysisArgs& args, const OnsetSettings& os) {
    const auto t0 = Clock::now();
    PluginManager pm;
    pm.load_default_folders();
    Deck deck = Deck::load(args.deck, args.overrides);
    load_deck_plugins(pm, deck);
    Model m = build_model(pm.registry(), deck);
    if (m.couplings.empty()) throw Error(args.deck + ": vfsim onset needs a [flow] block (the deck has none)");
    AnalysisRecord rec(
        analysis_folder(args, "-onset"), deck, "onset",
        [](const fs::path& out) {
            std::error_code ec;
            fs::remove(out / "scan.csv", ec);
        },
        t0);
    const fs::path& out = rec.folder();
    Summary& summary = rec.summary;
    Summary& timing = rec.timing;
    const StaticState st = rec.solve_static(m);
    if (!st.converged) return rec.finish("failed", exit_solver_failure);
    const auto t_scan = Clock::now();
    PressureModels models(pm, args, st.u);
    const OnsetResult r = find_onset([&](double p) -> Model& { return models.at(p); }, st.u, os);
    timing.set("onset_s", seconds_since(t_scan));
    write_scan_csv(out / "scan.csv", r);
    summary.set("p_min_pa", os.p_min);
    summary.set("p_max_pa", os.p_max);
    summary.set("p_step_pa", os.p_step);
    summary.set("scan_points", static_cast<std::int64_t>(r.scan.size()));
    summary.set("refinement_points", static_cast<std::int64_t>(r.refinement.size()));
    summary.set("onset_found", r.found);
    if (!r.refined_by.empty()) summary.set("onset_refined_by", r.refined_by);
    summary.set("hopf_newton_iterations", static_cast<std::int64_t>(r.newton.size()));
    summary.set("flow_derivative", uses_plugin_flow_derivative(m) ? "plugin" : "finite differences");
    if (r.found) {
        summary.set("onset_pressure_pa", r.p_onset);
        summary.set("onset_frequency_hz", r.f_onset_hz);
        summary.set("onset_bracket_lo_pa", r.bracket_lo);
        summary.set("onset_bracket_hi_pa", r.bracket_hi);
        rec.log.line("vfsim: onset at p_sub = " + number(r.p_onset) + " Pa, f = " + number(r.f_onset_hz) + " Hz");
        return rec.finish("completed", exit_ok);
    }
    const bool failed_point = !r.scan.empty() && !r.scan.back().ok;
    if (failed_point || !r.refinement.empty()) return rec.fail(r.failure, exit_solver_failure);
    rec.log.line("vfsim: " + r.failure);  // no onset in the range: a result, not a failure
    summary.set("failure", r.failure);
    return rec.finish("completed", exit_ok);
}

}  // namespace

int onset_command(int argc, char** argv) {
    AnalysisArgs args;
    OnsetSettings os;
    try {
        args = parse_analysis_args(argc, argv, {"--p-min", "--p-max", "--p-step", "--refine"});
        if (args.values.count("--refine")) {
            const std::string& how = args.values["--refine"];
            if (how == "newton")
                os.refinement = OnsetRefinement::newton;
            else if (how == "regula-falsi")
                os.refinement = OnsetRefinement::regula_falsi;
            else
                throw std::invalid_argument("--refine takes newton or regula-falsi, not '" + how + "'");
        }
        if (args.values.count("--p-min")) os.p_min = real_value("--p-min", args.values["--p-min"]);
        if (args.values.count("--p-max")) os.p_max = real_value("--p-max", args.values["--p-max"]);
        if (args.values.count("--p-step")) os.p_step = real_value("--p-step", args.values["--p-step"]);
        if (os.p_min < 0 || os.p_max <= os.p_min || os.p_step <= 0)
            throw std::invalid_argument("need 0 <= --p-min < --p-max and --p-step > 0");
    } catch (const std::invalid_argument& e) {
        std::cerr << "vfsim: " << e.what() << "\n\n" << usage;
        return exit_usage;
    }
    if (args.help) {
        std::cout << usage;
        return exit_ok;
    }
    return with_run_exit_statuses([&] { return run_onset(args, os); });
}

}  // namespace vfsim::analysis
