#!/usr/bin/env bash
# Set up, build and run the whole test suite (unit, conformance, CLI, sweep, plot, SDK,
# robustness, physics and validation). The sanitizer pass (ASan + UBSan, the "sanitize" preset)
# is scripts/test-sanitize.sh; it is not yet part of this command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
