#pragma once
/// @file params.hpp
/// One declaration per parameter drives deck validation, `vfsim describe`, `vfsim schema`
/// and the README tables. A plugin builds a ParamList once:
///
///     ParamList p;
///     p.real("E", "Pa", "Young's modulus E").positive();
///     p.real("nu", "1", "Poisson ratio ν").range(-1.0, 0.5, /*upper_open=*/true);
///     p.real("alpha", "1/K", "thermal expansion coefficient").fallback(0.0);
///
/// and reads validated values from a ParamValues in its factory.
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace vfsim {

enum class ParamType { real, integer, boolean, string, real_list };

const char* to_string(ParamType t);

/// A typed parameter value.
using ParamValue = std::variant<double, std::int64_t, bool, std::string, std::vector<double>>;

/// The declaration of one parameter: name, type, SI unit, doc, default or required, range.
struct ParamSpec {
    std::string name;
    ParamType type = ParamType::real;
    std::string unit;                         ///< SI unit ("Pa", "m", "1" for dimensionless, "" for non-numeric)
    std::string doc;                          ///< one line
    std::optional<ParamValue> default_value;  ///< empty = required
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool min_open = false, max_open = false;
    std::vector<std::string> choices;  ///< for strings: the allowed values (empty = any)

    bool required() const { return !default_value.has_value(); }
    /// Human-readable range such as "(0, 0.5)" or "[1, inf)"; empty when unbounded.
    std::string range_text() const;
};

/// Builder for a plugin's parameter declarations (see the file comment).
class ParamList {
public:
    ParamList& real(const std::string& name, const std::string& unit, const std::string& doc);
    ParamList& integer(const std::string& name, const std::string& unit, const std::string& doc);
    ParamList& boolean(const std::string& name, const std::string& doc);
    ParamList& string(const std::string& name, const std::string& doc);
    ParamList& real_list(const std::string& name, const std::string& unit, const std::string& doc);

    /// Modifiers of the most recently declared parameter.
    ParamList& fallback(ParamValue default_value);  ///< makes it optional with this default
    ParamList& range(double lo, double hi, bool hi_open = false, bool lo_open = false);
    ParamList& positive();           ///< (0, inf)
    ParamList& non_negative();       ///< [0, inf)
    ParamList& at_least(double lo);  ///< [lo, inf)
    ParamList& one_of(std::vector<std::string> choices);

    const std::vector<ParamSpec>& specs() const { return specs_; }
    const ParamSpec* find(const std::string& name) const;

private:
    ParamSpec& last();
    std::vector<ParamSpec> specs_;
};

/// Validated values of one plugin instance (every declared parameter present, defaults filled).
class ParamValues {
public:
    ParamValues() = default;
    void set(const std::string& name, ParamValue v) { values_[name] = std::move(v); }

    double real(const std::string& name) const;
    std::int64_t integer(const std::string& name) const;
    bool boolean(const std::string& name) const;
    const std::string& string(const std::string& name) const;
    const std::vector<double>& real_list(const std::string& name) const;
    bool has(const std::string& name) const { return values_.count(name) != 0; }
    const std::map<std::string, ParamValue>& all() const { return values_; }

private:
    const ParamValue& get(const std::string& name) const;
    std::map<std::string, ParamValue> values_;
};

}  // namespace vfsim
