// The input deck: parse, `--set` overrides, `${name}` substitution, validation against a
// plugin's ParamList, and the resolved-deck writer.
#include "input/deck.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <type_traits>

#include <vfsim/error.hpp>

#include "input/suggest.hpp"
#include "io/io_error.hpp"
#include "io/text_input.hpp"

namespace fs = std::filesystem;

namespace vfsim {

namespace {

// Override values get this as their toml++ source path, so where() can recognise them and
// their position survives being moved into the deck.
const std::string set_prefix = "--set ";

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> parts;
    std::size_t pos = 0;
    while (true) {
        const auto e = s.find(sep, pos);
        parts.push_back(s.substr(pos, e == std::string::npos ? std::string::npos : e - pos));
        if (e == std::string::npos) return parts;
        pos = e + 1;
    }
}

bool all_digits(const std::string& s) {
    if (s.empty()) return false;
    for (char c : s)
        if (c < '0' || c > '9') return false;
    return true;
}

// Length of the well-formed UTF-8 sequence at s[i] (no overlongs, surrogates or code points
// above U+10FFFF, as TOML requires), or 0 if it is not one.
std::size_t utf8_length(const std::string& s, std::size_t i) {
    const auto byte = [&](std::size_t k) { return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0u; };
    const auto cont = [&](std::size_t k, unsigned lo = 0x80, unsigned hi = 0xBF) {
        return byte(k) >= lo && byte(k) <= hi;
    };
    const unsigned c = byte(0);
    if (c < 0x80) return 1;
    if (c >= 0xC2 && c <= 0xDF) return cont(1) ? 2 : 0;
    if (c == 0xE0) return cont(1, 0xA0) && cont(2) ? 3 : 0;
    if (c == 0xED) return cont(1, 0x80, 0x9F) && cont(2) ? 3 : 0;
    if (c >= 0xE1 && c <= 0xEF) return cont(1) && cont(2) ? 3 : 0;
    if (c == 0xF0) return cont(1, 0x90) && cont(2) && cont(3) ? 4 : 0;
    if (c >= 0xF1 && c <= 0xF3) return cont(1) && cont(2) && cont(3) ? 4 : 0;
    if (c == 0xF4) return cont(1, 0x80, 0x8F) && cont(2) && cont(3) ? 4 : 0;
    return 0;
}

bool valid_utf8(const std::string& s) {
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t n = utf8_length(s, i);
        if (n == 0) return false;
        i += n;
    }
    return true;
}

// Text that can stand in a TOML comment: control characters (TOML allows only the tab) and
// bytes that are not UTF-8 (a file name can hold any) are written as escapes.
std::string comment_text(const std::string& s) {
    std::string out;
    char buf[16];
    for (std::size_t i = 0; i < s.size();) {
        const auto u = static_cast<unsigned char>(s[i]);
        const std::size_t n = utf8_length(s, i);
        if (n == 0) {
            std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(u));
            out += buf;
            ++i;
        } else if ((u < 0x20 && u != '\t') || u == 0x7f) {
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(u));
            out += buf;
            ++i;
        } else {
            out.append(s, i, n);
            i += n;
        }
    }
    return out;
}

// TOML basic-string body: quotes, backslashes and control characters escaped.
std::string escape(const std::string& s) {
    std::string out;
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
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(u));
            out += buf;
        } else {
            out += c;
        }
    }
    return out;
}

