# VFSIM_FUZZ (OFF by default) adds the libFuzzer targets fuzz_mesh and fuzz_deck of
# tests/fuzz (built with -fsanitize=fuzzer,address,undefined; see tests/fuzz/README.md).
# libFuzzer ships with clang, not with gcc, so ON requires CMAKE_CXX_COMPILER=clang++.
option(VFSIM_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang++)" OFF)
if(VFSIM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VFSIM_FUZZ=ON needs clang (libFuzzer is part of clang; the compiler is "
                      "${CMAKE_CXX_COMPILER_ID}): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
