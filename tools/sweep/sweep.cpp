// `vfsim sweep`: check every case, run the rest as child processes, write the study table.
//
// The children are `vfsim run` processes of this same executable (/proc/self/exe), so a case
// runs exactly as `vfsim run` would run it by hand, a crash takes down one case only, and the
// cores are shared by processes rather than by threads inside one solver.
//
// Signals: SIGINT, SIGTERM and SIGCHLD are blocked while cases run and are taken with
// sigtimedwait() in the one loop that also starts and reaps the children, so no signal can
// slip in between "is anything left to do" and "wait" (the classic race of a flag set by a
// handler). Children get the original mask back before exec, and die with the sweep
// (PR_SET_PDEATHSIG) if it is killed outright.
#include "sweep/sweep.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <toml++/toml.h>

#include <vfsim/error.hpp>

#include "input/deck.hpp"
#include "io/atomic_file.hpp"
#include "io/io_error.hpp"
#include "io/printable.hpp"
#include "io/text_input.hpp"
#include "plugins/loader.hpp"
#include "run/cell_parameter.hpp"
#include "run/deck_check.hpp"
#include "run/run_folder.hpp"
#include "run/simulation.hpp"
#include "sweep/ranks.hpp"
#include "sweep/study.hpp"
#include "sweep/table.hpp"

