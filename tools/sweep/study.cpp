// Reading a study file and expanding its cases (the format is described in study.hpp).
#include "sweep/study.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include <toml++/toml.h>

#include <vfsim/error.hpp>

#include "input/suggest.hpp"
#include "io/text_input.hpp"

namespace vfsim::sweep {

namespace fs = std::filesystem;

namespace {

// Longest case name kept whole; longer ones are cut and get a hash so they stay unique and
// below NAME_MAX (255 bytes) with room for temporary-file suffixes.
constexpr std::size_t max_name_bytes = 200;

std::string position(const toml::source_region& r, const std::string& file) {
    if (!r.begin) return file;
    return file + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::string toml_string(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (u < 0x20 || u == 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", u);
            out += buf;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

// Shortest text that reads back to the same double, always recognisable as a float.
std::string real_text(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    std::string s(buf, r.ptr);
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

// Any TOML value (arrays, inline tables, dates) as TOML text, for the rare non-scalar grid value.
std::string toml_text(const toml::node& n) {
    if (const auto* s = n.as_string()) return toml_string(s->get());
    if (const auto* i = n.as_integer()) return std::to_string(i->get());
    if (const auto* d = n.as_floating_point()) return real_text(d->get());
    if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
    if (const auto* a = n.as_array()) {
        std::string s = "[";
        for (std::size_t k = 0; k < a->size(); ++k) s += (k ? ", " : "") + toml_text(*a->get(k));
        return s + "]";
    }
    if (const auto* t = n.as_table()) {
        std::string s = "{";
        bool first = true;
        for (auto&& [k, v] : *t) {
            s += (first ? " " : ", ") + std::string(k.str()) + " = " + toml_text(v);
            first = false;
        }
        return s + (first ? "}" : " }");
    }
    std::ostringstream os;
    n.visit([&](const auto& x) { os << x; });
    return os.str();
}

GridValue grid_value(const toml::node& n) {
    GridValue g;
    g.toml = toml_text(n);
    g.name = g.toml;
    if (const auto* s = n.as_string()) {
        // A path reads best as its file name ("m5_ga3_cl1.00.msh").
        const std::string& v = s->get();
        g.name = v.substr(v.find_last_of('/') == std::string::npos ? 0 : v.find_last_of('/') + 1);
        if (g.name.empty()) g.name = v;
        g.cell = Cell::string(v);
    } else if (n.is_integer()) {
        g.cell = Cell::number(g.toml);
    } else if (const auto* d = n.as_floating_point()) {
        // JSON has no inf/nan: keep those as strings.
        g.cell = std::isfinite(d->get()) ? Cell::number(g.toml) : Cell::string(g.toml);
    } else if (n.is_boolean()) {
        g.cell = {Cell::Kind::boolean, g.toml};
    } else {
        g.cell = Cell::string(g.toml);
    }
    return g;
}

std::string sanitize(const std::string& s) {
    std::string out;
    for (char c : s) {
        const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                          std::strchr("._+=-", c) != nullptr;
        out += keep && c != '\0' ? c : '_';
    }
    return out;
}

std::string fnv1a_hex(const std::string& s) {
    std::uint64_t h = 14695981039346656037ull;
    for (char c : s) {
        h ^= static_cast<unsigned char>(c);
        h *= 1099511628211ull;
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

bool valid_variant_name(const std::string& s) {
    if (s.empty() || s.size() > 64) return false;
    if (!(std::isalnum(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    return sanitize(s) == s && s.find('=') == std::string::npos;
}

// The grid's leaves as (dotted key, array) in the order they are written in the file.
struct Leaf {
    std::string key;
    const toml::node* node;
};

void flatten(const toml::table& t, const std::string& prefix, std::vector<Leaf>& out) {
    for (auto&& [k, v] : t) {
        const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
        if (const auto* sub = v.as_table())
            flatten(*sub, key, out);
        else
            out.push_back({key, &v});
    }
}

bool before(const toml::source_region& a, const toml::source_region& b) {
    if (a.begin.line != b.begin.line) return a.begin.line < b.begin.line;
    return a.begin.column < b.begin.column;
}

class Reader {
public:
    explicit Reader(const fs::path& file) : file_(file.string()) {}

    [[noreturn]] void fail(const toml::node& n, const std::string& why) const {
        throw Error(position(n.source(), file_) + ": " + why);
    }

    void known_keys(const toml::table& t, const std::vector<std::string>& valid, const std::string& context) const {
        for (auto&& [k, v] : t) {
            const std::string key(k.str());
            if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
            throw Error(position(k.source(), file_) + ": unknown key '" + key + "' in " + context +
                        did_you_mean(key, valid) + "; valid keys: " + join_names(valid));
        }
    }

    // `set = ["key=value", ...]`, each with a key before its '='.
    std::vector<std::string> overrides(const toml::table& t, const std::string& context) const {
        std::vector<std::string> out;
        const toml::node* n = t.get("set");
        if (!n) return out;
        const auto* arr = n->as_array();
        if (!arr) fail(*n, "'set' in " + context + " must be an array of strings \"key=value\"");
        for (const toml::node& e : *arr) {
            const auto s = e.value<std::string>();
            if (!s) fail(e, "'set' in " + context + " must be an array of strings \"key=value\"");
            if (override_key(*s).empty())
                fail(e,
                     "malformed override '" + *s + "' in " + context + ": expected key=value, e.g. \"time.t_end=0.5\"");
            out.push_back(*s);
        }
        return out;
    }

    const std::string& file() const { return file_; }

private:
    std::string file_;
};

// [reference_case]: each case's reference (Case::reference), see study.hpp.
void read_reference_case(const Reader& rd, const toml::table& root, Study& st) {
    const toml::node* n = root.get("reference_case");
    if (!n) return;
    const auto* t = n->as_table();
    if (!t) rd.fail(*n, "'reference_case' must be a table: [reference_case] with key = \"...\" and grid = { ... }");
    rd.known_keys(*t, {"key", "grid"}, "[reference_case]");
    const toml::node* key = t->get("key");
    const auto key_text = key ? key->value<std::string>() : std::nullopt;
    if (!key_text || key_text->empty() || override_key(*key_text + "=0") != *key_text)
        rd.fail(key ? *key : *n,
                "[reference_case] needs key = \"<--set key>\", the deck key that gets the reference case's "
                "folder, e.g. \"region.0.cell_parameter_run\"");
    for (const GridKey& g : st.grid)
        if (g.key == *key_text) rd.fail(*key, "[reference_case] key '" + *key_text + "' is a grid key");
    const toml::node* grid = t->get("grid");
    const auto* gt = grid ? grid->as_table() : nullptr;
    if (!gt || gt->empty())
        rd.fail(grid ? *grid : *n,
                "[reference_case] needs grid = { \"<grid key>\" = <value> }: the values that make a case's "
                "reference case, e.g. { \"params.v\" = 1.0 }");
    std::vector<Leaf> leaves;
    flatten(*gt, "", leaves);
    std::vector<std::pair<std::size_t, std::size_t>> fixed;  // (grid key, value index)
    for (const Leaf& l : leaves) {
        std::size_t k = 0;
        while (k < st.grid.size() && st.grid[k].key != l.key) ++k;
        if (k == st.grid.size()) {
            std::vector<std::string> keys;
            for (const GridKey& g : st.grid) keys.push_back(g.key);
            rd.fail(*l.node,
                    "[reference_case] grid key '" + l.key + "' is not a key of [grid]" + did_you_mean(l.key, keys));
        }
        const std::string text = grid_value(*l.node).toml;
        std::size_t i = 0;
        while (i < st.grid[k].values.size() && st.grid[k].values[i].toml != text) ++i;
        if (i == st.grid[k].values.size())
            rd.fail(*l.node, "[reference_case] " + l.key + " = " + text + " is not one of the grid's values of '" +
                                 l.key + "': no case would be the reference");
        fixed.emplace_back(k, i);
    }
    st.reference_key = *key_text;
    for (Case& c : st.cases) {
        std::vector<std::size_t> want = c.value_index;
        for (const auto& [k, i] : fixed) want[k] = i;
        if (want == c.value_index) continue;  // its own reference
        for (std::size_t r = 0; r < st.cases.size(); ++r)
            if (st.cases[r].variant == c.variant && st.cases[r].value_index == want) c.reference = static_cast<int>(r);
    }
}

}  // namespace

std::string override_key(const std::string& text) {
    const auto eq = text.find('=');
    if (eq == std::string::npos) return "";
    std::string key, part;
    std::stringstream ss(text.substr(0, eq));
    while (std::getline(ss, part, '.')) {
        part = trim(part);
        if (part.empty()) return "";
        key += (key.empty() ? "" : ".") + part;
    }
    if (!key.empty() && text.substr(0, eq).back() == '.') return "";
    return key;
}

Study load_study(const fs::path& file) {
    Study st;
    st.file = file;
    const Reader rd(file);
    const std::string& name = rd.file();

    const std::string text = read_text_input(file, "study file");  // bounded: not /dev/zero
    toml::table root;
    try {
        root = toml::parse(text, name);
    } catch (const toml::parse_error& e) {
        throw Error(position(e.source(), name) + ": TOML syntax error: " + std::string(e.description()));
    }
    rd.known_keys(root, {"deck", "command", "set", "grid", "variant", "reference_case"}, "the study file");
    if (const toml::node* c = root.get("command")) {
        const auto v = c->value<std::string>();
        if (!v || (*v != "run" && *v != "modal" && *v != "onset"))
            rd.fail(*c, "'command' must be \"run\", \"modal\" or \"onset\"");
        st.command = *v;
    }

    // deck: relative to the study file's folder.
    const toml::node* deck = root.get("deck");
    if (!deck) throw Error(name + ": the study file needs deck = \"<base deck>\" (relative to the study file)");
    const auto deck_text = deck->value<std::string>();
    if (!deck_text || deck_text->empty()) rd.fail(*deck, "'deck' must be the path of the base deck, as a string");
    fs::path deck_path(*deck_text);
    if (deck_path.is_relative()) deck_path = (file.has_parent_path() ? file.parent_path() : fs::path(".")) / deck_path;
    st.deck = deck_path.lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(st.deck, ec))
        rd.fail(*deck, "the base deck '" + *deck_text + "' (resolved relative to the study file: '" + st.deck.string() +
                           "') does not exist or is not a file");

    st.set = rd.overrides(root, "the study file");

    // [grid]: leaves in file order; every leaf a non-empty list of distinct values.
    std::vector<Leaf> leaves;
    if (const toml::node* g = root.get("grid")) {
        const auto* t = g->as_table();
        if (!t) rd.fail(*g, "'grid' must be a table: [grid] with lines \"params.v\" = [1.0, 1.1]");
        flatten(*t, "", leaves);
        std::stable_sort(leaves.begin(), leaves.end(),
                         [](const Leaf& a, const Leaf& b) { return before(a.node->source(), b.node->source()); });
    }
    for (std::size_t i = 0; i < leaves.size(); ++i)
        for (std::size_t k = 0; k < i; ++k)
            if (leaves[k].key == leaves[i].key)
                rd.fail(*leaves[i].node, "grid key '" + leaves[i].key + "' is given twice");
    for (const Leaf& l : leaves) {
        const auto* arr = l.node->as_array();
        if (!arr)
            rd.fail(*l.node, "grid key '" + l.key + "' must be a list of values, e.g. \"" + l.key + "\" = [" +
                                 toml_text(*l.node) + "]");
        if (arr->empty()) rd.fail(*l.node, "grid key '" + l.key + "' has no values");
        GridKey gk;
        gk.key = l.key;
        for (const toml::node& e : *arr) {
            GridValue v = grid_value(e);
            for (const GridValue& prev : gk.values)
                if (prev.toml == v.toml) rd.fail(e, "grid key '" + l.key + "' lists the value " + v.toml + " twice");
            gk.values.push_back(std::move(v));
        }
        st.grid.push_back(std::move(gk));
    }
    // Labels: the last component, unless two keys share it.
    for (GridKey& gk : st.grid) {
        auto last = [](const std::string& k) { return k.substr(k.find_last_of('.') + 1); };
        gk.label = last(gk.key);
        for (const GridKey& other : st.grid)
            if (&other != &gk && last(other.key) == gk.label) gk.label = gk.key;
    }

    // [[variant]]
    if (const toml::node* v = root.get("variant")) {
        const auto* arr = v->as_array();
        if (!arr || !arr->is_array_of_tables())
            rd.fail(*v, "'variant' must be an array of tables: one [[variant]] section per variant");
        for (const toml::node& e : *arr) {
            const toml::table& t = *e.as_table();
            const std::string ctx = "[[variant]] #" + std::to_string(st.variants.size() + 1);
            rd.known_keys(t, {"name", "set"}, ctx);
            const toml::node* n = t.get("name");
            if (!n) rd.fail(e, ctx + " needs name = \"...\" (it names the variant's case folders)");
            const auto nm = n->value<std::string>();
            if (!nm || !valid_variant_name(*nm))
                rd.fail(*n, "the name of " + ctx +
                                " must be a string of at most 64 letters, digits and "
                                "'_', '.', '+', '-', starting with a letter, digit or '_'");
            for (const Variant& prev : st.variants)
                if (prev.name == *nm) rd.fail(*n, "two variants are named '" + *nm + "'");
            st.variants.push_back({*nm, rd.overrides(t, ctx + " (" + *nm + ")")});
        }
    }
    if (st.variants.empty()) st.variants.push_back({"base", {}});

    // A grid key set anywhere else would be replaced by the grid's value in every case.
    auto check_not_grid = [&](const std::vector<std::string>& set, const std::string& where) {
        for (const std::string& o : set)
            for (const GridKey& gk : st.grid)
                if (override_key(o) == gk.key)
                    throw Error(name + ": " + where + " sets '" + gk.key + "', which is a grid key (" + o +
                                "); the grid's values would replace it in every case — remove one of them");
    };
    check_not_grid(st.set, "the study's 'set'");
    for (const Variant& v : st.variants) check_not_grid(v.set, "variant '" + v.name + "'");

    // "params.x" must name a value of the base deck's [params]: a misspelt one would only add
    // an unused value, and every case would silently run the same deck.
    std::vector<std::string> params;
    try {
        const toml::table deck_root = toml::parse(read_text_input(st.deck, "deck"), st.deck.string());
        if (const auto* pt = deck_root["params"].as_table())
            for (auto&& [k, v] : *pt) params.emplace_back(k.str());
    } catch (const std::exception&) {  // a syntax error, or not a readable deck
        params.clear();                // the cases' check reports the deck's syntax error with its position
    }
    auto check_param = [&](const std::string& key, const toml::node& where) {
        if (key.rfind("params.", 0) != 0 || key.find('.', 7) != std::string::npos) return;
        const std::string p = key.substr(7);
        if (std::find(params.begin(), params.end(), p) != params.end()) return;
        rd.fail(where, "'" + key + "': the base deck " + st.deck.string() + " has no named value '" + p +
                           "' in [params]" + did_you_mean(p, params) +
                           "; its named values: " + (params.empty() ? std::string("(none)") : join_names(params)));
    };
    for (const Leaf& l : leaves) check_param(l.key, *l.node);
    auto check_set_params = [&](const toml::table& t) {
        if (const auto* arr = t["set"].as_array())
            for (const toml::node& e : *arr)
                if (auto s = e.value<std::string>()) check_param(override_key(*s), e);
    };
    check_set_params(root);
    if (const auto* arr = root["variant"].as_array())
        for (const toml::node& e : *arr) check_set_params(*e.as_table());

    // The product, first key slowest.
    std::map<std::string, std::size_t> names;
    for (const Variant& v : st.variants) {
        std::vector<std::size_t> idx(st.grid.size(), 0);
        for (;;) {
            Case c;
            c.variant = v.name;
            c.value_index = idx;
            c.overrides = st.set;
            c.overrides.insert(c.overrides.end(), v.set.begin(), v.set.end());
            std::string nm = v.name;
            for (std::size_t k = 0; k < st.grid.size(); ++k) {
                const GridValue& gv = st.grid[k].values[idx[k]];
                c.overrides.push_back(st.grid[k].key + "=" + gv.toml);
                nm += "__" + st.grid[k].label + "=" + gv.name;
            }
            nm = sanitize(nm);
            if (nm.size() > max_name_bytes) nm = nm.substr(0, max_name_bytes - 17) + "~" + fnv1a_hex(nm);
            if (auto it = names.find(nm); it != names.end())
                throw Error(name + ": two cases would share the folder '" + nm + "' (overrides " +
                            join_names(st.cases[it->second].overrides, " ") + " and " + join_names(c.overrides, " ") +
                            "); give the values distinct names");
            names.emplace(nm, st.cases.size());
            c.name = nm;
            st.cases.push_back(std::move(c));
            // Odometer step: the last key fastest.
            std::size_t k = st.grid.size();
            while (k > 0 && ++idx[k - 1] == st.grid[k - 1].values.size()) idx[--k] = 0;
            if (k == 0) break;
        }
    }
    read_reference_case(rd, root, st);
    return st;
}

}  // namespace vfsim::sweep
