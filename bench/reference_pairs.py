#!/usr/bin/env python3
"""Two builds side by side on the issue-16 reference case, in alternating runs.

usage: bench/reference_pairs.py OLD_VFSIM NEW_VFSIM [PAIRS] [--set KEY=VALUE ...]

The case is tests/validation/reference_nu045.toml (the reference implementation's 296-node mesh
from ../shared, Δt = 5e-5 s, v = 1.3, m̄′ = −0.8) for 2000 steps (t_end = 0.1 s), without field
output. The builds run in turn, PAIRS times each (default 5), the order alternating per pair so a
drift of the machine hits both; printed: the median, min and max ms per step (wall time / steps),
the median assembly time per step (µs, timing.json's assembly_s / steps), Newton iterations and
factorisations per step, and the ratios of the medians. Extra arguments go to both runs (e.g.
--set 'newton.jacobian="exact"').
"""
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DECK = os.path.join(ROOT, "tests", "validation", "reference_nu045.toml")


def run(exe, out, extra):
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run([exe, "run", DECK, "-o", out, "-q", "--set", "time.t_end=0.1", "--set", "output.fields_every=0"] +
                   extra, check=True, capture_output=True)
    with open(os.path.join(out, "timing.json")) as f:
        t = json.load(f)
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    n = s["steps"]
    return {"ms": 1e3 * t["wall_time_s"] / n, "assembly_us": 1e6 * t["assembly_s"] / n,
            "iterations": s["newton_iterations_per_step_mean"], "factorisations": s.get("jacobian_factorisations", 0) / n}


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    builds = {"old": sys.argv[1], "new": sys.argv[2]}
    rest = sys.argv[3:]
    pairs = int(rest.pop(0)) if rest and rest[0].isdigit() else 5
    runs = {k: [] for k in builds}
    with tempfile.TemporaryDirectory() as tmp:
        for p in range(pairs):
            order = ("old", "new") if p % 2 == 0 else ("new", "old")
            for k in order:
                runs[k].append(run(builds[k], os.path.join(tmp, k), rest))
    med = {k: {key: statistics.median(r[key] for r in rs) for key in rs[0]} for k, rs in runs.items()}
    for k, rs in runs.items():
        ms = [r["ms"] for r in rs]
        print(f"{k} {builds[k]}: {med[k]['ms']:.3f} ms/step (min {min(ms):.3f}, max {max(ms):.3f}), assembly "
              f"{med[k]['assembly_us']:.1f} us/step, {med[k]['iterations']:.2f} it/step, "
              f"{med[k]['factorisations']:.3f} factorisations/step ({pairs} runs)")
    print(f"new/old: time per step {med['new']['ms'] / med['old']['ms']:.3f}, "
          f"assembly {med['new']['assembly_us'] / med['old']['assembly_us']:.3f}")


if __name__ == "__main__":
    main()
