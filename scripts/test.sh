#!/usr/bin/env bash
# Set up, check the source format (scripts/check-format.sh), build and run the whole test suite (unit, conformance, CLI, sweep and MPI, plot, SDK,
# robustness, physics and validation), then the unit and conformance tests again in a clang 14
# build (scripts/test-clang.sh), then the sanitizer pass: the unit, CLI, conformance and
# bad-input tests again in an ASan + UBSan build (scripts/test-sanitize.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/check-format.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
bash scripts/test-clang.sh
bash scripts/test-sanitize.sh
