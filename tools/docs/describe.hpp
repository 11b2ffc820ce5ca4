#pragma once
// `vfsim describe [NAME]`: Markdown documentation generated from the declarations — a plugin
// type's ParamList (registry) and a kernel section's entry in the deck's section table
// (kernel/src/input/sections.hpp).
#include <string>

#include <vfsim/registry.hpp>

#include "input/sections.hpp"
#include "plugins/loader.hpp"

namespace vfsim {

/// "| key | type | unit | default | allowed | meaning |" table of a parameter list.
std::string params_markdown(const ParamList& p);
/// Heading, summary, library and parameter table of one registered type.
std::string describe_markdown(const TypeEntry& e);
/// Heading, doc and the table of every key of one kernel section: its declared parameters,
/// its plugin sub-tables, its string lists and, for a plugin section, `type` with the
/// registered types of its kind (taken from `registry`).
std::string section_markdown(const Section& s, const Registry& registry);

/// `vfsim describe [NAME]`: NAME is a plugin type or a kernel section ("time", "[time]",
/// "[[region]]"); without NAME, every kernel section and then every plugin type. Prints to
/// stdout and returns 0; throws vfsim::Error for an unknown NAME, listing the valid ones.
int describe_command(const PluginManager& plugins, const std::string& name);

}  // namespace vfsim