namespace vfsim::sweep {

namespace fs = std::filesystem;
using clock = std::chrono::steady_clock;

const char* const usage =
    "usage: vfsim sweep STUDY.toml [-o DIR] [-j N] [--shard K/N] [--check [--no-deck-plugins] | --table]\n"
    "       mpirun -np R vfsim sweep STUDY.toml [-o DIR] [-j N]\n"
    "\n"
    "Run every case of a parameter study, at most N at once (default: the number of cores), each\n"
    "as `vfsim run` into DIR/cases/<case> (default DIR: results/<study name>), then write the\n"
    "table of all summaries to DIR/study.csv and DIR/study.json. Every case's deck is checked\n"
    "before anything runs. Cases already completed with the same overrides are skipped, so an\n"
    "interrupted sweep (Ctrl-C) is finished by running the same command again. Started by\n"
    "mpirun, the cases are dealt round-robin over the ranks (case i to rank i mod R), and rank 0\n"
    "gathers the table, the same bytes as a one-machine sweep's.\n"
    "\n"
    "  -o DIR     output folder\n"
    "  -j N       number of cases run at once (per MPI rank or shard; default: the cores this\n"
    "             process may use)\n"
    "  --shard K/N  run only the cases i with i mod N = K (0 <= K < N), e.g. one task of a Slurm\n"
    "             job array; writes no table: --table (or a last sweep without --shard) does\n"
    "  --check    check every case's deck and list the cases with their overrides; run nothing\n"
    "  --no-deck-plugins  with --check: do not load the libraries the deck's [plugins] names\n"
    "             (a deck is code; as VFSIM_NO_DECK_PLUGINS=1, see vfsim check)\n"
    "  --table    only write study.csv and study.json from the case folders as they are (after\n"
    "             the shards of a job array); cases not finished are \"pending\"\n"
    "\n"
    "Study file: see README.md, \"Parameter studies\". Exit status: 0 all cases completed,\n"
    "1 bad study file (or, with --check, an invalid case), 2 usage error, 3 a case failed,\n"
    "6 the output folder cannot be written, 7 another sweep is writing into it,\n"
    "128 + signal number when interrupted.\n";

namespace {

/// One line of progress to stderr in a single write(2): std::cerr writes every << on its own,
/// and under mpirun the ranks' fragments would interleave inside a line.
class Line {
public:
    Line() = default;
    Line(const Line&) = delete;
    Line& operator=(const Line&) = delete;
    ~Line() {
        text_ << '\n';
        const std::string t = text_.str();
        std::cerr.flush();
        std::fwrite(t.data(), 1, t.size(), stderr);
        std::fflush(stderr);
    }
    template <class T>
    Line& operator<<(const T& v) {
        text_ << v;
        return *this;
    }

private:
    std::ostringstream text_;
};

struct Options {
    fs::path study, out;
    unsigned jobs = 0;
    bool help = false;
    bool check = false;            ///< only check every case's deck and list the cases
    bool table = false;            ///< only write the table from the case folders; run nothing
    bool no_deck_plugins = false;  ///< with check: the decks' [plugins] libraries are not loaded
    int shard = 0, shards = 1;     ///< --shard K/N: this process runs the cases i with i % N == K
};

unsigned core_count() {
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0)
        return static_cast<unsigned>(CPU_COUNT(&set));
    const unsigned n = std::thread::hardware_concurrency();
    return n > 0 ? n : 1;
}

/// The default -j: the cores this process may use, shared with the other ranks on this node
/// (Open MPI binds a rank to a core for np <= 2 but to a whole socket above that).
unsigned default_jobs(bool mpi) {
    unsigned n = core_count();
    if (!mpi) return n;
    for (const char* v : {"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS", "SLURM_NTASKS_PER_NODE"})
        if (const char* e = std::getenv(v); e && std::atoi(e) > 0) {
            const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
            n = std::min(n, std::max(1u, hw / static_cast<unsigned>(std::atoi(e))));
            break;
        }
    return n;
}

Options parse_args(int argc, char** argv) {
    Options o;
    auto jobs = [](const std::string& s) {
        std::size_t used = 0;
        long n = 0;
        try {
            n = std::stol(s, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != s.size() || n < 1 || n > 4096)
            throw std::invalid_argument("-j needs a number of parallel cases (1 or more), not '" + s + "'");
        return static_cast<unsigned>(n);
    };
    auto shard = [](const std::string& s, Options& opt) {
        int k = -1, n = 0, used = 0;
        if (std::sscanf(s.c_str(), "%d/%d%n", &k, &n, &used) != 2 || used != static_cast<int>(s.size()) || n < 1 ||
            n > 100000 || k < 0 || k >= n)
            throw std::invalid_argument("--shard needs K/N with 0 <= K < N (e.g. --shard 0/4), not '" + s + "'");
        opt.shard = k;
        opt.shards = n;
    };
    for (int i = 0; i < argc; ++i) {
        const std::string s = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument("option " + s + " needs a value");
            return argv[++i];
        };
        if (s == "-h" || s == "--help")
            o.help = true;
        else if (s == "--check")
            o.check = true;
        else if (s == "--no-deck-plugins")
            o.no_deck_plugins = true;
        else if (s == "--table")
            o.table = true;
        else if (s == "-o" || s == "--output")
            o.out = value();
        else if (s == "-j" || s == "--jobs")
            o.jobs = jobs(value());
        else if (s == "--shard")
            shard(value(), o);
        else if (s.rfind("--shard=", 0) == 0)
            shard(s.substr(8), o);
        else if (s.rfind("--jobs=", 0) == 0)
            o.jobs = jobs(s.substr(7));
        else if (s.rfind("-j", 0) == 0)
            o.jobs = jobs(s.substr(2));
        else if (!s.empty() && s[0] == '-')
            throw std::invalid_argument("unknown option " + s + " for sweep");
        else if (o.study.empty())
            o.study = s;
        else
            throw std::invalid_argument("unexpected argument " + s + " (sweep takes one study file)");
    }
    if (o.help) return o;
    if (o.study.empty()) throw std::invalid_argument("sweep needs a study file");
    if (o.no_deck_plugins && !o.check)
        throw std::invalid_argument("--no-deck-plugins belongs to --check (the cases' runs need the deck's plugins)");
    if (o.table && (o.check || o.shards > 1))
        throw std::invalid_argument("--table writes the whole table: not with --check or --shard");
    if (o.out.empty()) o.out = fs::path("results") / o.study.stem();
    return o;
}

// ------------------------------------------------------------------------------------------
// One case's folder: case.toml, summary.json

enum class State { pending, running, completed, failed, interrupted };

const char* state_name(State s) {
    switch (s) {
        case State::pending: return "pending";
        case State::running: return "running";
        case State::completed: return "completed";
        case State::failed: return "failed";
        case State::interrupted: return "interrupted";
    }
    return "?";
}

struct Job {
    const Case* c = nullptr;
    fs::path dir;
    State state = State::pending;
    std::string failure;  ///< why, when there is no summary.json to say it
    std::string summary;  ///< the text of the case's summary.json once it finished (or was done)
    pid_t pid = -1;
    clock::time_point start;
    Job* reference = nullptr;     ///< the case whose folder this one reads ([reference_case]), or null
    bool check_at_start = false;  ///< its deck reads the reference's results: checked once they exist
};

std::string toml_quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out += c;
    }
    return out + "\"";
}

std::string case_toml(const fs::path& deck, const Case& c) {
    std::string s = "# vfsim sweep: the base deck and the overrides of case " + c.name +
                    ".\n# A rerun of the sweep skips the case when these match and summary.json says \"completed\".\n";
    s += "deck = " + toml_quote(deck.string()) + "\n";
    s += "variant = " + toml_quote(c.variant) + "\n";
    s += "set = [\n";
    for (const std::string& o : c.overrides) s += "  " + toml_quote(o) + ",\n";
    return s + "]\n";
}

