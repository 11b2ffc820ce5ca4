// Parameter sets drawn from the declared ranges (the rules are in spread.hpp).
#include "conform/spread.hpp"

#include <cmath>
#include <sstream>

namespace vfsim::conform {

namespace {

bool inside(const ParamSpec& s, double x) {
    const bool above = s.min_open ? x > s.min : x >= s.min;
    const bool below = s.max_open ? x < s.max : x <= s.max;
    return std::isfinite(x) && above && below;
}

bool drawn(const ParamSpec& s) {
    return (s.type == ParamType::real) || (s.type == ParamType::string && s.choices.size() > 1);
}

/// One draw of a real parameter around x0 (or over its finite range).
double draw_real(const ParamSpec& s, double x0, std::mt19937_64& g) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    if (std::isfinite(s.min) && std::isfinite(s.max)) {
        const double w = s.max - s.min;
        return s.min + w / 20 + (0.5 * (u(g) + 1.0)) * 0.9 * w;
    }
    for (int attempt = 0; attempt < 64; ++attempt) {
        const double x = x0 != 0 ? x0 * std::exp2(u(g)) : u(g);
        if (inside(s, x)) return x;
    }
    return x0;  // a range too narrow for the spread around x0: keep the example value
}

}  // namespace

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

bool has_spread(const TypeEntry& e) {
    for (const ParamSpec& s : e.params.specs())
        if (drawn(s)) return true;
    return false;
}

std::vector<ParameterSet> parameter_spread(const TypeEntry& e, const ParamValues& base, int count, std::mt19937_64& g) {
    std::vector<ParameterSet> out;
    for (int k = 0; k < count; ++k) {
        ParameterSet set{base, {}};
        for (const ParamSpec& s : e.params.specs()) {
            if (!drawn(s) || !base.has(s.name)) continue;
            if (s.type == ParamType::real) {
                set.values.set(s.name, draw_real(s, base.real(s.name), g));
            } else {
                std::uniform_int_distribution<std::size_t> pick(0, s.choices.size() - 1);
                set.values.set(s.name, s.choices[pick(g)]);
            }
            set.text += (set.text.empty() ? "" : ", ") + s.name + " = " + value_text(set.values.all().at(s.name));
        }
        out.push_back(std::move(set));
    }
    return out;
}

}  // namespace vfsim::conform
