#!/usr/bin/env bash
# Build everything (kernel, tools, vfsim, plugins, tests) with Debian's clang 14 in a separate
# Release tree, build-clang/, and run the unit and conformance tests there. The point is the
# second compiler: clang must compile the code cleanly with the project's warnings
# (-Wall -Wextra -Wpedantic -Werror), and the plugins it builds must load into the kernel it
# builds (the build fingerprint names the compiler, "clang-14", so no GCC-built plugin mixes in).
# Called by scripts/test.sh after the Release ctest; uses ccache when it is installed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
start=$(date +%s)
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
CC=clang CXX=clang++ cmake -S . -B build-clang -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
cmake --build build-clang -j"$(nproc)"
ctest --test-dir build-clang --output-on-failure -j"$(nproc)" -L '^(unit|conformance)$'
echo "test-clang.sh: clang build and tests took $(( $(date +%s) - start )) s"