// Same base deck and same overrides in the same order (comments and layout do not matter).
bool case_toml_matches(const fs::path& file, const fs::path& deck, const Case& c) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return false;
    try {
        const toml::table t = toml::parse(read_text_input(file, "case file"), file.string());
        if (t["deck"].value<std::string>() != deck.string()) return false;
        const toml::array* set = t["set"].as_array();
        if (!set || set->size() != c.overrides.size()) return false;
        for (std::size_t i = 0; i < set->size(); ++i)
            if (set->get(i)->value<std::string>() != c.overrides[i]) return false;
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

std::string read_summary_text(const fs::path& dir) {
    std::error_code ec;
    if (!fs::is_regular_file(dir / "summary.json", ec)) return "";
    try {
        return read_text_input(dir / "summary.json", "summary");  // bounded
    } catch (const Error&) {
        return "";  // unreadable or absurdly long: no finished run
    }
}

std::optional<Record> parse_summary(const std::string& text) {
    if (text.empty()) return std::nullopt;
    try {
        return parse_flat_json(text);
    } catch (const Error&) {
        return std::nullopt;
    }
}

std::string summary_status(const std::optional<Record>& s) {
    if (!s) return "";
    const Cell* c = find(*s, "status");
    return c && c->kind == Cell::Kind::string ? c->text : "";
}

void remove_stale_summary(const fs::path& dir) {
    std::error_code ec;
    fs::remove(dir / "summary.json", ec);
}

// ------------------------------------------------------------------------------------------
// Checking a case before anything runs: exactly what `vfsim check` does.

/// `pending_reference`: the case reads the results of a case that has not run yet, so its
/// deck is checked without them (run/cell_parameter.hpp) and again when it starts.
std::string check_case(const Study& st, const Case& c, bool pending_reference = false) {
    struct Allow {
        explicit Allow(bool on) : was(allow_pending_earlier_runs()) { allow_pending_earlier_runs() = on; }
        ~Allow() { allow_pending_earlier_runs() = was; }
        bool was;
    } allow(pending_reference);
    try {
        PluginManager pm;  // a fresh one per case: a deck's [plugins] must not leak into the next
        pm.load_default_folders();
        Deck deck = Deck::load(st.deck, c.overrides);
        // VFSIM_NO_DECK_PLUGINS: the deck's own libraries are not loaded (a deck is code);
        // the check covers what does not need them.
        check_deck(pm, deck, !deck_plugins_forbidden_by_environment());
        return "";
    } catch (const std::exception& e) {
        return e.what();
    }
}

// ------------------------------------------------------------------------------------------
// Child processes

/// fork + exec `/proc/self/exe args...` with stdout and stderr into `log` and stdin from
/// /dev/null; returns the pid, or throws vfsim::Error.
pid_t spawn(const std::string& argv0, const std::vector<std::string>& args, const fs::path& log,
            const sigset_t& child_mask) {
    std::vector<std::string> all{argv0};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);

    const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log_fd < 0) throw Error("cannot create '" + log.string() + "': " + std::strerror(errno));
    const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid == 0) {
        // Child: only async-signal-safe calls until exec.
        ::sigprocmask(SIG_SETMASK, &child_mask, nullptr);
        ::prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (::getppid() != parent) ::_exit(128 + SIGTERM);  // the sweep died before prctl
        if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
        ::dup2(log_fd, STDOUT_FILENO);
        ::dup2(log_fd, STDERR_FILENO);
        ::execv("/proc/self/exe", argv.data());
        const char msg[] = "vfsim sweep: cannot execute /proc/self/exe\n";
        [[maybe_unused]] auto n = ::write(STDERR_FILENO, msg, sizeof msg - 1);
        ::_exit(127);
    }
    const int fork_errno = errno;
    ::close(log_fd);
    if (null_fd >= 0) ::close(null_fd);
    if (pid < 0) throw Error(std::string("cannot start a case process: ") + std::strerror(fork_errno));
    return pid;
}

std::string describe_wait_status(int status) {
    if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status)) {
        const char* name = sigabbrev_np(WTERMSIG(status));
        return "killed by signal " + std::to_string(WTERMSIG(status)) + (name ? std::string(" (SIG") + name + ")" : "");
    }
    return "ended with wait status " + std::to_string(status);
}

std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f s", s);
    return buf;
}

// ------------------------------------------------------------------------------------------
// The table

