// The run of one simulation, in small steps (simulation.hpp lists the parts).
#include "run/simulation.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <optional>

#include <vfsim/error.hpp>

#include "drivers/static_solve.hpp"
#include "io/atomic_file.hpp"
#include "io/io_error.hpp"
#include "io/summary.hpp"
#include "run/checkpoint.hpp"
#include "run/deck_tables.hpp"
#include "run/interrupt.hpp"
#include "run/outputs.hpp"
#include "run/restart.hpp"
#include "run/run_folder.hpp"
#include "run/step_view.hpp"
#include "run/time_loop.hpp"
#include "version.hpp"

namespace vfsim {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

Simulation::Simulation(PluginManager& plugins, Deck deck)
    : deck_(std::move(deck)), model_(build_model(plugins.registry(), deck_)) {}

Simulation::~Simulation() = default;

int Simulation::run(const fs::path& out_dir, bool progress) {
    RunOptions opt;
    opt.progress = progress;
    return run(out_dir, opt);
}

namespace {

/// The state of one run into one folder.
class RunSession {
public:
    RunSession(const Deck& deck, Model& m, const fs::path& out_dir, const RunOptions& opt);
    int run();

private:
    bool static_phase(Vector& u_static);
    void setup_couplings(const Vector& u_static);
    int static_only(const Vector& u);
    int time_steps(const Vector& u_static);
    void restore(DynamicState& s, TimeLoop& loop);
    void write_checkpoint(const DynamicState& s, const TimeLoop& loop);
    int interrupted(int sig, const DynamicState& s, const TimeLoop& loop);
    int failed(const StepOutcome& o, const DynamicState& s, const TimeLoop& loop);
    int completed(const DynamicState& s, const TimeLoop& loop);
    void progress(int n, const DynamicState& s);
    void log_header();
    void log_counts(const DynamicState& s, const TimeLoop& loop);
    int postprocessing_failed(const std::string& why);
    int finish(const std::string& status, int code, const std::string& last_line = {});

