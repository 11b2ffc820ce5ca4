#!/usr/bin/env bash
# Build the "sanitize" preset (Debug, ASan + UBSan, build-sanitize/) and run the unit, cli,
# conformance and bad-input (robustness_bad_values, fuzz_corpus) tests under it. The physics,
# validation and long robustness runs (robustness_runtime_*, whole M5 simulations that time
# out under ASan in Debug) are left out: they add no input handling the selected tests do not
# already exercise. The preset's test settings set ASAN_OPTIONS (detect_leaks=1) and
# UBSAN_OPTIONS (halt_on_error=1). No LeakSanitizer suppression is needed: runs that dlopen
# every plugin through Boost.DLL report no leak at all, so none is hidden.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
start=$(date +%s)
cmake --preset sanitize
cmake --build --preset sanitize -j"$(nproc)"
ctest --preset sanitize -j"$(nproc)"
echo "test-sanitize.sh: sanitized build and tests took $(( $(date +%s) - start )) s"