Table build_table(const Study& st, const std::vector<Job>& jobs) {
    Table t;
    t.columns = {"case", "variant"};
    for (const GridKey& g : st.grid) t.columns.push_back(g.key);
    t.columns.push_back("status");
    auto add_column = [&](const std::string& k) {
        for (const std::string& c : t.columns)
            if (c == k) return;
        t.columns.push_back(k);
    };
    bool any_failure_text = false;
    for (const Job& j : jobs) {
        Record r;
        r.emplace_back("case", Cell::string(j.c->name));
        r.emplace_back("variant", Cell::string(j.c->variant));
        for (std::size_t k = 0; k < st.grid.size(); ++k)
            r.emplace_back(st.grid[k].key, st.grid[k].values[j.c->value_index[k]].cell);
        r.emplace_back("status", Cell::string(state_name(j.state)));
        // Only finished cases have a summary of this sweep's overrides.
        if (j.state == State::completed || j.state == State::failed) {
            if (auto s = parse_summary(j.summary)) {
                for (auto& [k, v] : *s) {
                    if (find(r, k)) continue;  // "status" is the sweep's column already
                    add_column(k);
                    r.emplace_back(k, v);
                }
            }
        }
        if (!j.failure.empty() && !find(r, "failure")) {
            r.emplace_back("failure", Cell::string(j.failure));
            any_failure_text = true;
        }
        t.rows.push_back(std::move(r));
    }
    // A failure without a summary.json goes last, after every key that summaries have.
    if (any_failure_text) add_column("failure");
    return t;
}

// `--check`: every case's name and overrides on stdout, the invalid ones on stderr.
int check_only(const Study& st, const fs::path& out) {
    std::size_t invalid = 0;
    for (Case c : st.cases) {
        // A case that reads its reference case's folder: checked as it will run, that folder
        // being the one the sweep gives it (its results are read if they are there already).
        if (c.reference >= 0)
            c.overrides.push_back(
                st.reference_key + "=" +
                toml_quote(fs::absolute(out / "cases" / st.cases[c.reference].name).lexically_normal().string()));
        const std::string why = check_case(st, c, c.reference >= 0);
        std::string line = c.name;
        for (const std::string& o : c.overrides) line += "  " + o;
        std::cout << line << "\n";
        if (!why.empty()) {
            ++invalid;
            std::cerr << "vfsim sweep: case " << c.name << " is invalid: " << why << "\n";
        }
    }
    std::cerr << "vfsim sweep: " << st.file.string() << ": " << st.cases.size() << " cases, "
              << (invalid ? std::to_string(invalid) + " invalid" : std::string("all valid")) << "\n";
    return invalid ? exit_input_error : exit_ok;
}

// ------------------------------------------------------------------------------------------

/// The signals the sweep takes in its wait loop: SIGCHLD, and SIGINT/SIGTERM unless whoever
/// started us ignores them (a background job of a script keeps ignoring them).
sigset_t sweep_signals() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGCHLD);
    for (int s : {SIGINT, SIGTERM}) {
        struct sigaction sa {};
        if (::sigaction(s, nullptr, &sa) == 0 && sa.sa_handler == SIG_IGN) continue;
        sigaddset(&set, s);
    }
    return set;
}

/// Takes the signals of `set` already pending, without waiting; returns the first SIGINT or
/// SIGTERM among them, or 0.
int take_pending_signals(const sigset_t& set) {
    const timespec zero{0, 0};
    siginfo_t info;
    int first = 0;
    for (int s; (s = ::sigtimedwait(&set, &info, &zero)) > 0;)
        if ((s == SIGINT || s == SIGTERM) && !first) first = s;
    return first;
}

class Sweep {
public:
    /// `ranks`: the MPI ranks this sweep is spread over, or null for one process (maybe one
    /// --shard). `child_mask`: the signal mask the cases start with (the one we were given).
    Sweep(const Options& o, Study st, Ranks* ranks, const sigset_t& child_mask)
        : opt_(o), st_(std::move(st)), ranks_(ranks), child_mask_(child_mask) {
        part_ = ranks ? ranks->rank() : o.shard;
        parts_ = ranks ? ranks->size() : o.shards;
    }
    ~Sweep() {
        for (int fd : lock_fds_) ::close(fd);
    }
    Sweep(const Sweep&) = delete;
    Sweep& operator=(const Sweep&) = delete;

