// `vfsim conform`: loads a plugin library, instantiates each type it registers from its
// declared defaults and example values, runs the checks of the type's kind (checks.hpp) and
// prints one table per type. Exit status 0 when every check passes, 5 when one fails.
#include "conform/conform.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <toml++/toml.h>

#include <vfsim/error.hpp>

#include "conform/checks.hpp"
#include "conform/spread.hpp"
#include "input/deck.hpp"
#include "plugins/loader.hpp"

namespace vfsim::conform {

namespace fs = std::filesystem;

int TypeReport::failures() const {
    return static_cast<int>(
        std::count_if(checks.begin(), checks.end(), [](const CheckResult& c) { return c.outcome == Outcome::fail; }));
}

namespace {

void insert_param(toml::table& t, const std::string& name, const ParamValue& v) {
    std::visit(
        [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, std::vector<double>>) {
                toml::array a;
                for (double d : x) a.push_back(d);
                t.insert_or_assign(name, std::move(a));
            } else {
                t.insert_or_assign(name, x);
            }
        },
        v);
}

/// Every parameter carries a doc line and numeric ones a unit (design.md §5).
CheckResult documented(const TypeEntry& e) {
    int ok = 0, n = 0;
    std::string missing;
    for (const ParamSpec& s : e.params.specs()) {
        ++n;
        const bool numeric =
            s.type == ParamType::real || s.type == ParamType::integer || s.type == ParamType::real_list;
        if (!s.doc.empty() && (!numeric || !s.unit.empty()))
            ++ok;
        else
            missing += (missing.empty() ? "" : ", ") + s.name;
    }
    const bool pass = ok == n && !e.summary.empty();
    return row("declarations documented (summary, doc, unit)", "all",
               pass ? std::to_string(ok) + "/" + std::to_string(n)
                    : (e.summary.empty() ? std::string("no summary ") : std::string()) + "missing: " + missing,
               pass);
}

}  // namespace

ParamValues instantiation_values(const TypeEntry& e) {
    toml::table t;
    for (const auto& [name, value] : e.example) insert_param(t, name, value);
    Deck rules;  // the deck's validation rules, without a file
    try {
        return rules.validate(t, e.params, std::string(to_string(e.kind)) + " '" + e.name + "' example");
    } catch (const Error& err) {
        std::string what = err.what();
        if (what.rfind(": ", 0) == 0) what.erase(0, 2);  // no file name to point at
        throw Error(what);
    }
}

namespace {

/// The checks of the entry's kind at the values v, appended to r (an exception of the plugin
/// becomes a failed row).
void check_kind(const TypeEntry& e, const ParamValues& v, TypeReport& r) {
    try {
        switch (e.kind) {
            case Kind::material: check_material(e, v, r); break;
            case Kind::viscosity: check_viscosity(e, v, r); break;
            case Kind::surface_law: check_surface_law(e, v, r); break;
            case Kind::coupling: check_coupling(e, v, r); break;
            case Kind::contact: check_contact(e, v, r); break;
            case Kind::postprocessor: check_postprocessor(e, v, r); break;
            case Kind::body_law: check_body_law(e, v, r); break;
            default:
                r.checks.push_back(not_applicable("kind '" + std::string(to_string(e.kind)) + "'",
                                                  "no conformance checks for this kind yet"));
                break;
        }
    } catch (const std::exception& err) {
        r.checks.push_back(row("suite completed", "no exception", std::string("threw: ") + err.what(), false));
    }
}

/// One row per check of the kind over the parameter sets of the spread: it fails when the check
/// fails for any set, and then names the first such set (its values) and what was measured.
struct SpreadRow {
    std::string name, tolerance, first_failure;
    int failed = 0, passed = 0;
};

void check_spread(const TypeEntry& e, const ParamValues& base, TypeReport& r) {
    const std::string tag = " [parameter spread]";
    if (!has_spread(e)) {
        r.checks.push_back(not_applicable("parameter spread", "no parameter with a range or a real value to draw"));
        return;
    }
    auto g = sample_generator();
    g.discard(10000);
    const std::vector<ParameterSet> sets = parameter_spread(e, base, spread_sets, g);
    std::vector<SpreadRow> rows;
    int accepted = 0;
    std::string refused;
    for (std::size_t k = 0; k < sets.size(); ++k) {
        const std::string id = "set " + std::to_string(k + 1);
        try {
            (void)e.make(sets[k].values);
        } catch (const std::exception& err) {
            r.notes.push_back(id + ": " + sets[k].text + " (refused by the law: " + err.what() + ")");
            refused += (refused.empty() ? "" : "; ") + id;
            continue;
        }
        ++accepted;
        TypeReport sub;
        sub.entry = &e;
        check_kind(e, sets[k].values, sub);
        // A coupling may refuse a parameter set only once it knows the run (e.g. a duct whose
        // section count must follow from the Δt): noted, and its checks are not counted.
        const auto at_setup = std::find_if(sub.checks.begin(), sub.checks.end(), [](const CheckResult& c) {
            return c.name == "state: set up on a channel surface" && c.outcome == Outcome::fail;
        });
        if (at_setup != sub.checks.end()) {
            r.notes.push_back(id + ": " + sets[k].text + " (refused by the law at setup: " + at_setup->measured + ")");
            continue;
        }
        r.notes.push_back(id + ": " + sets[k].text);
        for (const CheckResult& c : sub.checks) {
            if (c.outcome == Outcome::not_applicable) continue;
            auto it = std::find_if(rows.begin(), rows.end(), [&](const SpreadRow& x) { return x.name == c.name; });
            if (it == rows.end()) it = rows.insert(rows.end(), SpreadRow{c.name, c.tolerance, {}, 0, 0});
            if (c.outcome == Outcome::fail) {
                if (!it->failed++) it->first_failure = id + " (" + sets[k].text + "): " + c.measured;
            } else {
                ++it->passed;
            }
        }
    }
    const int n = static_cast<int>(sets.size());
    r.checks.push_back(row("parameter spread: sets accepted by the law", "at least half of " + std::to_string(n),
                           std::to_string(accepted) + " of " + std::to_string(n) +
                               (refused.empty() ? std::string() : " (refused: " + refused + ")"),
                           2 * accepted >= n));
    for (const SpreadRow& x : rows) {
        const int runs = x.failed + x.passed;
        r.checks.push_back(row(x.name + tag, x.tolerance,
                               x.failed ? x.first_failure + "; fails in " + std::to_string(x.failed) + " of " +
                                              std::to_string(runs) + " sets"
                                        : "passes in all " + std::to_string(runs) + " sets",
                               x.failed == 0));
    }
}

}  // namespace