// Shortest text that reads back to the same double ("1.3", "1e-05", "inf").
std::string real_text(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

std::string position(const toml::source_region& r, const std::string& fallback_path) {
    const std::string path = r.path ? *r.path : fallback_path;
    if (path.rfind(set_prefix, 0) == 0) return path;
    if (!r.begin) return path;
    return path + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
}

const char* type_name(const toml::node& n) {
    switch (n.type()) {
        case toml::node_type::table: return "table";
        case toml::node_type::array: return "array";
        case toml::node_type::string: return "string";
        case toml::node_type::integer: return "integer";
        case toml::node_type::floating_point: return "real";
        case toml::node_type::boolean: return "boolean";
        case toml::node_type::date: return "date";
        case toml::node_type::time: return "time";
        case toml::node_type::date_time: return "date-time";
        default: return "nothing";
    }
}

// A value as it would be written in TOML, shortened for messages.
std::string value_text(const toml::node& n) {
    std::string s;
    if (const auto* v = n.as_string()) {
        s = "\"" + escape(v->get()) + "\"";
    } else if (const auto* i = n.as_integer()) {
        s = std::to_string(i->get());
    } else if (const auto* d = n.as_floating_point()) {
        s = real_text(d->get());
    } else if (const auto* b = n.as_boolean()) {
        s = b->get() ? "true" : "false";
    } else if (const auto* a = n.as_array()) {
        s = "[";
        for (std::size_t k = 0; k < a->size(); ++k) s += (k > 0 ? ", " : "") + value_text(*a->get(k));
        s += "]";
    } else if (n.is_table()) {
        s = "{...}";
    } else {
        std::ostringstream os;
        n.visit([&](const auto& x) { os << x; });
        s = os.str();
    }
    if (s.size() > 60) s = s.substr(0, 57) + "...";
    return s;
}

// An indefinite article for a type name in messages ("an integer", "a real").
std::string a_type(const toml::node& n) {
    const std::string t = type_name(n);
    return (std::string("aeiou").find(t.front()) != std::string::npos ? "an " : "a ") + t;
}

std::string got(const toml::node& n) { return std::string(type_name(n)) + " " + value_text(n); }

std::string unit_text(const ParamSpec& s) { return s.unit == "1" ? "dimensionless" : s.unit; }

std::string with_unit(const std::string& what, const ParamSpec& s) {
    const std::string u = unit_text(s);
    return u.empty() ? what : what + " (" + u + ")";
}

std::string expected(const ParamSpec& s) {
    switch (s.type) {
        case ParamType::real: return with_unit("a real number", s);
        case ParamType::integer: return with_unit("an integer", s);
        case ParamType::boolean: return "true or false";
        case ParamType::string: return s.choices.empty() ? "a string" : "a string, one of: " + join_names(s.choices);
        case ParamType::real_list: return with_unit("a list of real numbers", s);
    }
    return "?";
}

bool in_range(double x, const ParamSpec& s) {
    const bool below = s.min_open ? x <= s.min : x < s.min;
    const bool above = s.max_open ? x >= s.max : x > s.max;
    return !below && !above;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Loading

Deck Deck::load(const fs::path& file, const std::vector<std::string>& overrides) {
    // Bounded: a deck path to /dev/zero or an endless pipe is refused, not read for ever.
    return parse(read_text_input(file, "deck"), file.string(), overrides);
}

Deck Deck::parse(const std::string& text, const std::string& source_name, const std::vector<std::string>& overrides) {
    Deck d;
    d.file_ = source_name;
    try {
        d.root_ = toml::parse(text, source_name);
    } catch (const toml::parse_error& e) {
        throw Error(position(e.source(), source_name) + ": TOML syntax error: " + std::string(e.description()));
    }
    for (const std::string& o : overrides) {
        d.apply_override(o);
        d.overrides_.push_back(o);
    }
    d.substitute();
    d.absolute_plugin_files();
    return d;
}

// A plugin key whose name ends in `_file` (e.g. a tract's `area_file`) is a path relative to the
// deck's folder, as [mesh] file is: made absolute once at load, so the plugin opens it from any
// working directory and the resolved deck (written into the run folder) still names it.
void Deck::absolute_plugin_files() {
    const fs::path base = dir();
    const auto in_table = [&](toml::table& t) {
        for (auto&& [key, node] : t) {
            const std::string k(key.str());
            toml::value<std::string>* v = node.as_string();
            if (!v || v->get().empty() || k.size() < 5 || k.compare(k.size() - 5, 5, "_file") != 0) continue;
            const fs::path p(v->get());
            if (p.is_absolute()) continue;
            std::error_code ec;
            const fs::path a = fs::absolute(base / p, ec);
            if (!ec) *v = a.lexically_normal().string();
        }
    };
    for (const char* section : {"flow", "postprocess"}) {
        toml::node* n = root_.get(section);
        if (!n) continue;
        if (toml::table* t = n->as_table()) in_table(*t);
        if (toml::array* a = n->as_array())
            for (toml::node& e : *a)
                if (toml::table* t = e.as_table()) in_table(*t);
    }
}

fs::path Deck::dir() const {
    fs::path p = file_.parent_path();
    return p.empty() ? fs::path(".") : p;
}

std::string Deck::where(const toml::node& n) const {
    if (auto it = origin_.find(&n); it != origin_.end()) return it->second;
    return position(n.source(), file_.string());
}

void Deck::forget(const toml::node& n) {
    origin_.erase(&n);
    if (const auto* t = n.as_table())
        for (auto&& [k, v] : *t) forget(v);
    if (const auto* a = n.as_array())
        for (const toml::node& v : *a) forget(v);
}

// ---------------------------------------------------------------------------------------------
// Overrides: "dotted.key=value"

void Deck::apply_override(const std::string& text) {
    const std::string origin = set_prefix + text;
    const auto bad = [&](const std::string& why) { return Error("malformed override '" + origin + "': " + why); };

    const auto eq = text.find('=');
    if (eq == std::string::npos) throw bad("expected key=value, e.g. --set flow.p_sub=400");
    const std::string key = trim(text.substr(0, eq));
    const std::string value = trim(text.substr(eq + 1));
    if (key.empty()) throw bad("no key before '='");
    if (value.empty()) throw bad("no value after '=' (write \"\" for an empty string)");
    if (value.find('\n') != std::string::npos) throw bad("the value spans several lines");
    std::vector<std::string> parts = split(key, '.');
    for (std::string& p : parts) {
        p = trim(p);
        if (p.empty()) throw bad("empty component in the key '" + key + "'");
        // The value is checked by the TOML parser, the key is not: a key that is not UTF-8
        // would make the resolved deck unreadable.
        if (!valid_utf8(p)) throw bad("the key '" + comment_text(key) + "' is not valid UTF-8");
    }

    // The value as TOML; otherwise a bare word is a string. Quoted or bracketed text that does
    // not parse is a typo, not a string.
    toml::table parsed;
    try {
        parsed = toml::parse("v = " + value, origin);
    } catch (const toml::parse_error& e) {
        if (std::string("\"'[{").find(value.front()) != std::string::npos)
            throw bad("the value is not valid TOML: " + std::string(e.description()));
        // Escaping makes any text a valid string body except invalid UTF-8, which TOML refuses.
        try {
            parsed = toml::parse("v = \"" + escape(value) + "\"", origin);
        } catch (const toml::parse_error& e2) {
            throw bad("the value is neither TOML nor a plain string: " + std::string(e2.description()));
        }
    }
    if (parsed.size() != 1 || !parsed.contains("v")) throw bad("the value is not a single TOML value");
    toml::node& new_value = *parsed.get("v");

    // Every other section is validated against its keys, [params] is not (its names are the
    // user's): a misspelt named value would only add an unused one and the run would be for
    // the old value. An override may change a named value, never invent one.
    if (parts.front() == "params" && parts.size() >= 2) {
        std::vector<std::string> names;
        const toml::table* pt = root_["params"].as_table();
        if (pt)
            for (auto&& [k, v] : *pt) names.emplace_back(k.str());
        if (!pt || !pt->contains(parts[1]))
            throw Error("unknown named value in override '" + origin + "': the deck " + file_.string() + " has no '" +
                        parts[1] + "' in [params]" + did_you_mean(parts[1], names) +
                        " Its named values: " + (names.empty() ? std::string("(none)") : join_names(names)));
    }

    // Walk (creating missing tables) to the parent of the last component.
    toml::node* cur = &root_;
    std::string walked;
    const auto index_of = [&](const toml::array& a, const std::string& part) {
        if (!all_digits(part))
            throw bad("'" + walked + "' is an array; use a 0-based index such as '" + walked + ".0'");
        // from_chars, not stoul: a 30-digit index is out of range, not an escaping exception.
        std::size_t i = 0;
        const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), i);
        if (ec != std::errc() || end != part.data() + part.size() || i >= a.size())
            throw bad("index " + part + " is out of range: '" + walked + "' has " + std::to_string(a.size()) +
                      " entries (0-based)");
        return i;
    };
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
        const std::string& part = parts[k];
        if (auto* t = cur->as_table()) {
            toml::node* next = t->get(part);
            if (!next) {
                t->insert(part, toml::table{});
                next = t->get(part);
                origin_[next] = origin;
            }
            cur = next;
        } else if (auto* a = cur->as_array()) {
            cur = a->get(index_of(*a, part));
        } else {
            throw bad("'" + walked + "' is " + a_type(*cur) + ", not a table");
        }
        walked += (walked.empty() ? "" : ".") + part;
    }

    const std::string& last = parts.back();
    if (auto* t = cur->as_table()) {
        if (const toml::node* old = t->get(last)) forget(*old);
        // Moving (not copying) keeps the "--set ..." source on the node and its children.
        new_value.visit([&](auto& x) { t->insert_or_assign(last, std::move(x)); });
    } else if (auto* a = cur->as_array()) {
        const std::size_t i = index_of(*a, last);
        forget(*a->get(i));
        new_value.visit([&](auto& x) { a->replace(a->cbegin() + static_cast<std::ptrdiff_t>(i), std::move(x)); });
    } else {
        throw bad("'" + walked + "' is " + a_type(*cur) + ", not a table");
    }
}

