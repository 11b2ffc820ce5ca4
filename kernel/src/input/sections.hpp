#pragma once
// Every section a deck may have, declared once, in one table (design.md §5 for the kernel's own
// keys). Per section: its name, whether it is one table `[name]` or an array of tables
// `[[name]]`, its keys as a ParamList (the same builder plugins use, so the same validation and
// messages apply), its one-line doc, the plugin tables it holds (a region's `material` and
// `viscosity`, a surface's `law`) and whether it is itself a plugin table (`[flow]`, `[contact]`,
// `[[postprocess]]` take `type = "..."` plus the plugin's own keys).
//
// Readers, and nothing else lists sections, keys or defaults: the deck validation (the
// unknown-section check and each section's key check in run/simulation.cpp, [plugins] in
// load_deck_plugins), `vfsim describe` and `vfsim schema` (tools/docs), the CLI's help and the
// deck fuzz harness. tests/sections checks that they all see the same sections, keys and
// defaults.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <vfsim/params.hpp>
#include <vfsim/registry.hpp>

namespace vfsim {

/// How a section is written in a deck.
enum class SectionShape {
    table,  ///< `[name]`: one table
    array,  ///< `[[name]]`: an array of tables (one plain table is accepted as an array of one)
};

/// What a section's keys are.
enum class SectionContent {
    keys,       ///< the declared `params` (and `sub_tables`)
    plugin,     ///< `type = "..."` names a plugin of `plugin_kind`; its keys join the declared `params`
    values,     ///< [params]: free-form named values, any key (referenced as "${name}")
    libraries,  ///< [plugins]: the `string_lists` keys, read before validation to load libraries
};

/// A plugin table inside a section entry, e.g. `material = { type = "linear_elastic", ... }`.
struct SubTable {
    std::string key;  ///< "material"
    Kind kind;        ///< the kind of plugin its `type` names
    bool required;    ///< the entry must have it
    std::string doc;  ///< one line
};

/// A key whose value is an array of strings ([plugins] only; ParamList has no such type).
struct StringListKey {
    std::string name;
    std::string doc;  ///< one line
};

/// One deck section (see the file comment).
struct Section {
    std::string name;  ///< the deck's top-level key: "mesh", "region"
    SectionShape shape = SectionShape::table;
    SectionContent content = SectionContent::keys;
    std::string doc;        ///< one line
    bool required = false;  ///< a deck without it is refused
    ParamList params;       ///< the keys the kernel reads (a plugin section's besides the plugin's)
    std::vector<SubTable> sub_tables;
    std::optional<Kind> plugin_kind;  ///< the kind of a plugin section (content == plugin)
    std::vector<StringListKey> string_lists;

    /// "[mesh]" or "[[region]]".
    std::string heading() const;
    /// Every key the kernel itself knows in one entry: the declared params, the sub-tables, the
    /// string lists and, for a plugin section, "type" (the plugin's own keys are not included).
    std::vector<std::string> own_keys() const;
};

/// The table: every section, in the order `vfsim describe` and `vfsim schema` list them.
const std::vector<Section>& deck_sections();

/// The section named `name`, given bare ("time") or as its heading ("[time]", "[[region]]");
/// nullptr if there is none.
const Section* find_section(std::string_view name);

/// The section `name` (bare); throws vfsim::Error "internal: ..." if the table has none, which
/// is a kernel bug, not an input error.
const Section& deck_section(std::string_view name);

/// The top-level keys a deck may have: the section names in table order.
std::vector<std::string> section_names();

}  // namespace vfsim
