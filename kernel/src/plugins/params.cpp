// Parameter declarations (builder) and validated values (typed getters).
#include <cmath>
#include <sstream>

#include <vfsim/error.hpp>
#include <vfsim/params.hpp>

namespace vfsim {

const char* to_string(ParamType t) {
    switch (t) {
        case ParamType::real: return "real";
        case ParamType::integer: return "integer";
        case ParamType::boolean: return "boolean";
        case ParamType::string: return "string";
        case ParamType::real_list: return "list of reals";
    }
    return "?";
}

static std::string number_text(double x) {
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    // Whole numbers in full: an int bound reads 2147483647, not 2.14748e+09.
    if (x == std::floor(x) && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
    std::ostringstream s;
    s << x;
    return s.str();
}

std::string ParamSpec::range_text() const {
    if (std::isinf(min) && std::isinf(max)) return "";
    // Appended piecewise: the one-expression form trips GCC 12's bogus -Wrestrict at -O3.
    std::string s = min_open || std::isinf(min) ? "(" : "[";
    s += number_text(min);
    s += ", ";
    s += number_text(max);
    s += max_open || std::isinf(max) ? ")" : "]";
    return s;
}

static ParamList& add(ParamList& l, std::vector<ParamSpec>& specs, const std::string& name, ParamType t,
                      const std::string& unit, const std::string& doc) {
    for (const auto& s : specs)
        if (s.name == name) throw Error("parameter '" + name + "' is declared twice");
    ParamSpec s;
    s.name = name;
    s.type = t;
    s.unit = unit;
    s.doc = doc;
    specs.push_back(std::move(s));
    return l;
}

ParamList& ParamList::real(const std::string& n, const std::string& u, const std::string& d) {
    return add(*this, specs_, n, ParamType::real, u, d);
}
ParamList& ParamList::integer(const std::string& n, const std::string& u, const std::string& d) {
    return add(*this, specs_, n, ParamType::integer, u, d);
}
ParamList& ParamList::boolean(const std::string& n, const std::string& d) {
    return add(*this, specs_, n, ParamType::boolean, "", d);
}
ParamList& ParamList::string(const std::string& n, const std::string& d) {
    return add(*this, specs_, n, ParamType::string, "", d);
}
ParamList& ParamList::real_list(const std::string& n, const std::string& u, const std::string& d) {
    return add(*this, specs_, n, ParamType::real_list, u, d);
}

ParamSpec& ParamList::last() {
    if (specs_.empty()) throw Error("ParamList: a modifier was used before any parameter");
    return specs_.back();
}

ParamList& ParamList::fallback(ParamValue v) {
    ParamSpec& s = last();
    // Accept an int literal for a real parameter: `fallback(1)` means 1.0.
    if (s.type == ParamType::real && std::holds_alternative<std::int64_t>(v))
        v = static_cast<double>(std::get<std::int64_t>(v));
    s.default_value = std::move(v);
    return *this;
}
ParamList& ParamList::range(double lo, double hi, bool hi_open, bool lo_open) {
    ParamSpec& s = last();
    s.min = lo;
    s.max = hi;
    s.min_open = lo_open;
    s.max_open = hi_open;
    return *this;
}
ParamList& ParamList::positive() { return range(0.0, INFINITY, true, true); }
ParamList& ParamList::non_negative() { return range(0.0, INFINITY, true, false); }
ParamList& ParamList::at_least(double lo) { return range(lo, INFINITY, true, false); }
ParamList& ParamList::one_of(std::vector<std::string> c) {
    last().choices = std::move(c);
    return *this;
}

const ParamSpec* ParamList::find(const std::string& name) const {
    for (const auto& s : specs_)
        if (s.name == name) return &s;
    return nullptr;
}

const ParamValue& ParamValues::get(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) throw Error("internal: parameter '" + name + "' was not declared or not set");
    return it->second;
}

template <class T>
static const T& typed(const ParamValue& v, const std::string& name, const char* want) {
    if (const T* p = std::get_if<T>(&v)) return *p;
    throw Error("internal: parameter '" + name + "' is not a " + want);
}

double ParamValues::real(const std::string& n) const {
    const ParamValue& v = get(n);
    if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
    return typed<double>(v, n, "real");
}
std::int64_t ParamValues::integer(const std::string& n) const { return typed<std::int64_t>(get(n), n, "integer"); }
bool ParamValues::boolean(const std::string& n) const { return typed<bool>(get(n), n, "boolean"); }
const std::string& ParamValues::string(const std::string& n) const { return typed<std::string>(get(n), n, "string"); }
const std::vector<double>& ParamValues::real_list(const std::string& n) const {
    return typed<std::vector<double>>(get(n), n, "list of reals");
}

}  // namespace vfsim