// ---------------------------------------------------------------------------------------------
// ${name} substitution

namespace {

// Bounds on what references may build. A deck that is read (by a person or a fuzzer) must not
// take the machine with it: `a = "${b}${b}"`, `b = "${c}${c}"`, ... doubles the text at each
// level, and exact references to tables or arrays copy them, so 30 lines could ask for
// gigabytes. Real decks stay orders of magnitude below these.
constexpr std::size_t max_substituted_text = std::size_t{1} << 20;  // bytes of one string
constexpr std::size_t max_copied_nodes = 100000;                    // values copied by references
constexpr std::size_t max_reference_depth = 100;                    // ${a} -> ${b} -> ... chains

std::size_t node_count(const toml::node& n) {
    std::size_t c = 1;
    if (const auto* t = n.as_table())
        for (auto&& [k, v] : *t) c += node_count(v);
    if (const auto* a = n.as_array())
        for (const toml::node& v : *a) c += node_count(v);
    return c;
}

class Substituter {
public:
    Substituter(const Deck& deck, toml::table* params, std::unordered_map<const toml::node*, std::string>& origin,
                const std::function<void(const toml::node&)>& forget)
        : deck_(deck), params_(params), origin_(origin), forget_(forget) {}

    /// Params first (they may refer to each other), then everything else.
    void run(toml::table& root) {
        if (params_)
            for (auto&& [k, v] : *params_) resolve(std::string(k.str()), v);
        for (auto&& [k, v] : root)
            if (&v != params_) walk(v);
    }

private:
    void walk(toml::node& n) {
        if (auto* t = n.as_table()) {
            std::vector<std::pair<std::string, const toml::node*>> exact;
            for (auto&& [k, v] : *t) {
                if (auto* s = v.as_string()) {
                    if (const toml::node* p = expand(*s)) exact.emplace_back(std::string(k.str()), p);
                } else {
                    walk(v);
                }
            }
            for (const auto& [key, p] : exact) {
                const toml::node& old = *t->get(key);
                charge_copy(*p, old);
                const std::string note = origin_note(old, p);
                forget_(old);
                t->insert_or_assign(key, *p);  // a copy: the params value stays as it is
                origin_[t->get(key)] = note;
            }
        } else if (auto* a = n.as_array()) {
            for (std::size_t i = 0; i < a->size(); ++i) {
                toml::node& v = *a->get(i);
                if (auto* s = v.as_string()) {
                    if (const toml::node* p = expand(*s)) {
                        charge_copy(*p, v);
                        const std::string note = origin_note(v, p);
                        forget_(v);
                        a->replace(a->cbegin() + static_cast<std::ptrdiff_t>(i), *p);
                        origin_[a->get(i)] = note;
                    }
                } else {
                    walk(v);
                }
            }
        }
    }

