cmake_minimum_required(VERSION 3.25)
project(vfsim VERSION 0.1.0 DESCRIPTION "Plugin-based FE framework for vocal-fold mechanics" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # compile_commands.json for clangd and clang-tidy
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# Everything lands in build/{bin,lib}: the executable finds the plugins at ../lib/vfsim/plugins,
# the same relative place as in an installed prefix.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(VFSIM_PLUGIN_SUBDIR lib/vfsim/plugins)
set(VFSIM_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/${VFSIM_PLUGIN_SUBDIR})

# The version `vfsim --version`, run.log and summary.json report: the project version and, when
# the source is a git checkout, `git describe` at build time (kernel/CMakeLists.txt).
find_package(Git QUIET)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(tomlplusplus 3 REQUIRED)
find_package(KLU REQUIRED)
find_package(Catch2 2 REQUIRED)

include(VfsimWarnings)
include(VfsimPlugin)

include(CTest)
include(VfsimTesting)
include(VfsimFuzz)  # option VFSIM_FUZZ: libFuzzer targets of tests/fuzz (clang only)

# The layers, bottom up: the kernel library (FE core, plugin system, deck, writers, the run of
# one simulation), the tools on top of it (tools/), the vfsim executable (app/), the plugins.
add_subdirectory(kernel)
add_subdirectory(tools)
add_subdirectory(app)
add_library(vfsim_catch_main STATIC tests/support/catch_main.cpp)
target_link_libraries(vfsim_catch_main PUBLIC Catch2::Catch2)
add_subdirectory(materials)
add_subdirectory(flows)
add_subdirectory(contacts)
add_subdirectory(plugins)
include(VfsimInstallDocs)  # law READMEs, the plugin template and its example deck in the install
add_subdirectory(bench)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