    const Deck& deck_;
    Model& m_;
    System& sys_;
    const fs::path out_dir_;
    const RunOptions opt_;
    std::optional<RunFolder> folder_;  ///< the lock on out_dir_, held for the run
    const Clock::time_point t0_ = Clock::now();
    Clock::time_point last_report_ = t0_;
    std::uint64_t deck_hash_ = 0, mesh_hash_ = 0;
    std::optional<RestartInput> restart_;
    int checkpoint_every_ = 0, checkpoint_step_ = -1;
    std::optional<RunLog> log_;
    std::optional<FieldWriter> fields_;
    Summary summary_, timing_;  ///< timing.json: measured times never go to summary.json
    /// What a restart takes over as it was (the summary before the time loop).
    std::vector<std::pair<std::string, Summary::Value>> loop_summary_;
    SparseMatrix J_;
    KluSolver solver_;
    NewtonCache cache_;
    SystemStepView view_;
    LevelRecorder recorder_;
    Vector u_static_;
    int static_iterations_ = 0;
    int log_every_ = 1;    ///< run.log gets the counts every this many steps (about 20 lines a run)
    double output_s_ = 0;  ///< wall time of recording and postprocessing (s)
    /// Start of the time steps' loop: timing.json steps_s is the loop's wall time (s), without
    /// the set-up before it and the postprocessors' finish and files after it.
    Clock::time_point steps_t0_;
};

RunSession::RunSession(const Deck& deck, Model& m, const fs::path& out_dir, const RunOptions& opt)
    : deck_(deck),
      m_(m),
      sys_(*m.system),
      out_dir_(out_dir),
      opt_(opt),
      J_(m.system->pattern()),
      view_(*m.system, m.signals, m.contacts, m.settings.steps, m.settings.dt),
      recorder_(m, view_) {
    solver_.set_ordering(m.settings.ordering);
}

int RunSession::run() {
    // The identity of the input a checkpoint is valid for. The deck text is the content
    // without the provenance comments, so the same deck reached by another path still matches.
    deck_hash_ = text_hash(deck_.resolved_text(false));
    mesh_hash_ = mesh_hash(sys_.mesh());
    // The folder first, before anything in it is read or changed: never a foreign folder, and
    // never two runs at once (the lock is held until this session ends).
    folder_.emplace(out_dir_);
    // A file over the size limit (RLIMIT_FSIZE) must fail its write with EFBIG, an OutputError
    // with the file's name, rather than kill the run by SIGXFSZ.
    std::signal(SIGXFSZ, SIG_IGN);
    if (opt_.restart) {
        if (!m_.settings.dynamic) throw Error("cannot restart: the deck has no time stepping ([time] t_end = 0)");
        restart_ = read_restart(out_dir_, deck_hash_, mesh_hash_);  // before anything in out_dir changes
    }
    checkpoint_every_ = opt_.checkpoint_every > 0 ? opt_.checkpoint_every
                        : restart_                ? static_cast<int>(restart_->ck.checkpoint_every)
                                                  : 0;
    // SIGINT/SIGTERM stop the run cleanly: checked between the static load levels and between
    // the time steps (a second signal ends the run at once).
    InterruptGuard interrupts;

    if (!restart_) remove_previous_results(out_dir_);
    log_.emplace(out_dir_ / "run.log", restart_.has_value());
    log_header();
    deck_.write_resolved(out_dir_ / "deck.resolved.toml");
    fields_.emplace(out_dir_, sys_.mesh(), sys_.dofs(), restart_ ? &restart_->ck.fields : nullptr);
    for (const auto& [name, values] : m_.cell_fields) fields_->add_cell_field(name, &values);
    if (restart_) {
        for (const auto& [key, value] : restart_->ck.summary)
            std::visit([&, &key = key](const auto& x) { summary_.set(key, x); }, value);
        u_static_ = restart_->ck.u_static;
    } else {
        summary_.set("status", "running");
        summary_.set("vfsim_version", version_string());
    }
    m_.set_traction_phase(false);
    if (!restart_ && !static_phase(u_static_)) {
        if (const int sig = InterruptGuard::signal_received()) {
            summary_.set("interrupted_by", signal_name(sig));
            return finish("interrupted", exit_interrupted);
        }
        return finish("failed", exit_solver_failure);
    }
    setup_couplings(u_static_);
    if (!m_.settings.dynamic) return static_only(u_static_);
    return time_steps(u_static_);
}

/// Static equilibrium by load stepping, with the areas of every region before and after.
bool RunSession::static_phase(Vector& u) {
    double total_ref = 0;
    for (const Region& r : sys_.regions()) {
        double a = 0;
        for (int c : r.cells) a += sys_.cell_measure(c);
        summary_.set(r.name + "_area_ref_m2", a);
        total_ref += a;
    }
    summary_.set("total_area_ref_m2", total_ref);
    for (const auto& [key, value] : m_.summary_scalars) summary_.set(key, value);

    NewtonSettings static_newton = m_.settings.newton;
    static_newton.reuse_jacobian = m_.settings.static_reuse;  // [static] jacobian
    NewtonCache static_cache;
    const auto t_static = Clock::now();
    StaticResult st = solve_static(
        sys_, u, m_.settings.load_steps, J_, solver_, static_newton,
        [] { return InterruptGuard::signal_received() != 0; }, &static_cache);
    // The benchmark's ms per time step leave the static solve out (it dominates short 3D runs).
    timing_.set("static_s", std::chrono::duration<double>(Clock::now() - t_static).count());
    for (const auto& r : st.levels) static_iterations_ += r.iterations;
    summary_.set("static_load_steps", m_.settings.load_steps);
    summary_.set("static_newton_iterations", static_iterations_);
    if (m_.settings.static_reuse) summary_.set("static_jacobian_factorisations", static_cache.factorisations);
    if (st.stopped_level > 0) {
        const std::string msg =
            "interrupted during the static solve, before load level " + std::to_string(st.stopped_level) + " of " +
            std::to_string(m_.settings.load_steps) +
            "; nothing to resume (a restart needs a checkpoint of the time steps): run again with " + "vfsim run " +
            deck_.file().string() + " -o " + out_dir_.string();
        log_->line("vfsim: " + msg);
        summary_.set("interruption", msg);
        return false;
    }
    log_->note("vfsim: static solve converged in " + std::to_string(m_.settings.load_steps) + " load levels, " +
               std::to_string(static_iterations_) + " Newton iterations");
    if (!st.converged) {
        const NewtonRecord& r = st.levels.back();
        const std::string msg = "static solve failed at load level " + std::to_string(st.failed_level) + " of " +
                                std::to_string(m_.settings.load_steps) + ": " + r.failure +
                                "; residual history (N/m): " + residual_history(r);
        log_->line("vfsim: " + msg);
        summary_.set("failure", msg);
        return false;
    }
    double total_sw = 0;
    for (const Region& r : sys_.regions()) {
        double a = 0;
        for (int c : r.cells) a += sys_.cell_measure(c) * sys_.deformation_gradient(c, u).determinant();
        summary_.set(r.name + "_area_swollen_m2", a);
        total_sw += a;
    }
    summary_.set("total_area_swollen_m2", total_sw);
    fields_->write(0, 0.0, u, nullptr);
    return true;
}

/// The couplings and contact planes on the static state (also on a restart: the same state
/// gives the same constants, and the summary keys they set keep their place).
void RunSession::setup_couplings(const Vector& u_static) {
    RunResults results(summary_);
    m_.couplings.setup(sys_, u_static, m_.settings.dt, results, m_.constants);
    m_.contacts.place_planes(sys_, m_.constants);
    if (!restart_) write_static_surface(out_dir_, m_, u_static);
}

int RunSession::static_only(const Vector& u) {
    std::string why;
    if (!m_.couplings.start(sys_, u, 0.0, m_.signals, why)) {
        log_->line("vfsim: " + why);
        summary_.set("failure", why);
        return finish("failed", exit_solver_failure);
    }
    recorder_.observe_static(u);
    summary_.set("steps", 0);
    if (const std::string err = finish_postprocessors(m_, summary_, out_dir_); !err.empty())
        return postprocessing_failed(err);
    return finish(
        "completed", exit_ok,
        "vfsim: completed: static solve converged (" + std::to_string(static_iterations_) + " Newton iterations)");
}

/// The state a restart continues: the level, the couplings, the Newton and KLU state.
void RunSession::restore(DynamicState& s, TimeLoop& loop) {
    Checkpoint& ck = restart_->ck;
    const auto ndof = static_cast<Eigen::Index>(sys_.num_dofs());
    bool fits = ck.u.size() == ndof && ck.v.size() == ndof && ck.a.size() == ndof &&
                ck.pressures.size() == sys_.pressures().size() && ck.post_states.size() == m_.post.size() &&
                ck.signals.size() == m_.signals.values().size() && ck.step >= 0 && ck.step <= m_.settings.steps;
    for (size_t i = 0; fits && i < ck.pressures.size(); ++i)
        fits = ck.pressures[i].size() == sys_.pressures()[i].nodal_pressure.size();
    if (!fits) throw Error("checkpoint '" + (out_dir_ / "checkpoint.bin").string() + "' does not fit this model");
    s.u = ck.u, s.v = ck.v, s.a = ck.a;
    s.t = ck.t, s.step = static_cast<int>(ck.step);
    for (size_t i = 0; i < ck.pressures.size(); ++i) sys_.pressures()[i].nodal_pressure = ck.pressures[i];
    m_.signals.restore(ck.signals);
    m_.couplings.load_states(ck.coupling_states);
    sys_.set_history(ck.history);
    cache_ = ck.newton_cache;
    solver_.restore(J_, ck.klu);
    loop.set_contact_update_state(ck.contact_slopes);
    loop.total_iterations = static_cast<long>(ck.newton_iterations_total);
    loop.cut_steps = static_cast<long>(ck.cut_steps);
    for (size_t i = 0; i < m_.post.size(); ++i) m_.post[i]->load_state(ck.post_states[i]);
    log_->line("vfsim: restarted from '" + (out_dir_ / "checkpoint.bin").string() + "' at step " +
               std::to_string(s.step) + " (t = " + fmt(s.t) + " s)");
}

/// The checkpoint of the current level. The timeseries is synced first, so a checkpoint on
/// disk never refers to rows that are not.
void RunSession::write_checkpoint(const DynamicState& s, const TimeLoop& loop) {
    TimeseriesWriter& series = recorder_.series();
    series.sync();
    Checkpoint ck;
    ck.deck_hash = deck_hash_, ck.mesh_hash = mesh_hash_;
    ck.checkpoint_every = checkpoint_every_;
    ck.step = s.step, ck.t = s.t;
    ck.u = s.u, ck.v = s.v, ck.a = s.a;
    ck.u_static = u_static_;
    for (const PressureTerm& p : sys_.pressures()) ck.pressures.push_back(p.nodal_pressure);
    ck.signals = m_.signals.values();
    ck.coupling_states = m_.couplings.save_states();
    ck.history = sys_.history();
    ck.newton_cache = cache_;
    ck.klu = solver_.snapshot();
    ck.contact_slopes = loop.contact_update_state();
    ck.newton_iterations_total = loop.total_iterations;
    ck.cut_steps = loop.cut_steps;
    ck.series_bytes = series.bytes(), ck.series_rows = series.rows(), ck.series_hash = series.digest();
    ck.fields = fields_->entries();
    ck.summary = loop_summary_;
    for (const auto& p : m_.post) ck.post_states.push_back(p->save_state());
    write_file_atomic(out_dir_ / "checkpoint.bin", encode_checkpoint(ck));
    checkpoint_step_ = s.step;
}

int RunSession::time_steps(const Vector& u_static) {
    if (restart_)
        recorder_.open(out_dir_ / "timeseries.csv", &restart_->series_prefix,
                       static_cast<std::size_t>(restart_->ck.series_rows));
    else
        recorder_.open(out_dir_ / "timeseries.csv", nullptr, 0);
    loop_summary_ = summary_.entries();
    TimeLoop loop(m_, J_, solver_, cache_);
    DynamicState s;
    if (restart_) {
        restore(s, loop);
    } else {
        s.u = u_static;
        s.v.setZero(u_static.size());
        s.a.setZero(u_static.size());
        std::string why;
        if (!m_.couplings.start(sys_, s.u, 0.0, m_.signals, why)) {
            log_->line("vfsim: " + why);
            summary_.set("failure", why);
            recorder_.series().commit();
            return finish("failed", exit_solver_failure);
        }
        recorder_.record(s, 0);  // the first step is unloaded by the couplings (p⁰ = 0)
    }
    m_.set_traction_phase(true);
    steps_t0_ = Clock::now();
    for (int n = s.step; n < m_.settings.steps; ++n) {
        if (const int sig = InterruptGuard::signal_received()) return interrupted(sig, s, loop);
        const StepOutcome o = loop.advance(s);
        if (!o.ok) return failed(o, s, loop);
        if (o.cut_depth > 0)
            log_->line("vfsim: step " + std::to_string(n + 1) + " (t = " + fmt((n + 1) * m_.settings.dt) +
                       " s) was cut to depth " + std::to_string(o.cut_depth) + " (smallest sub-step " +
                       fmt(m_.settings.dt / std::ldexp(1.0, o.cut_depth)) + " s) after: " + o.cut_reason);
        const auto t_out = Clock::now();
        recorder_.record(s, o.iterations);
        output_s_ += std::chrono::duration<double>(Clock::now() - t_out).count();
        if (m_.settings.fields_every > 0 && s.step % m_.settings.fields_every == 0)
            fields_->write(s.step, s.t, s.u, &s.v);
        if (checkpoint_every_ > 0 && s.step % checkpoint_every_ == 0) write_checkpoint(s, loop);
        if (s.step % log_every_ == 0) log_counts(s, loop);
        progress(n, s);
    }
    return completed(s, loop);
}

int RunSession::interrupted(int sig, const DynamicState& s, const TimeLoop& loop) {
    if (checkpoint_step_ != s.step) write_checkpoint(s, loop);
    recorder_.series().commit();
    summary_.set("steps", s.step);
    summary_.set("newton_iterations_total", loop.total_iterations);
    summary_.set("cut_steps", loop.cut_steps);
    summary_.set("jacobian_factorisations", cache_.factorisations);
    summary_.set("newton_fallbacks", cache_.fallbacks);
    const std::string msg = "interrupted at step " + std::to_string(s.step) + " (t = " + fmt(s.t) +
                            " s); resume with: " + resume_command(deck_, out_dir_);
    summary_.set("interrupted_by", signal_name(sig));
    summary_.set("interruption", msg);
    log_->line("vfsim: " + msg);
    return finish("interrupted", exit_interrupted);
}

int RunSession::failed(const StepOutcome& o, const DynamicState& s, const TimeLoop& loop) {
    log_->line("vfsim: " + o.failure);
    summary_.set("steps", s.step);
    summary_.set("newton_iterations_total", loop.total_iterations);
    summary_.set("newton_failures", o.newton_failed ? 1 : 0);
    summary_.set("cut_steps", loop.cut_steps);
    summary_.set("newton_fallbacks", cache_.fallbacks);
    summary_.set("failure", o.failure);
    // No checkpoint here: the solver state has moved on through the rejected attempts, so one
    // of level n would not continue as this run did. The last periodic one does (a restart
    // from it meets the same failure).
    recorder_.series().commit();
    fields_->write(s.step, s.t, s.u, &s.v);
    return finish("failed", exit_solver_failure);
}

int RunSession::completed(const DynamicState& s, const TimeLoop& loop) {
    timing_.set("steps_s", std::chrono::duration<double>(Clock::now() - steps_t0_).count());
    const RunSettings& rs = m_.settings;
    recorder_.series().commit();
    if (rs.fields_every == 0 || s.step % rs.fields_every != 0) fields_->write(s.step, s.t, s.u, &s.v);
    summary_.set("steps", s.step);
    summary_.set("dt_s", rs.dt);
    summary_.set("t_end_s", s.t);
    summary_.set("newton_iterations_total", loop.total_iterations);
    summary_.set("newton_iterations_per_step_mean",
                 rs.steps ? static_cast<double>(loop.total_iterations) / rs.steps : 0.0);
    summary_.set("newton_failures", 0);
    summary_.set("cut_steps", loop.cut_steps);
    summary_.set("jacobian_factorisations", cache_.factorisations);
    // Solves where modified Newton failed and plain Newton (fresh Jacobians) converged instead.
    summary_.set("newton_fallbacks", cache_.fallbacks);
    if (const std::string err = finish_postprocessors(m_, summary_, out_dir_); !err.empty())
        return postprocessing_failed(err);
    // Where the time went (bench/run_bench.py reads it).
    timing_.set("assembly_s", cache_.assembly_s);
    timing_.set("factorisation_s", cache_.factor_s);
    timing_.set("solve_s", cache_.solve_s);
    timing_.set("flow_s", loop.coupling_s);
    timing_.set("output_s", output_s_);
    // Said last, once every file is written (finish): a run that fails writing never says so.
    return finish("completed", exit_ok,
                  "vfsim: completed " + std::to_string(s.step) + " steps, " + std::to_string(loop.total_iterations) +
                      " Newton iterations" +
                      (loop.cut_steps ? ", " + std::to_string(loop.cut_steps) + " cut steps" : std::string()));
}

/// A progress line on stderr every 2 s, with the ETA.
void RunSession::progress(int n, const DynamicState& s) {
    if (!opt_.progress || std::chrono::duration<double>(Clock::now() - last_report_).count() <= 2.0) return;
    last_report_ = Clock::now();
    const int nsteps = m_.settings.steps;
    const double el = std::chrono::duration<double>(last_report_ - t0_).count();
    const int done = n + 1 - (restart_ ? static_cast<int>(restart_->ck.step) : 0);
    const double eta = el / done * (nsteps - n - 1);
    std::fprintf(stderr, "vfsim: step %d/%d  t = %.5g s  %.0f%%  elapsed %.1f s  ETA %.1f s\n", n + 1, nsteps, s.t,
                 100.0 * (n + 1) / nsteps, el, eta);
}

/// run.log's opening: what ran, on what, with which build (not echoed on stderr).
void RunSession::log_header() {
    const Mesh& mesh = sys_.mesh();
    std::error_code ec;
    log_->note("vfsim " + version_string() + (restart_ ? ": restart" : ": run"));
    std::string deck = "deck: " + fs::absolute(deck_.file(), ec).lexically_normal().string();
    for (const std::string& o : deck_.overrides()) deck += " --set " + o;
    log_->note(deck);
    log_->note("output: " + fs::absolute(out_dir_, ec).lexically_normal().string());
    log_->note("mesh: " + mesh.source + ": " + std::to_string(sys_.dim()) + "D, " + std::to_string(mesh.nodes.size()) +
               " nodes, " + std::to_string(mesh.cells.size()) + " cells, " + std::to_string(mesh.facets.size()) +
               " facets; " + std::to_string(sys_.num_dofs()) + " unknowns");
    const RunSettings& rs = m_.settings;
    if (rs.dynamic) {
        log_every_ = std::max(1, rs.steps / 20);
        log_->note("time: dt = " + fmt(rs.dt) + " s, t_end = " + fmt(rs.t_end) + " s, " + std::to_string(rs.steps) +
                   " steps; " + std::to_string(rs.load_steps) + " static load levels; counts every " +
                   std::to_string(log_every_) + " steps");
    } else {
        log_->note("time: static state only, " + std::to_string(rs.load_steps) + " load levels");
    }
}

/// A line of counts in run.log (every log_every_ steps).
void RunSession::log_counts(const DynamicState& s, const TimeLoop& loop) {
    const int done = s.step - (restart_ ? static_cast<int>(restart_->ck.step) : 0);
    const double el = std::chrono::duration<double>(Clock::now() - t0_).count();
    char wall[32];
    std::snprintf(wall, sizeof wall, "%.1f", el);
    log_->note("step " + std::to_string(s.step) + "/" + std::to_string(m_.settings.steps) + " t = " + fmt(s.t) +
               " s: Newton iterations " + std::to_string(loop.total_iterations) + " in total, cut steps " +
               std::to_string(loop.cut_steps) + ", Jacobian factorisations " + std::to_string(cache_.factorisations) +
               "; " + std::to_string(done) + " steps in " + wall + " s");
}

/// A postprocessor failed at the end: a deck error (exit 1), but the run's results are kept and
/// summary.json says "failed" and why.
int RunSession::postprocessing_failed(const std::string& why) {
    summary_.set("failure", why);
    return finish("failed", exit_input_error, "vfsim: error: " + why);
}

int RunSession::finish(const std::string& status, int code, const std::string& last_line) {
    summary_.set("status", status);
    timing_.set("wall_time_s", std::chrono::duration<double>(Clock::now() - t0_).count());
    fields_->finish();
    timing_.write(out_dir_ / "timing.json");
    summary_.write(out_dir_ / "summary.json");  // last: a sweep takes it as the sign of a finished run
    try {
        if (!last_line.empty()) log_->line(last_line);
        log_->note("vfsim: status " + status + ", exit status " + std::to_string(code));
    } catch (const OutputError&) {
        // The log says less than the summary: take back a "completed" it could not record.
        std::error_code ec;
        if (code == exit_ok) fs::remove(out_dir_ / "summary.json", ec);
        throw;
    }
    return code;
}

}  // namespace

int Simulation::run(const fs::path& out_dir, const RunOptions& options) {
    try {
        return RunSession(deck_, model_, out_dir, options).run();
    } catch (const fs::filesystem_error& e) {
        // Any file-system failure of the output side is an output error (exit status 6).
        std::string where = e.path1().string();
        if (!e.path2().empty()) where += "', '" + e.path2().string();
        throw OutputError("cannot write the results in '" + out_dir.string() + "': " + e.code().message() + " ('" +
                          where + "')");
    }
}

}  // namespace vfsim