    int run() {
        fs::create_directories(opt_.out / "cases");
        deck_abs_ = fs::absolute(st_.deck).lexically_normal();
        jobs_.resize(st_.cases.size());
        for (std::size_t i = 0; i < st_.cases.size(); ++i) {
            jobs_[i].c = &st_.cases[i];
            jobs_[i].dir = opt_.out / "cases" / st_.cases[i].name;
        }
        // [reference_case]: a case reads its reference case's folder, so both run here, in order.
        for (std::size_t i = 0; i < st_.cases.size(); ++i) {
            Case& c = st_.cases[i];
            if (c.reference < 0) continue;
            if (parts_ > 1)
                throw Error(st_.file.string() + ": [reference_case]: case " + c.name + " reads the results of case " +
                            st_.cases[c.reference].name +
                            ", so the study runs in one process (not split by --shard or mpirun); run it without them");
            jobs_[i].reference = &jobs_[c.reference];
            const fs::path ref = fs::absolute(jobs_[c.reference].dir).lexically_normal();
            c.overrides.push_back(st_.reference_key + "=" + toml_quote(ref.string()));
        }
        lock_output();
        if (opt_.table) return table_only();

        // This process's cases (all of them unless ranks or shards split the study): done
        // ones are skipped, every other one is checked before anything runs.
        for (std::size_t i = 0; i < jobs_.size(); ++i) mine_ += is_mine(i);
        std::vector<Job*> to_run;
        for (std::size_t i = 0; i < jobs_.size(); ++i) {
            if (!is_mine(i)) continue;
            Job& j = jobs_[i];
            if (adopt_finished(j, /*failed_too=*/false)) {
                ++skipped_;
                report(j, "skipped (done)");
                continue;
            }
            // A case that reads its reference's results is checked when it starts (they exist then).
            j.check_at_start = j.reference && j.reference->state != State::completed;
            const std::string why = check_case(st_, *j.c, j.check_at_start);
            // A case folder is a run folder (the run refuses a foreign one): never one that
            // holds something else, and marked before case.toml and case.log go in.
            if (!fs::exists(j.dir / "case.toml")) RunFolder::check_usable(j.dir);
            fs::create_directories(j.dir);
            RunFolder::mark(j.dir);
            remove_stale_summary(j.dir);
            write_file_atomic(j.dir / "case.toml", case_toml(deck_abs_, *j.c));
            if (!why.empty()) {
                j.state = State::failed;
                j.failure = "the deck of this case is invalid: " + why;
                write_file_atomic(j.dir / "case.log", "vfsim sweep: case not run: " + j.failure + "\n");
                report(j, "failed: " + j.failure + " (see " + (j.dir / "case.log").string() + ")");
                continue;
            }
            to_run.push_back(&j);
        }
        if (!to_run.empty())
            Line() << prefix() << "vfsim sweep: " << st_.file.string() << ": running " << to_run.size() << " of "
                   << (parts_ > 1 ? std::to_string(mine_) + " (of " + std::to_string(jobs_.size()) + ")"
                                  : std::to_string(jobs_.size()))
                   << " cases, " << std::min<std::size_t>(opt_.jobs, to_run.size()) << " at a time, into "
                   << opt_.out.string();

        const int signal = run_all(to_run);
        if (ranks_) return gather_and_write(signal);
        if (parts_ > 1) return shard_done(signal);
        return write_table(signal);
    }

private:
    // Case i belongs to rank (or shard) i mod parts_: round robin, so neighbouring cases of
    // similar cost spread evenly.
    bool is_mine(std::size_t i) const { return static_cast<int>(i % static_cast<std::size_t>(parts_)) == part_; }

    // "rank 1/4: " or "shard 0/8: " in front of a line when the study is split, else nothing.
    std::string prefix() const {
        if (parts_ == 1) return "";
        return (ranks_ ? "rank " : "shard ") + std::to_string(part_) + "/" + std::to_string(parts_) + ": ";
    }

    // A case whose folder holds a finished run of this sweep's deck and overrides (summary.json
    // "completed", or also "failed") takes that state and summary; returns whether it did.
    bool adopt_finished(Job& j, bool failed_too) {
        std::string text = read_summary_text(j.dir);
        const std::string status = summary_status(parse_summary(text));
        if (!(status == "completed" || (failed_too && status == "failed")) ||
            !case_toml_matches(j.dir / "case.toml", deck_abs_, *j.c))
            return false;
        j.state = status == "completed" ? State::completed : State::failed;
        j.summary = std::move(text);
        return true;
    }

    // How many of the cases are completed and how many failed.
    std::pair<std::size_t, std::size_t> completed_failed() const {
        std::size_t completed = 0, failed = 0;
        for (const Job& j : jobs_) {
            completed += j.state == State::completed;
            failed += j.state == State::failed;
        }
        return {completed, failed};
    }

    void report(const Job& j, const std::string& what) {
        Line() << prefix() << "[" << ++reported_ << "/" << mine_ << "] case " << j.c->name << " " << what;
    }

