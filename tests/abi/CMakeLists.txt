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

# libvfsim_abi_avx2_membrane.so: the epithelium membrane built with -mavx2 -mfma, loaded by
# test_isa_abi into this kernel (built without): the SDK's types must not depend on the ISA.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mavx2 -mfma" VFSIM_HAVE_MAVX2)
if(VFSIM_HAVE_MAVX2 AND BUILD_TESTING)
  set(membrane ${CMAKE_SOURCE_DIR}/materials/epithelium_membrane)
  vfsim_add_plugin(vfsim_abi_avx2_membrane SOURCES ${membrane}/plugin.cpp ${membrane}/epithelium_membrane.cpp
                   OUTPUT_DIRECTORY ${VFSIM_ABI_TEST_DIR})
  target_compile_options(vfsim_abi_avx2_membrane PRIVATE -mavx2 -mfma)
  vfsim_add_test(test_isa_abi SOURCES test_isa_abi.cpp ${membrane}/epithelium_membrane.cpp
                 LIBS vfsim_kernel_internal)
  target_compile_definitions(test_isa_abi PRIVATE
    VFSIM_AVX2_PLUGIN="${VFSIM_ABI_TEST_DIR}/libvfsim_abi_avx2_membrane.so")
  add_dependencies(test_isa_abi vfsim_abi_avx2_membrane)
endif()

# The same membrane with libstdc++'s debug mode (-D_GLIBCXX_DEBUG changes the layout and the
# mangled names of the std containers that cross the ABI; the library does not even link with
# --no-undefined against this kernel, so it is linked as an outside build would have been): the
# kernel must refuse it at load time by its fingerprint, naming both, and never run it.
set(membrane ${CMAKE_SOURCE_DIR}/materials/epithelium_membrane)
add_library(vfsim_abi_glibcxx_debug_membrane MODULE ${membrane}/plugin.cpp ${membrane}/epithelium_membrane.cpp)
target_link_libraries(vfsim_abi_glibcxx_debug_membrane PRIVATE vfsim::kernel)
target_compile_definitions(vfsim_abi_glibcxx_debug_membrane PRIVATE _GLIBCXX_DEBUG)
set_target_properties(vfsim_abi_glibcxx_debug_membrane PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${VFSIM_ABI_TEST_DIR})
target_link_options(vfsim_abi_glibcxx_debug_membrane PRIVATE "-Wl,--version-script=${CMAKE_SOURCE_DIR}/cmake/plugin_exports.map")
if(BUILD_TESTING)
  add_test(NAME abi_glibcxx_debug_refused
    COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/conformance/run_conform.py $<TARGET_FILE:vfsim>
            --expect-refused "glibcxx-debug" --expect-refused "rebuild the plugin"
            --lib $<TARGET_FILE:vfsim_abi_glibcxx_debug_membrane>)
  set_tests_properties(abi_glibcxx_debug_refused PROPERTIES LABELS "conformance;cli" TIMEOUT 120)
endif()
