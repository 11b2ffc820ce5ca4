#pragma once
// `vfsim schema [-o FILE]`: a JSON Schema (draft 2020-12) of the input deck, generated from the
// same declarations that validate decks (design.md §5): every section of the kernel's section
// table (kernel/src/input/sections.hpp), and for every plugin table a oneOf over the registered types
// of its kind, discriminated by `type` (a const), with the declared parameters as properties
// (number/integer with minimum, maximum and their exclusive forms, boolean, string with enum,
// array of numbers), the required keys and additionalProperties false. A "${name}" reference
// to [params] is a string matching ^\$\{[A-Za-z_][A-Za-z0-9_]*\}$ and is allowed wherever a
// typed value is. A deck converted to JSON (e.g. with Python's tomllib) validates against it.
#include <string>

#include <vfsim/registry.hpp>

namespace vfsim {

/// The schema as JSON text (2-space indentation, trailing newline).
std::string deck_schema_json(const Registry& registry);

/// `vfsim schema [-o FILE]`; argv holds the arguments after "schema". Loads the default plugin
/// folders (and VFSIM_PLUGIN_PATH) first, so every type that a deck could name is described.
int schema_command(int argc, char** argv);

}  // namespace vfsim