    /// Counts the values an exact reference is about to copy against max_copied_nodes.
    void charge_copy(const toml::node& p, const toml::node& use) {
        copied_ += node_count(p);
        if (copied_ > max_copied_nodes)
            throw Error(deck_.where(use) + ": the ${...} references of the deck copy more than " +
                        std::to_string(max_copied_nodes) +
                        " values (tables or arrays referenced from tables or arrays that are referenced again?)");
    }

    std::string origin_note(const toml::node& use, const toml::node* p) const {
        return deck_.where(use) + " (${" + name_of(p) + "} from " + deck_.where(*p) + ")";
    }

    std::string name_of(const toml::node* p) const {
        for (auto&& [k, v] : *params_)
            if (&v == p) return std::string(k.str());
        return "?";
    }

    /// Substitutes the references inside `s` in place (which keeps its source position).
    /// Returns the params node when `s` is exactly one reference, for the caller to put a
    /// typed copy in its place.
    const toml::node* expand(toml::value<std::string>& s) {
        const std::string text = s.get();
        if (text.find("${") == std::string::npos) return nullptr;
        std::string out;
        std::size_t pos = 0;
        while (true) {
            const auto b = text.find("${", pos);
            if (b == std::string::npos) {
                out += text.substr(pos);
                break;
            }
            const auto e = text.find('}', b + 2);
            if (e == std::string::npos)
                throw Error(deck_.where(s) + ": unterminated '${' in \"" + escape(text) +
                            "\"; a reference to [params] is written ${name}");
            const std::string name = text.substr(b + 2, e - b - 2);
            const toml::node& p = param(name, s);
            if (b == 0 && e + 1 == text.size()) return &p;
            out += text.substr(pos, b - pos) + as_text(p, name, s, text);
            pos = e + 1;
            if (out.size() > max_substituted_text)
                throw Error(deck_.where(s) + ": substituting the references in " + value_text(s) +
                            " gives a string longer than " + std::to_string(max_substituted_text) +
                            " bytes (references that repeat references?)");
        }
        s.get() = out;
        return nullptr;
    }

