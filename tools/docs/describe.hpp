#pragma once
// Markdown documentation generated from parameter declarations (`vfsim describe`).
#include <string>

#include <vfsim/registry.hpp>

namespace vfsim {

/// "| key | type | unit | default | range | meaning |" table of a parameter list.
std::string params_markdown(const ParamList& p);
/// Heading, summary, library and parameter table of one registered type.
std::string describe_markdown(const TypeEntry& e);

}  // namespace vfsim
