// A well-formed plugin that registers the material "linear_elastic", which the shipped
// libvfsim_linear_elastic.so already provides: the error must name both libraries.
#include "abi_test_plugin.hpp"

namespace {
void register_all(vfsim::Registry& r) { vfsim_abi_test::add_dummy_material(r, "linear_elastic"); }
}  // namespace

VFSIM_PLUGIN("abi_duplicate", "0.0.0-test", register_all)
