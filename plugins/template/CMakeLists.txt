# An out-of-tree vfsim plugin: one material law, built against an installed vfsim.
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/vfsim/prefix
#   cmake --build build && ctest --test-dir build --output-on-failure
#
# find_package(vfsim) brings vfsim::kernel, vfsim::vfsim, vfsim_add_plugin() (hidden
# visibility, the version script exporting only vfsim_plugin, the kernel's build checks)
# and vfsim_add_conformance_test(). Without -DCMAKE_BUILD_TYPE the kernel's build type is used.
cmake_minimum_required(VERSION 3.25)
project(vfsim_template_plugin VERSION 1.0.0 LANGUAGES CXX)

find_package(vfsim 0.1 CONFIG REQUIRED)

# libvfsim_template_neohookean.so (the libvfsim_ prefix lets folder loading find it)
vfsim_add_plugin(vfsim_template_neohookean SOURCES plugin.cpp neo_hookean.cpp)
target_compile_options(vfsim_template_neohookean PRIVATE -Wall -Wextra -Wpedantic -Werror)

enable_testing()
# 1. the conformance suite on the plugin
vfsim_add_conformance_test(vfsim_template_neohookean)
# 2. a deck that uses it: a soft block on a rigid floor, pushed by a dead traction in the
#    static phase and then released. The plugin is found through VFSIM_PLUGIN_PATH.
add_test(NAME template_deck_runs
  COMMAND $<TARGET_FILE:vfsim::vfsim> run ${CMAKE_CURRENT_SOURCE_DIR}/example.toml
          -o ${CMAKE_CURRENT_BINARY_DIR}/example_run --quiet)
set_tests_properties(template_deck_runs PROPERTIES
  ENVIRONMENT "VFSIM_PLUGIN_PATH=$<TARGET_FILE_DIR:vfsim_template_neohookean>")
