// Markdown from the parameter declarations and the section table (see describe.hpp).
#include "docs/describe.hpp"

#include <iostream>
#include <sstream>

#include <vfsim/error.hpp>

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

namespace {
const char* const table_head = "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";

/// The rows of the declared parameters (without the table head).
std::string param_rows(const ParamList& p) {
    std::ostringstream s;
    for (const ParamSpec& ps : p.specs()) {
        std::string allowed = ps.range_text();
        for (size_t i = 0; i < ps.choices.size(); ++i) allowed += (i ? ", " : "") + ("\"" + ps.choices[i] + "\"");
        s << "| `" << ps.name << "` | " << to_string(ps.type) << " | " << (ps.unit.empty() ? "–" : ps.unit) << " | "
          << (ps.required() ? "required" : value_text(*ps.default_value)) << " | "
          << (allowed.empty() ? "any" : allowed) << " | " << ps.doc << " |\n";
    }
    return s.str();
}

std::string type_names(const Registry& r, Kind k) {
    std::string names;
    for (const std::string& n : r.names(k)) names += (names.empty() ? "\"" : ", \"") + n + "\"";
    return names.empty() ? "none is loaded" : names;
}
}  // namespace

std::string params_markdown(const ParamList& p) { return table_head + param_rows(p); }

std::string section_markdown(const Section& sec, const Registry& registry) {
    std::ostringstream s;
    s << "## `" << sec.heading() << "` (kernel section)\n\n" << sec.doc;
    if (sec.required) s << " (required)";
    s << "\n\n";
    if (sec.content == SectionContent::values) {
        s << "Any key: a named value (number, string, boolean or array), referenced as \"${name}\".\n";
        return s.str();
    }
    s << table_head;
    if (sec.content == SectionContent::plugin)
        s << "| `type` | string | – | required | " << type_names(registry, *sec.plugin_kind) << " | the "
          << to_string(*sec.plugin_kind) << " plugin; its own keys follow (`vfsim describe TYPE`) |\n";
    s << param_rows(sec.params);
    for (const SubTable& t : sec.sub_tables)
        s << "| `" << t.key << "` | " << to_string(t.kind) << " table | – | " << (t.required ? "required" : "–")
          << " | `type` = " << type_names(registry, t.kind) << " | " << t.doc << " |\n";
    for (const StringListKey& l : sec.string_lists)
        s << "| `" << l.name << "` | list of strings | – | – | any | " << l.doc << " |\n";
    return s.str();
}

std::string describe_markdown(const TypeEntry& e) {
    std::ostringstream s;
    s << "## `" << e.name << "` (" << to_string(e.kind) << ")\n\n"
      << e.summary << "\n\nLibrary: `" << e.library << "`\n\n"
      << params_markdown(e.params);
    // A plugin section's own keys (a [flow]'s facets, a [contact]'s plane) belong in its table too.
    for (const Section& sec : deck_sections())
        if (sec.content == SectionContent::plugin && sec.plugin_kind == e.kind && !sec.params.specs().empty())
            s << "\nKeys of the `" << sec.heading() << "` block itself (kernel):\n\n" << params_markdown(sec.params);
    if (!e.example.empty()) {
        s << "\nExample values (used by `vfsim conform`):";
        for (const auto& [name, value] : e.example) s << " `" << name << " = " << value_text(value) << "`";
        s << "\n";
    }
    return s.str();
}

int describe_command(const PluginManager& plugins, const std::string& name) {
    const Registry& registry = plugins.registry();
    bool found = false;
    for (const Section& sec : deck_sections())
        if (name.empty() || find_section(name) == &sec) {
            std::cout << section_markdown(sec, registry) << "\n";
            found = true;
        }
    for (const TypeEntry* e : registry.entries())
        if (name.empty() || e->name == name) {
            std::cout << describe_markdown(*e) << "\n";
            found = true;
        }
    if (!found) {
        std::string types, sections;
        for (const TypeEntry* e : registry.entries()) types += (types.empty() ? "" : ", ") + e->name;
        for (const Section& sec : deck_sections()) sections += (sections.empty() ? "" : ", ") + sec.name;
        throw Error("unknown type '" + name + "'; known types: " + types + "; kernel sections: " + sections);
    }
    return 0;
}

}  // namespace vfsim
