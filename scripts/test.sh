#!/usr/bin/env bash
# Set up, build and run the whole test suite (unit, conformance, CLI, validation).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
