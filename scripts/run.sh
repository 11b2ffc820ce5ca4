#!/usr/bin/env bash
# Set up, build and run the bundled default deck; results go to results/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
deck=${1:-inputs/decks/m5_swelling.toml}
./build/bin/vfsim run "$deck" -o results/default
echo "results: $(pwd)/results/default (summary.json, timeseries.csv, fields.pvd for ParaView)"
