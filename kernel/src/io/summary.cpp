// Summary: ordered scalar results and their JSON text.
#include "io/summary.hpp"

#include <charconv>
#include <cmath>

#include "io/atomic_file.hpp"

namespace vfsim {

void append_json_string(std::string& out, std::string_view s) {
    static constexpr char hex[] = "0123456789abcdef";
    out += '"';
    for (char c : s) {
        auto u = static_cast<unsigned char>(c);
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\b': out += "\\b"; break;
            case '\f': out += "\\f"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                if (u < 0x20) {
                    out += "\\u00";
                    out += hex[u >> 4];
                    out += hex[u & 0xf];
                } else {
                    out += c;  // UTF-8 passes through unchanged
                }
        }
    }
    out += '"';
}

namespace {

void append_json_double(std::string& out, double v) {
    // JSON has no NaN/Inf; null is what Python/JS readers understand as "no value".
    if (!std::isfinite(v)) {
        out += "null";
        return;
    }
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
    std::string_view text(buf, static_cast<std::size_t>(r.ptr - buf));
    out += text;
    // Keep it a float for readers that distinguish 1 from 1.0.
    if (text.find_first_of(".e") == std::string_view::npos) out += ".0";
}

}  // namespace

void Summary::put(const std::string& key, Value value) {
    if (key.empty()) throw Error("summary keys must not be empty");
    auto it = index_.find(key);
    if (it != index_.end()) {
        entries_[it->second].second = std::move(value);
        return;
    }
    index_.emplace(key, entries_.size());
    entries_.emplace_back(key, std::move(value));
}

const Summary::Value& Summary::get(const std::string& key) const {
    auto it = index_.find(key);
    if (it == index_.end()) {
        std::string msg = "the summary has no key '" + key + "'; the keys it has are:";
        if (entries_.empty()) msg += " (none)";
        for (const auto& e : entries_) msg += " '" + e.first + "'";
        throw Error(msg);
    }
    return entries_[it->second].second;
}

void Summary::wrong_type(const std::string& key, const char* wanted) const {
    static const char* names[] = {"a double", "an integer", "a string", "a bool"};
    throw Error("summary key '" + key + "' holds " + names[get(key).index()] + ", not " + wanted);
}

double Summary::get_double(const std::string& key) const {
    const Value& v = get(key);
    if (const auto* d = std::get_if<double>(&v)) return *d;
    if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
    wrong_type(key, "a number");
}

std::int64_t Summary::get_int(const std::string& key) const {
    const Value& v = get(key);
    if (const auto* i = std::get_if<std::int64_t>(&v)) return *i;
    wrong_type(key, "an integer");
}

const std::string& Summary::get_string(const std::string& key) const {
    const Value& v = get(key);
    if (const auto* s = std::get_if<std::string>(&v)) return *s;
    wrong_type(key, "a string");
}

bool Summary::get_bool(const std::string& key) const {
    const Value& v = get(key);
    if (const auto* b = std::get_if<bool>(&v)) return *b;
    wrong_type(key, "a bool");
}

std::string Summary::to_json() const {
    if (entries_.empty()) return "{}\n";
    std::string out = "{\n";
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        const auto& [key, value] = entries_[i];
        out += "  ";
        append_json_string(out, key);
        out += ": ";
        std::visit(
            [&out](const auto& v) {
                using T = std::decay_t<decltype(v)>;
                if constexpr (std::is_same_v<T, double>)
                    append_json_double(out, v);
                else if constexpr (std::is_same_v<T, std::int64_t>)
                    out += std::to_string(v);
                else if constexpr (std::is_same_v<T, std::string>)
                    append_json_string(out, v);
                else
                    out += v ? "true" : "false";
            },
            value);
        out += i + 1 < entries_.size() ? ",\n" : "\n";
    }
    out += "}\n";
    return out;
}

void Summary::write(const std::filesystem::path& path) const { write_file_atomic(path, to_json()); }

}  // namespace vfsim