    std::string as_text(const toml::node& p, const std::string& name, const toml::node& use,
                        const std::string& text) const {
        if (const auto* v = p.as_string()) return v->get();
        if (const auto* d = p.as_floating_point()) return real_text(d->get());
        if (p.is_table() || p.is_array())
            throw Error(deck_.where(use) + ": ${" + name + "} is " + (p.is_table() ? "a table" : "an array") +
                        " and cannot be part of the longer string \"" + escape(text) + "\"");
        return value_text(p);  // integer, boolean, date
    }

    /// The (fully substituted) value of [params] `name`, referenced from `use`.
    const toml::node& param(const std::string& name, const toml::node& use) {
        toml::node* p = params_ ? params_->get(name) : nullptr;
        if (!p) {
            std::vector<std::string> names;
            if (params_)
                for (auto&& [k, v] : *params_) names.emplace_back(k.str());
            throw Error(deck_.where(use) + ": undefined reference '${" + name + "}'" + did_you_mean(name, names) +
                        (params_ ? " [params] defines: " + (names.empty() ? "nothing" : join_names(names))
                                 : " (the deck has no [params] table)"));
        }
        resolve(name, *p);
        return *params_->get(name);  // may have been replaced while resolving
    }

    void resolve(const std::string& name, toml::node& v) {
        int& st = state_[name];
        if (st == 2) return;
        if (st == 1) {
            std::string chain;
            for (auto it = std::find(stack_.begin(), stack_.end(), name); it != stack_.end(); ++it)
                chain += "${" + *it + "} -> ";
            throw Error(deck_.where(v) + ": cyclic reference in [params]: " + chain + "${" + name + "}");
        }
        if (stack_.size() >= max_reference_depth)
            throw Error(deck_.where(v) + ": references in [params] are nested more than " +
                        std::to_string(max_reference_depth) + " deep (${" + stack_.front() + "} -> ... -> ${" + name +
                        "})");
        st = 1;
        stack_.push_back(name);
        // A string is replaced in the params table itself; containers are walked.
        if (auto* s = v.as_string()) {
            if (const toml::node* p = expand(*s)) {
                charge_copy(*p, v);
                const std::string note = origin_note(v, p);
                forget_(v);
                params_->insert_or_assign(name, *p);
                origin_[params_->get(name)] = note;
            }
        } else {
            walk(v);
        }
        stack_.pop_back();
        state_[name] = 2;
    }

