// `vfsim conform`: loads a plugin library, instantiates each type it registers from its
// declared defaults and example values, runs the checks of the type's kind (checks.hpp) and
// prints one table per type. Exit status 0 when every check passes, 5 when one fails.
#include "conform/conform.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <toml++/toml.h>

#include <vfsim/error.hpp>

#include "conform/checks.hpp"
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

std::string value_text(const ParamValue& v) {
    std::ostringstream s;
    std::visit(
        [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, std::string>)
                s << '"' << x << '"';
            else if constexpr (std::is_same_v<T, bool>)
                s << (x ? "true" : "false");
            else if constexpr (std::is_same_v<T, std::vector<double>>) {
                s << '[';
                for (std::size_t i = 0; i < x.size(); ++i) s << (i ? ", " : "") << x[i];
                s << ']';
            } else
                s << x;
        },
        v);
    return s.str();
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
    try {
        switch (e.kind) {
            case Kind::material: check_material(e, v, r); break;
            case Kind::viscosity: check_viscosity(e, v, r); break;
            case Kind::surface_law: check_surface_law(e, v, r); break;
            case Kind::coupling: check_coupling(e, v, r); break;
            case Kind::contact: check_contact(e, v, r); break;
            default:
                // ---- POSTPROCESSOR CHECKS GO HERE --------------------------------------------
                // (and those of any later kind). Postprocessors have no generic suite yet; the
                // anchors (§3.5) suggest: declared columns match the CSV header, no mutation of
                // solver state, identical output on rerun.
                r.checks.push_back(not_applicable("kind '" + std::string(to_string(e.kind)) + "'",
                                                  "no conformance checks for this kind yet"));
                break;
        }
    } catch (const std::exception& err) {
        r.checks.push_back(row("suite completed", "no exception", std::string("threw: ") + err.what(), false));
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

const char* conform_usage = R"(usage: vfsim conform LIB.so [--type NAME]

Loads the plugin library LIB.so (after the default plugin folders, like a run), instantiates
every type it registers (or only NAME) from its defaults and example values, runs the
conformance checks of the type's kind and prints a table per type: check, tolerance,
measured value, pass/FAIL/n/a. Exit status: 0 all checks passed, 5 a check failed,
1 the library or a type could not be loaded, 2 usage error.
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

        std::cout << "vfsim conform: " << header << "\n\n";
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
