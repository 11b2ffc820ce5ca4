#!/usr/bin/env bash
# Wall time of the paper's whole 56-case study: paper_grid (35 cases) then paper_isolation
# (21 cases), each `vfsim sweep -j J` (default 2) from an empty folder, 0.5 s of phonation per
# case at Δt = 1.25e-5 s. Prints each sweep's wall time, the total, and the sum, mean and
# maximum of the cases' own wall times (timing.json). Peak memory per case: bench/run_bench.py.
# A benchmark, not a test: run it on an idle machine.
#
#   bash bench/run_study.sh [OUT_DIR] [J]      (default OUT_DIR: /tmp/vfsim-study-bench)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-/tmp/vfsim-study-bench}
jobs=${2:-2}
vfsim=build/bin/vfsim
rm -rf "$out"
elapsed() { awk -v a="$1" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }'; }
total_start=$EPOCHREALTIME
for study in paper_grid paper_isolation; do
  start=$EPOCHREALTIME
  "$vfsim" sweep "inputs/studies/$study.toml" -o "$out/$study" -j "$jobs" 2> "$out.$study.log" || {
    echo "run_study.sh: the $study sweep failed; see $out.$study.log" >&2; exit 1; }
  printf '%-16s %3d cases  %7.1f s wall (-j %s)\n' "$study" \
    "$(ls "$out/$study/cases" | wc -l)" "$(elapsed "$start")" "$jobs"
done
printf '%-16s %3d cases  %7.1f s wall\n' "both" "$(( $(ls "$out/paper_grid/cases" | wc -l) + $(ls "$out/paper_isolation/cases" | wc -l) ))" \
  "$(elapsed "$total_start")"
python3 - "$out" <<'PY'
import glob, json, sys
w = [json.load(open(f))["wall_time_s"] for f in glob.glob(sys.argv[1] + "/*/cases/*/timing.json")]
print(f"cases' own wall time: sum {sum(w):.1f} s, mean {sum(w) / len(w):.2f} s, max {max(w):.2f} s over {len(w)} cases")
PY