    const Deck& deck_;
    toml::table* params_;
    std::unordered_map<const toml::node*, std::string>& origin_;
    const std::function<void(const toml::node&)>& forget_;
    std::map<std::string, int> state_;  // 1 = being resolved, 2 = done
    std::vector<std::string> stack_;
    std::size_t copied_ = 0;  // values copied by exact references so far
};

}  // namespace

void Deck::substitute() {
    toml::table* params = root_["params"].as_table();
    const std::function<void(const toml::node&)> forget_fn = [this](const toml::node& n) { forget(n); };
    Substituter(*this, params, origin_, forget_fn).run(root_);
}

// ---------------------------------------------------------------------------------------------
// Validation against a ParamList

namespace {

// Checked value of one declared parameter, or a readable Error.
ParamValue checked(const Deck& deck, const ParamSpec& s, const toml::node& n, const std::string& context) {
    const std::string head = "'" + s.name + "' in " + context;
    const auto wrong_type = [&](const toml::node& at) {
        return Error(deck.where(at) + ": " + head + " must be " + expected(s) + ", got " + got(at));
    };
    const auto number = [&](const toml::node& at, const std::string& label) -> double {
        double x = 0.0;
        if (const auto* d = at.as_floating_point())
            x = d->get();
        else if (const auto* i = at.as_integer())
            x = static_cast<double>(i->get());
        else
            throw wrong_type(at);
        if (!std::isfinite(x))
            throw Error(deck.where(at) + ": " + head + " must be a finite " +
                        with_unit(s.type == ParamType::real_list ? "list of real numbers" : "real number", s) +
                        ", got " + real_text(x));
        if (!in_range(x, s))
            throw Error(deck.where(at) + ": " + label + " = " + value_text(at) + " is out of range " + s.range_text() +
                        " (" + s.doc + ")");
        return x;
    };

    switch (s.type) {
        case ParamType::real: return number(n, head);
        case ParamType::integer: {
            const auto* i = n.as_integer();
            if (!i) throw wrong_type(n);
            number(n, head);
            return i->get();
        }
        case ParamType::boolean: {
            const auto* b = n.as_boolean();
            if (!b) throw wrong_type(n);
            return b->get();
        }
        case ParamType::string: {
            const auto* v = n.as_string();
            if (!v) throw wrong_type(n);
            const std::string& x = v->get();
            if (!s.choices.empty() && std::find(s.choices.begin(), s.choices.end(), x) == s.choices.end())
                throw Error(deck.where(n) + ": " + head + " = \"" + escape(x) +
                            "\" is not one of: " + join_names(s.choices) + did_you_mean(x, s.choices));
            return x;
        }
        case ParamType::real_list: {
            const auto* a = n.as_array();
            if (!a) throw wrong_type(n);
            std::vector<double> xs;
            for (std::size_t k = 0; k < a->size(); ++k)
                xs.push_back(number(*a->get(k), head + " element #" + std::to_string(k + 1)));
            return xs;
        }
    }
    throw Error("internal: unknown parameter type of '" + s.name + "'");
}

void insert_value(toml::table& t, const std::string& name, const ParamValue& v) {
    std::visit(
        [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, std::vector<double>>) {
                toml::array a;
                for (double d : x) a.push_back(d);
                t.insert(name, std::move(a));
            } else {
                t.insert(name, x);
            }
        },
        v);
}

}  // namespace