    // The table of every case, from jobs_; exit status of the whole sweep.
    int write_table(int signal) {
        const Table t = build_table(st_, jobs_);
        write_file_atomic(opt_.out / "study.csv", to_csv(t));
        write_file_atomic(opt_.out / "study.json", to_json(t));

        const auto [completed, failed] = completed_failed();
        const std::string table = (opt_.out / "study.csv").string();
        if (signal) {
            std::cerr << "vfsim sweep: interrupted by SIG" << sigabbrev_np(signal) << ": " << completed << " of "
                      << jobs_.size() << " cases completed, " << failed << " failed, "
                      << jobs_.size() - completed - failed << " not finished; table so far in " << table
                      << "; run the same command again to finish\n";
            return 128 + signal;
        }
        std::cerr << "vfsim sweep: " << jobs_.size() << " cases: " << completed << " completed"
                  << (skipped_ ? " (" + std::to_string(skipped_) + " of them skipped as done)" : std::string()) << ", "
                  << failed << " failed" << (parts_ > 1 ? " on " + std::to_string(parts_) + " ranks" : std::string())
                  << "; table in " << table << "\n";
        return failed ? exit_solver_failure : exit_ok;
    }

    // --table: the cases as their folders say (same deck and overrides, summary.json completed
    // or failed), every other one pending; nothing runs.
    int table_only() {
        std::size_t pending = 0;
        for (Job& j : jobs_) pending += !adopt_finished(j, /*failed_too=*/true);
        const int code = write_table(0);
        if (pending)
            std::cerr << "vfsim sweep: " << pending << " of " << jobs_.size()
                      << " cases are not finished (\"pending\" in the table); run the sweep without --table to "
                         "finish them\n";
        return pending ? exit_solver_failure : code;
    }

    // MPI: every rank sends what became of its cases to rank 0, which writes the one table;
    // every rank returns rank 0's exit status.
    //   payload: "<signal> <skipped>\n" then per case "<index> <state> <len failure> <len summary>\n"
    //   followed by the two texts.
    int gather_and_write(int signal) {
        std::string mine = std::to_string(signal) + " " + std::to_string(skipped_) + "\n";
        for (std::size_t i = 0; i < jobs_.size(); ++i) {
            if (!is_mine(i)) continue;
            const Job& j = jobs_[i];
            mine += std::to_string(i) + " " + std::to_string(static_cast<int>(j.state)) + " " +
                    std::to_string(j.failure.size()) + " " + std::to_string(j.summary.size()) + "\n" + j.failure +
                    j.summary;
        }
        ranks_->wait_for_all();  // rank 0 may be done long before the others: wait without spinning
        const std::vector<std::string> all = ranks_->gather(mine);
        int code = 0;
        if (ranks_->rank() == 0) {
            int first_signal = 0;
            skipped_ = 0;
            for (const std::string& text : all) {
                std::istringstream in(text);
                int sig = 0;
                std::size_t skipped = 0;
                in >> sig >> skipped;
                if (!first_signal) first_signal = sig;
                skipped_ += skipped;
                std::size_t index = 0, flen = 0, slen = 0;
                int state = 0;
                while (in >> index >> state >> flen >> slen) {
                    in.get();  // the newline
                    if (index >= jobs_.size()) throw Error("MPI: a rank sent an unknown case index");
                    Job& j = jobs_[index];
                    if (state < 0 || state > static_cast<int>(State::interrupted))
                        throw Error("MPI: a rank sent an unknown case state");
                    j.state = static_cast<State>(state);
                    j.failure.assign(flen, '\0');
                    in.read(j.failure.data(), static_cast<std::streamsize>(flen));
                    j.summary.assign(slen, '\0');
                    in.read(j.summary.data(), static_cast<std::streamsize>(slen));
                    if (!in) throw Error("MPI: a rank's report of its cases is truncated");
                }
            }
            code = write_table(first_signal);
        }
        code = ranks_->broadcast(code);
        // A signal that came during the collectives is taken here, then the mask goes back.
        take_pending_signals(sweep_signals());
        ::sigprocmask(SIG_SETMASK, &child_mask_, nullptr);
        return code;
    }

    // --shard K/N: this process's cases only; the table is for a last sweep without --shard.
    int shard_done(int signal) {
        const auto [completed, failed] = completed_failed();
        Line() << prefix() << "vfsim sweep: " << completed << " of this shard's " << mine_ << " cases completed, "
               << failed << " failed" << (signal ? std::string(", interrupted by SIG") + sigabbrev_np(signal) : "")
               << "; once every shard has finished, `vfsim sweep " << st_.file.string() << " -o " << opt_.out.string()
               << " --table` writes study.csv (or the same without --table, which also runs "
               << "what is unfinished)";
        if (signal) return 128 + signal;
        return failed ? exit_solver_failure : exit_ok;
    }

