#include "docs/describe.hpp"

#include <sstream>

namespace vfsim {

static std::string value_text(const ParamValue& v) {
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
                for (size_t i = 0; i < x.size(); ++i) s << (i ? ", " : "") << x[i];
                s << ']';
            } else
                s << x;
        },
        v);
    return s.str();
}

std::string params_markdown(const ParamList& p) {
    std::ostringstream s;
    s << "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
    for (const ParamSpec& ps : p.specs()) {
        std::string allowed = ps.range_text();
        for (size_t i = 0; i < ps.choices.size(); ++i) allowed += (i ? ", " : "") + ("\"" + ps.choices[i] + "\"");
        s << "| `" << ps.name << "` | " << to_string(ps.type) << " | " << (ps.unit.empty() ? "–" : ps.unit) << " | "
          << (ps.required() ? "required" : value_text(*ps.default_value)) << " | " << (allowed.empty() ? "any" : allowed)
          << " | " << ps.doc << " |\n";
    }
    return s.str();
}

std::string describe_markdown(const TypeEntry& e) {
    std::ostringstream s;
    s << "## `" << e.name << "` (" << to_string(e.kind) << ")\n\n" << e.summary << "\n\nLibrary: `" << e.library
      << "`\n\n" << params_markdown(e.params);
    if (!e.example.empty()) {
        s << "\nExample values (used by `vfsim conform`):";
        for (const auto& [name, value] : e.example) s << " `" << name << " = " << value_text(value) << "`";
        s << "\n";
    }
    return s.str();
}

}  // namespace vfsim
