#!/usr/bin/env bash
# Set up, build and run the whole test suite (unit, conformance, CLI, validation), then build
# the "sanitize" preset (Debug, ASan + UBSan, build-sanitize/) and run the unit, cli,
# conformance, robustness and fuzz-corpus tests again under the sanitizers. The physics and
# validation runs are left out of the sanitized pass: they are long whole simulations that
# would take several times longer under ASan in Debug and add no input handling that the
# selected tests do not already exercise (tests/sanitize/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"

# The preset's compiler flags are in CMakePresets.json; its test preset sets ASAN_OPTIONS
# (detect_leaks=1), LSAN_OPTIONS (tests/sanitize/lsan.supp) and UBSAN_OPTIONS.
start=$(date +%s)
cmake --preset sanitize
cmake --build --preset sanitize -j"$(nproc)"
ctest --preset sanitize -j"$(nproc)"
echo "test.sh: sanitized build and tests took $(( $(date +%s) - start )) s"
