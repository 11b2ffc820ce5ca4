# Fuzzing of the two readers of untrusted text: the Gmsh mesh reader and the TOML deck.
#
# The harness functions (harness.cpp) are always built, with whatever compiler configures the
# tree, into the corpus test `fuzz_corpus` (label "fuzz-corpus"): it replays every file of
# corpus/ — the seeds and every input that ever crashed a reader — so those stay fixed in CI
# without clang. With -DVFSIM_FUZZ=ON (clang++ only, see cmake/VfsimFuzz.cmake) the same
# functions are also compiled, together with the readers, into the libFuzzer targets
# fuzz_mesh and fuzz_deck (README.md).
add_library(vfsim_fuzz_harness STATIC harness.cpp)
target_link_libraries(vfsim_fuzz_harness PUBLIC vfsim_kernel_internal)
vfsim_warnings(vfsim_fuzz_harness)

add_executable(vfsim_fuzz_corpus run_corpus.cpp)
target_link_libraries(vfsim_fuzz_corpus PRIVATE vfsim_fuzz_harness)
set_target_properties(vfsim_fuzz_corpus PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
vfsim_warnings(vfsim_fuzz_corpus)
add_test(NAME fuzz_corpus COMMAND vfsim_fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
# "bad-input" selects it into the sanitized pass (scripts/test-sanitize.sh, CMakePresets.json).
set_tests_properties(fuzz_corpus PROPERTIES LABELS "fuzz-corpus;bad-input" TIMEOUT 300)

if(VFSIM_FUZZ)
  # The libFuzzer targets compile the readers and what they use themselves rather than link
  # libvfsim_kernel: only this code needs clang's coverage instrumentation and the sanitizers,
  # and the fuzz build then does not depend on the rest of the kernel compiling with clang.
  set(kernel ${CMAKE_SOURCE_DIR}/kernel/src)
  add_library(vfsim_fuzz_readers STATIC harness.cpp
    ${kernel}/mesh/gmsh_reader.cpp ${kernel}/mesh/mesh.cpp
    ${kernel}/input/deck.cpp ${kernel}/input/suggest.cpp
    ${kernel}/plugins/params.cpp ${kernel}/plugins/interfaces.cpp ${kernel}/input/sections.cpp)
  target_include_directories(vfsim_fuzz_readers PUBLIC ${CMAKE_SOURCE_DIR}/kernel/include ${kernel})
  target_link_libraries(vfsim_fuzz_readers PUBLIC Eigen3::Eigen Boost::headers tomlplusplus::tomlplusplus)
  # UBSan must not recover: undefined behaviour has to end the run for libFuzzer to keep the input.
  target_compile_options(vfsim_fuzz_readers PUBLIC -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  vfsim_warnings(vfsim_fuzz_readers)
  foreach(reader mesh deck)
    add_executable(fuzz_${reader} fuzz_${reader}.cpp)
    target_link_libraries(fuzz_${reader} PRIVATE vfsim_fuzz_readers)
    target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined)
    set_target_properties(fuzz_${reader} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    vfsim_warnings(fuzz_${reader})
  endforeach()
endif()