    // One sweep per output folder at a time, or several that split it (ranks, shards) but
    // never the same part twice: two would run the same cases into the same files.
    void lock_output() {
        auto lock = [&](const fs::path& file, int how, const std::string& busy) {
            const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
            if (fd < 0) throw Error("cannot create '" + file.string() + "': " + std::strerror(errno));
            lock_fds_.push_back(fd);
            if (::flock(fd, how | LOCK_NB) == 0) return;
            if (errno == EWOULDBLOCK) throw OutputBusy(busy + " (it holds " + file.string() + ")");
            throw Error("cannot lock '" + file.string() + "': " + std::strerror(errno) +
                        " (the sweep needs flock(2) on its output folder; on a cluster file system, mount it "
                        "with flock support or use a folder on one that has it)");
        };
        const std::string other = "another vfsim sweep is writing into '" + opt_.out.string() + "'";
        if (parts_ == 1) {
            lock(opt_.out / ".sweep.lock", LOCK_EX, other + "; wait for it or choose another -o");
            return;
        }
        lock(opt_.out / ".sweep.lock", LOCK_SH, other + " with all of its cases; wait for it or choose another -o");
        const std::string part = std::to_string(part_) + "-of-" + std::to_string(parts_);
        lock(opt_.out / (".sweep." + part + ".lock"), LOCK_EX,
             other + " as part " + part + " already; wait for it or choose another -o");
        // Parts of different splits (--shard 0/2 beside 0/4) share cases: lock each case too.
        for (std::size_t i = 0; i < jobs_.size(); ++i)
            if (is_mine(i)) {
                if (!fs::exists(jobs_[i].dir / "case.toml")) RunFolder::check_usable(jobs_[i].dir);
                fs::create_directories(jobs_[i].dir);
                RunFolder::mark(jobs_[i].dir);
                lock(jobs_[i].dir / ".case.lock", LOCK_EX,
                     "another vfsim sweep (a part of another split of the study) is running case " + jobs_[i].c->name +
                         " in '" + opt_.out.string() + "'");
            }
    }

    void start(Job& j) {
        if (j.check_at_start) {
            if (const std::string why = check_case(st_, *j.c); !why.empty()) {
                j.state = State::failed;
                j.failure = "the deck of this case is invalid: " + why;
                write_file_atomic(j.dir / "case.log", "vfsim sweep: case not run: " + j.failure + "\n");
                report(j, "failed: " + j.failure + " (see " + (j.dir / "case.log").string() + ")");
                return;
            }
        }
        std::vector<std::string> args = {st_.command, deck_abs_.string(), "-o", fs::absolute(j.dir).string()};
        for (const std::string& o : j.c->overrides) args.insert(args.end(), {"--set", o});
        args.push_back("--quiet");
        j.start = clock::now();
        try {
            j.pid = spawn(self_path_, args, j.dir / "case.log", child_mask_);
            j.state = State::running;
            running_.emplace(j.pid, &j);
        } catch (const Error& e) {
            j.state = State::failed;
            j.failure = e.what();
            report(j, "failed: " + j.failure);
        }
    }

    void finished(Job& j, int status, int signal) {
        const double secs = std::chrono::duration<double>(clock::now() - j.start).count();
        const bool clean_exit = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        const fs::path log = j.dir / "case.log";
        // summary.json is the last file a run writes: a case stopped by our signal after
        // writing "completed" is complete (and the next sweep would skip it anyway).
        j.summary = read_summary_text(j.dir);
        const bool summary_completed = summary_status(parse_summary(j.summary)) == "completed";
        if (summary_completed && (clean_exit || signal)) {
            j.state = State::completed;
            report(j, "completed in " + seconds_text(secs));
        } else if (signal) {
            // Stopped by us (or together with us): it runs again next time.
            j.state = State::interrupted;
            Line() << prefix() << "case " << j.c->name << " interrupted after " << seconds_text(secs);
        } else {
            j.state = State::failed;
            const auto s = parse_summary(j.summary);
            if (!s || !find(*s, "failure"))
                j.failure = "vfsim run " + describe_wait_status(status) + " (see " + log.string() + ")";
            report(j, "failed after " + seconds_text(secs) + ", " + describe_wait_status(status) + " (see " +
                          log.string() + ")");
        }
    }