ParamValues Deck::validate(toml::table& t, const ParamList& spec, const std::string& context,
                           const std::vector<std::string>& extra_keys) const {
    std::vector<std::string> valid;
    for (const ParamSpec& s : spec.specs()) valid.push_back(s.name);
    for (const std::string& k : extra_keys)
        if (std::find(valid.begin(), valid.end(), k) == valid.end()) valid.push_back(k);

    ParamValues out;
    for (auto&& [k, v] : t) {
        const std::string key(k.str());
        if (const ParamSpec* s = spec.find(key)) {
            out.set(key, checked(*this, *s, v, context));
            continue;
        }
        if (std::find(extra_keys.begin(), extra_keys.end(), key) != extra_keys.end()) continue;
        // Point at the key itself: that is what is misspelt.
        const std::string at = k.source().begin ? position(k.source(), file_.string()) : where(v);
        const std::string dym = did_you_mean(key, valid);
        throw Error(at + ": unknown key '" + key + "' in " + context + (dym.empty() ? ";" : dym) +
                    " valid keys: " + (valid.empty() ? "none" : join_names(valid)));
    }
    for (const ParamSpec& s : spec.specs()) {
        if (t.contains(s.name)) continue;
        if (s.required()) {
            const std::string u = unit_text(s);
            throw Error(where(t) + ": missing required key '" + s.name + "' (" + (u.empty() ? "" : u + ": ") + s.doc +
                        ") in " + context);
        }
        out.set(s.name, *s.default_value);
        insert_value(t, s.name, *s.default_value);
    }
    return out;
}

// ---------------------------------------------------------------------------------------------
// Resolved deck

namespace {

// Our own TOML writer: the packaged toml++ prints reals with 17 digits (0.40000000000000002);
// the shortest exact form keeps the resolved deck readable and still reproduces every bit.

std::string key_text(std::string_view k) {
    bool bare = !k.empty();
    for (char c : k)
        bare = bare &&
               ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-');
    return bare ? std::string(k) : "\"" + escape(std::string(k)) + "\"";
}

std::string toml_real(double x) {
    std::string s = real_text(x);
    if (s.find_first_of(".eEni") == std::string::npos) s += ".0";  // 2 -> 2.0 stays a real
    return s;
}

std::string inline_value(const toml::node& n) {
    if (const auto* v = n.as_string()) return "\"" + escape(v->get()) + "\"";
    if (const auto* i = n.as_integer()) return std::to_string(i->get());
    if (const auto* d = n.as_floating_point()) return toml_real(d->get());
    if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
    if (const auto* a = n.as_array()) {
        std::string s = "[";
        for (std::size_t k = 0; k < a->size(); ++k) s += (k > 0 ? ", " : "") + inline_value(*a->get(k));
        return s + "]";
    }
    if (const auto* t = n.as_table()) {
        if (t->empty()) return "{}";
        std::string s = "{ ";
        bool first = true;
        for (auto&& [k, v] : *t) {
            s += (first ? "" : ", ") + key_text(k.str()) + " = " + inline_value(v);
            first = false;
        }
        return s + " }";
    }
    std::ostringstream os;  // dates and times: toml++ writes them in TOML syntax
    n.visit([&](const auto& x) { os << x; });
    return os.str();
}

bool is_section(const toml::node& n) {
    const auto* t = n.as_table();
    return t && !t->is_inline();
}

bool is_table_array(const toml::node& n) {
    const auto* a = n.as_array();
    if (!a || a->empty()) return false;
    for (const toml::node& e : *a)
        if (!is_section(e)) return false;
    return true;
}

// Plain keys first, then [sub.tables], then [[arrays.of.tables]], as TOML requires.
void emit_table(std::ostream& os, const toml::table& t, const std::string& path) {
    for (auto&& [k, v] : t)
        if (!is_section(v) && !is_table_array(v)) os << key_text(k.str()) << " = " << inline_value(v) << "\n";
    const auto sub = [&](const toml::key& k) { return (path.empty() ? "" : path + ".") + key_text(k.str()); };
    for (auto&& [k, v] : t) {
        if (!is_section(v)) continue;
        os << "\n[" << sub(k) << "]\n";
        emit_table(os, *v.as_table(), sub(k));
    }
    for (auto&& [k, v] : t) {
        if (!is_table_array(v)) continue;
        for (const toml::node& e : *v.as_array()) {
            os << "\n[[" << sub(k) << "]]\n";
            emit_table(os, *e.as_table(), sub(k));
        }
    }
}

}  // namespace