TypeReport check_type(const TypeEntry& e) {
    TypeReport r;
    r.entry = &e;
    r.checks.push_back(documented(e));
    ParamValues v;
    try {
        v = instantiation_values(e);
    } catch (const Error& err) {
        r.checks.push_back(row("example parameters valid (deck rules)", "complete and valid", err.what(), false));
        return r;
    }
    r.checks.push_back(row("example parameters valid (deck rules)", "complete and valid",
                           e.example.empty() ? "ok (defaults only)" : "ok", true));
    for (const ParamSpec& s : e.params.specs())
        if (v.has(s.name))
            r.parameters += (r.parameters.empty() ? "" : ", ") + s.name + " = " + value_text(v.all().at(s.name));
    check_kind(e, v, r);
    // The same checks over parameter sets drawn from the declared ranges (spread.hpp); the
    // states of the example run are kept for the sets, the notes list only the sets.
    std::vector<std::string> example_notes;
    example_notes.swap(r.notes);
    check_spread(e, v, r);
    std::vector<std::string> set_notes;
    set_notes.swap(r.notes);
    r.notes = example_notes;
    char seed[96];
    std::snprintf(seed, sizeof seed, "parameter spread: seed %llu (--seed), %d sets drawn from the declared ranges:",
                  static_cast<unsigned long long>(suite_seed()), spread_sets);
    if (has_spread(e)) {
        r.notes.push_back(seed);
        for (const std::string& s : set_notes) r.notes.push_back("  " + s);
    }
    return r;
}

std::string format_report(const TypeReport& r) {
    std::size_t w0 = 5, w1 = 9, w2 = 8;
    for (const CheckResult& c : r.checks) {
        w0 = std::max(w0, c.name.size());
        w1 = std::max(w1, c.tolerance.size());
        w2 = std::max(w2, c.measured.size());
    }
    auto pad = [](const std::string& s, std::size_t w) {
        return s + std::string(w > s.size() ? w - s.size() : 0, ' ');
    };
    std::ostringstream o;
    o << to_string(r.entry->kind) << " '" << r.entry->name << "'\n";
    if (!r.parameters.empty()) o << "  parameters: " << r.parameters << "\n";
    if (!r.scale.empty()) o << "  scale: " << r.scale << "\n";
    for (const std::string& n : r.notes) o << "  " << n << "\n";
    o << "  " << pad("check", w0) << "  " << pad("tolerance", w1) << "  " << pad("measured", w2) << "  result\n";
    o << "  " << std::string(w0 + w1 + w2 + 12, '-') << "\n";
    int pass = 0, na = 0;
    for (const CheckResult& c : r.checks) {
        const char* res = c.outcome == Outcome::pass ? "pass" : c.outcome == Outcome::fail ? "FAIL" : "n/a";
        pass += c.outcome == Outcome::pass;
        na += c.outcome == Outcome::not_applicable;
        o << "  " << pad(c.name, w0) << "  " << pad(c.tolerance, w1) << "  " << pad(c.measured, w2) << "  " << res
          << "\n";
    }
    o << "  " << pass << " passed, " << r.failures() << " failed, " << na << " not applicable\n";
    return o.str();
}