    // Starts and reaps the children; returns the signal that stopped the sweep, or 0.
    int run_all(const std::vector<Job*>& to_run) {
        if (to_run.empty()) return 0;
        std::error_code ec;
        self_path_ = fs::read_symlink("/proc/self/exe", ec).string();
        if (ec) self_path_ = "vfsim";

        const sigset_t wait_set = sweep_signals();
        ::signal(SIGCHLD, SIG_DFL);  // an inherited SIG_IGN would reap the children for us
        ::sigprocmask(SIG_BLOCK, &wait_set, nullptr);

        int stop_signal = 0, signals = 0;
        std::vector<Job*> waiting = to_run;  // in case order; a case starts once its reference completed
        for (;;) {
            for (auto it = waiting.begin(); !stop_signal && running_.size() < opt_.jobs && it != waiting.end();) {
                Job& j = **it;
                const State ref = j.reference ? j.reference->state : State::completed;
                if (ref == State::completed) {
                    it = waiting.erase(it);
                    start(j);
                } else if (ref == State::failed) {
                    it = waiting.erase(it);
                    j.state = State::failed;
                    j.failure = "its reference case " + j.reference->c->name + " failed (see " +
                                (j.reference->dir / "case.log").string() + ")";
                    write_file_atomic(j.dir / "case.log", "vfsim sweep: case not run: " + j.failure + "\n");
                    report(j, "failed: " + j.failure);
                } else {
                    ++it;  // its reference is pending or running
                }
            }
            if (running_.empty()) break;
            bool reaped = false;
            for (;;) {
                int status = 0;
                const pid_t p = ::waitpid(-1, &status, WNOHANG);
                if (p <= 0) break;
                auto it = running_.find(p);
                if (it == running_.end()) continue;
                Job& j = *it->second;
                running_.erase(it);
                finished(j, status, stop_signal);
                reaped = true;
            }
            if (reaped) continue;
            siginfo_t info;
            const timespec timeout{0, 250'000'000};  // also a safety net: reap at least 4 times a second
            const int s = ::sigtimedwait(&wait_set, &info, &timeout);
            if (s == SIGINT || s == SIGTERM) {
                stop_signal = stop_signal ? stop_signal : s;
                // The first signal asks the cases to stop; a second one insists.
                const int forward = ++signals == 1 ? s : SIGKILL;
                if (signals == 1)
                    Line() << prefix() << "vfsim sweep: SIG" << sigabbrev_np(s) << " received: stopping "
                           << running_.size() << " running case(s) and writing the table";
                for (const auto& [pid, j] : running_) ::kill(pid, forward);
            }
        }

        // Take what arrived after the last wait, so unblocking cannot kill us mid-write.
        if (const int late = take_pending_signals(wait_set); !stop_signal) stop_signal = late;
        // Under MPI the signals stay blocked through the collectives that follow: a rank that
        // is done must not die of a SIGTERM while the others still report to rank 0.
        if (!ranks_) ::sigprocmask(SIG_SETMASK, &child_mask_, nullptr);
        return stop_signal;
    }

    Options opt_;
    Study st_;
    Ranks* ranks_ = nullptr;
    sigset_t child_mask_;
    int part_ = 0, parts_ = 1;  ///< this process runs the cases i with i % parts_ == part_
    fs::path deck_abs_;
    std::string self_path_;
    std::vector<Job> jobs_;
    std::map<pid_t, Job*> running_;
    std::size_t mine_ = 0, skipped_ = 0, reported_ = 0;
    std::vector<int> lock_fds_;
};

}  // namespace

int sweep_command(int argc, char** argv) {
    Options opt;
    try {
        opt = parse_args(argc, argv);
    } catch (const std::invalid_argument& e) {
        std::cerr << "vfsim: " << e.what() << "\n\n" << usage;
        return exit_usage;
    }
    if (opt.help) {
        std::cout << usage;
        return exit_ok;
    }
    // The mask the cases start with; the wait loop's signals are blocked from here on when MPI
    // is coming, because its threads (started by MPI_Init) inherit the mask they see.
    sigset_t child_mask;
    ::sigprocmask(SIG_SETMASK, nullptr, &child_mask);
    std::unique_ptr<Ranks> ranks;
    try {
        const bool mpi = launched_by_mpi() && !opt.check && !opt.table;
        if (mpi) {
            if (opt.shards > 1) throw Error("--shard and mpirun split the study two ways; use one of them");
            const sigset_t set = sweep_signals();
            ::sigprocmask(SIG_BLOCK, &set, nullptr);
            ranks = mpi_ranks();
        }
        if (opt.jobs == 0) opt.jobs = default_jobs(mpi);
        Study st = load_study(opt.study);
        // The checks of the cases (check_case) read the same switch as every other command.
        if (opt.no_deck_plugins) ::setenv("VFSIM_NO_DECK_PLUGINS", "1", 1);
        if (opt.check) return check_only(st, opt.out);
        return Sweep(opt, std::move(st), ranks.get(), child_mask).run();
    } catch (const std::exception& e) {
        std::cerr << "vfsim: error: " << printable(e.what(), true) << "\n";
        // The output side has the run's exit statuses: 7 busy, 6 cannot write.
        const int code = dynamic_cast<const OutputBusy*>(&e)    ? exit_output_busy
                         : dynamic_cast<const OutputError*>(&e) ? exit_output_error
                                                                : exit_input_error;
        // The other ranks would wait for this one in a collective for ever.
        if (ranks && ranks->size() > 1) ranks->abort(code);
        return code;
    }
}

}  // namespace vfsim::sweep
