# Deliberately broken plugin libraries for the CLI tests (tests/cli). They are built into
# ${CMAKE_BINARY_DIR}/tests/abi, NOT the default plugin folder, and are loaded only by decks
# that name them in [plugins] load = [...].
set(VFSIM_ABI_TEST_DIR ${CMAKE_BINARY_DIR}/tests/abi)

# libvfsim_abi_wrong_major.so: PluginInfo.abi_major = VFSIM_ABI_MAJOR + 1
vfsim_add_plugin(vfsim_abi_wrong_major SOURCES wrong_major.cpp OUTPUT_DIRECTORY ${VFSIM_ABI_TEST_DIR})
# libvfsim_abi_newer_minor.so: PluginInfo.abi_minor = VFSIM_ABI_MINOR + 1
vfsim_add_plugin(vfsim_abi_newer_minor SOURCES newer_minor.cpp OUTPUT_DIRECTORY ${VFSIM_ABI_TEST_DIR})
# libvfsim_abi_fingerprint.so: a build fingerprint that is not the kernel's
vfsim_add_plugin(vfsim_abi_fingerprint SOURCES fingerprint.cpp OUTPUT_DIRECTORY ${VFSIM_ABI_TEST_DIR})
# libvfsim_abi_duplicate.so: registers the material "linear_elastic" (clashes with the shipped one)
vfsim_add_plugin(vfsim_abi_duplicate SOURCES duplicate.cpp OUTPUT_DIRECTORY ${VFSIM_ABI_TEST_DIR})
# libvfsim_abi_twice.so: registers one material name twice
vfsim_add_plugin(vfsim_abi_twice SOURCES twice.cpp OUTPUT_DIRECTORY ${VFSIM_ABI_TEST_DIR})

# libvfsim_abi_no_entry.so: a plain MODULE library without the entry point.
add_library(vfsim_abi_no_entry MODULE no_entry.cpp)
set_target_properties(vfsim_abi_no_entry PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${VFSIM_ABI_TEST_DIR})
vfsim_warnings(vfsim_abi_no_entry)