namespace {

const char* conform_usage = R"(usage: vfsim conform LIB.so [--type NAME] [--seed N]

Loads the plugin library LIB.so (after the default plugin folders, like a run), instantiates
every type it registers (or only NAME) from its defaults and example values, runs the
conformance checks of the type's kind, then runs them again for 6 parameter sets drawn from
the declared ranges ("[parameter spread]" rows), and prints a table per type: check,
tolerance, measured value, pass/FAIL/n/a, with the states and parameter sets used.
Parameter sets (x0 = example value, else default): a real with a finite range [lo, hi] is
drawn uniformly from its middle 90 %; any other real from x0/2 .. 2 x0 (log-uniform), or
from [-1, 1] when x0 = 0, inside its declared range; a string with choices takes any of them;
other parameters keep x0. A set the law refuses is listed; at least half must be accepted.
--seed N  seed of every sample (states, directions, parameter sets; default 24301), printed
          in the report: the same seed repeats the same report.
Exit status: 0 all checks passed, 5 a check failed, 1 the library or a type could not be
loaded, 2 usage error.
)";

}  // namespace

int conform_command(int argc, char** argv) {
    std::string lib, only;
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-h" || a == "--help") {
            std::cout << conform_usage;
            return 0;
        }
        if (a == "--type" && i + 1 < argc) {
            only = argv[++i];
        } else if (a.rfind("--type=", 0) == 0) {
            only = a.substr(7);
        } else if (a == "--seed" || a.rfind("--seed=", 0) == 0) {
            const std::string text = a == "--seed" ? (i + 1 < argc ? argv[++i] : "") : a.substr(7);
            char* end = nullptr;
            const unsigned long long seed = std::strtoull(text.c_str(), &end, 0);
            if (text.empty() || !end || *end != '\0' || text[0] == '-') {
                std::cerr << "vfsim conform: --seed needs a non-negative integer, got '" << text << "'\n\n"
                          << conform_usage;
                return 2;
            }
            set_suite_seed(seed);
        } else if (!a.empty() && a[0] == '-') {
            std::cerr << "vfsim conform: unknown option " << a << "\n\n" << conform_usage;
            return 2;
        } else if (lib.empty()) {
            lib = a;
        } else {
            std::cerr << "vfsim conform: unexpected argument " << a << "\n\n" << conform_usage;
            return 2;
        }
    }
    if (lib.empty()) {
        std::cerr << "vfsim conform: missing the plugin library\n\n" << conform_usage;
        return 2;
    }
    try {
        PluginManager pm;
        pm.load_default_folders();
        // A library of the default folder is already loaded under its canonical path (then
        // load_library does nothing); any other copy that registers the same types is refused
        // as a duplicate, exactly as in a run.
        pm.load_library(lib);
        std::error_code ec;
        const std::string canon = fs::canonical(lib, ec).string();
        std::string header = canon;
        for (const LoadedPlugin& p : pm.loaded())
            if (p.path == canon) header += " (" + p.name + " " + p.version + ")";
        std::vector<const TypeEntry*> types;
        std::string names;
        for (const TypeEntry* e : pm.registry().entries())
            if (e->library == canon) {
                names += (names.empty() ? "" : ", ") + e->name;
                if (only.empty() || e->name == only) types.push_back(e);
            }
        if (names.empty()) throw Error("plugin library '" + canon + "' registers no types");
        if (types.empty())
            throw Error("plugin library '" + canon + "' registers no type '" + only + "'; it registers: " + names);

        std::cout << "vfsim conform: " << header << "\n";
        std::cout << "vfsim conform: seed " << suite_seed() << " (repeat with --seed " << suite_seed() << ")\n\n";
        int failed = 0;
        for (const TypeEntry* e : types) {
            const TypeReport r = check_type(*e);
            std::cout << format_report(r) << "\n";
            failed += r.failures() > 0;
        }
        if (failed) {
            std::cout << "vfsim conform: " << failed << " of " << types.size() << " type(s) FAILED\n";
            return exit_conformance_failure;
        }
        std::cout << "vfsim conform: all " << types.size() << " type(s) passed\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "vfsim conform: error: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace vfsim::conform
