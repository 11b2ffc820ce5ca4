#pragma once
/// @file summary.hpp
/// The run's `summary.json`: a flat, ordered map of scalar results.
///
/// Convention (design §7): every key carries its SI unit in its name — `f0_hz`, `spl_db`,
/// `cover_area_m2`, `max_stress_pa` — and dimensionless keys say what they count
/// (`newton_iterations`, `converged`). The class does not check this; reviewers do.
#include <concepts>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <variant>
#include <vector>

#include <vfsim/error.hpp>

namespace vfsim {

/// Appends `s` as a JSON string (quotes included), escaped per RFC 8259: the one escaper of
/// summary.json, timing.json and the sweep's study.json. UTF-8 passes through unchanged.
void append_json_string(std::string& out, std::string_view s);

/// Ordered flat key → value store written as pretty JSON.
///
/// Keys keep the order of their first set(); setting an existing key replaces its value in
/// place. JSON output: two-space indent, one key per line, doubles with 17 significant digits
/// (they read back bit-identical) and always with a '.' or exponent so that they stay floats
/// when parsed (1.0, not 1), non-finite doubles as null, strings escaped per RFC 8259.
class Summary {
public:
    using Value = std::variant<double, std::int64_t, std::string, bool>;

    void set(const std::string& key, double value) { put(key, value); }
    void set(const std::string& key, bool value) { put(key, value); }
    void set(const std::string& key, std::string value) { put(key, std::move(value)); }
    void set(const std::string& key, std::string_view value) { put(key, std::string(value)); }
    /// Without this a string literal would silently pick the bool overload.
    void set(const std::string& key, const char* value) { put(key, std::string(value)); }
    /// Any integer type other than bool is stored as int64; throws vfsim::Error when an
    /// unsigned value does not fit.
    template <std::integral T>
    requires(!std::same_as<T, bool>) void set(const std::string& key, T value) {
        if constexpr (std::is_unsigned_v<T> && sizeof(T) >= sizeof(std::int64_t)) {
            if (value > static_cast<T>(std::numeric_limits<std::int64_t>::max()))
                throw Error("summary value for '" + key + "' is too large for a 64-bit integer");
        }
        put(key, static_cast<std::int64_t>(value));
    }

    bool has(const std::string& key) const { return index_.contains(key); }
    /// The stored value; throws vfsim::Error naming the key (and the keys present) if missing.
    const Value& get(const std::string& key) const;
    /// A double, or an int64 converted to double; throws vfsim::Error if missing or not a number.
    double get_double(const std::string& key) const;
    std::int64_t get_int(const std::string& key) const;           ///< throws unless an int64
    const std::string& get_string(const std::string& key) const;  ///< throws unless a string
    bool get_bool(const std::string& key) const;                  ///< throws unless a bool

    /// Entries in insertion order.
    const std::vector<std::pair<std::string, Value>>& entries() const { return entries_; }
    std::size_t size() const { return entries_.size(); }

    /// The pretty JSON text, ending in a newline.
    std::string to_json() const;
    /// to_json() published with write_file_atomic; throws vfsim::Error on failure.
    void write(const std::filesystem::path& path) const;

private:
    void put(const std::string& key, Value value);
    [[noreturn]] void wrong_type(const std::string& key, const char* wanted) const;

    std::vector<std::pair<std::string, Value>> entries_;
    std::unordered_map<std::string, std::size_t> index_;  // key → position in entries_
};

}  // namespace vfsim