namespace {

// The file paths of a deck ([mesh] file, [[region]] cell_parameter_run and _file, [plugins] load and paths) are
// relative to the deck's folder; the resolved deck is written elsewhere (into the run's folder), so it names them
// absolute and runs again from wherever it is.
void absolute_paths(toml::table& root, const fs::path& deck_dir) {
    const auto absolute = [&](toml::node& n) {
        toml::value<std::string>* v = n.as_string();
        if (!v || v->get().empty()) return;
        const fs::path p(v->get());
        if (p.is_absolute()) return;
        std::error_code ec;
        const fs::path a = fs::absolute(deck_dir / p, ec);
        if (!ec) *v = a.lexically_normal().string();
    };
    if (toml::table* mesh = root["mesh"].as_table())
        if (toml::node* f = mesh->get("file")) absolute(*f);
    if (toml::array* regions = root["region"].as_array())  // an earlier run's folder (run/cell_parameter.hpp)
        for (toml::node& r : *regions)
            if (toml::table* t = r.as_table())
                for (const char* key : {"cell_parameter_run", "cell_parameter_file"})
                    if (toml::node* f = t->get(key)) absolute(*f);
    if (toml::table* plugins = root["plugins"].as_table())
        for (const char* key : {"load", "paths"})
            if (toml::array* a = (*plugins)[key].as_array())
                for (toml::node& e : *a) absolute(e);
}

}  // namespace

std::string Deck::resolved_text(bool provenance) const {
    toml::table root = root_;
    absolute_paths(root, dir());
    std::ostringstream body;
    if (provenance) {
        body << "# Resolved deck: every ${...} substituted and every default filled in.\n";
        body << "# Source: " << comment_text(file_.string()) << "\n";
        for (const std::string& o : overrides_) body << "# " << comment_text(set_prefix + o) << "\n";
    }
    emit_table(body, root, "");
    return body.str();
}

void Deck::write_resolved(const fs::path& path) const {
    // A unique temporary name in the same folder, so the rename cannot cross file systems.
    static std::atomic<unsigned> counter{0};
    const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    const fs::path tmp = folder / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                                   std::to_string(counter++));
    const auto fail = [&](const std::string& why) {
        std::error_code ec;
        fs::remove(tmp, ec);
        return OutputError("cannot write resolved deck '" + path.string() + "': " + why);
    };
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw fail(std::strerror(errno));
        const std::string s = resolved_text();
        out.write(s.data(), static_cast<std::streamsize>(s.size()));
        out.close();
        if (!out) throw fail(errno ? std::strerror(errno) : "write error");
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) throw fail(ec.message());
}

}  // namespace vfsim
