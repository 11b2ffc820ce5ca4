#!/usr/bin/env bash
# Build the "sanitize" preset (Debug, ASan + UBSan, build-sanitize/) and run the unit, cli,
# conformance, robustness and fuzz-corpus tests under it. The physics and validation runs are
# left out: they are long whole simulations that add no input handling the selected tests do not
# already exercise. The preset's test settings set ASAN_OPTIONS
# (detect_leaks=1), LSAN_OPTIONS (tests/sanitize/lsan.supp) and UBSAN_OPTIONS.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
start=$(date +%s)
cmake --preset sanitize
cmake --build --preset sanitize -j"$(nproc)"
ctest --preset sanitize -j"$(nproc)"
echo "test-sanitize.sh: sanitized build and tests took $(( $(date +%s) - start )) s"
