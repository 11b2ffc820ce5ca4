#pragma once
// Parameter declarations of the kernel's own deck sections. They use the same ParamList as
// the plugins, so the same validation, `vfsim describe` output and messages apply.
#include <string>
#include <vector>

#include <vfsim/params.hpp>

namespace vfsim::sections {

ParamList mesh();        ///< [mesh]
ParamList time();        ///< [time]
ParamList newmark();     ///< [newmark]
ParamList newton();      ///< [newton]
ParamList statics();     ///< [static]
ParamList dirichlet();   ///< [[dirichlet]]
ParamList region();      ///< [[region]] (besides the material/viscosity tables)
ParamList surface();     ///< [[surface]] (besides the law table)
ParamList traction();    ///< [[traction]]
ParamList flow();        ///< [flow] / [[flow]] (besides the coupling's own keys)
ParamList contact();     ///< [contact] / [[contact]] (besides the law's own keys)
ParamList model();       ///< [model]
ParamList output();      ///< [output]
ParamList failure();     ///< [failure]
/// Keys allowed at the top level of a deck.
const std::vector<std::string>& top_level_keys();

}  // namespace vfsim::sections
