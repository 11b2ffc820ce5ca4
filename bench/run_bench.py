#!/usr/bin/env python3
"""Time per step of the default deck on the three M5 meshes, with the breakdown by phase.

usage: bench/run_bench.py [--vfsim build/bin/vfsim] [--vs OTHER_VFSIM [--vs-deck DECK]] [--t-end 0.05]
                          [--jacobian exact|reuse] [--repeat 3]

For each mesh (clscale 1.0, 0.5, 0.25) it runs inputs/decks/m5_swelling.toml for t_end
seconds of phonation (Δt = 1.25e-5 s, so 0.05 s = 4000 steps), `repeat` times, and prints the
median of: ms per step, Newton iterations per step, Jacobian factorisations, the shares of
wall time in assembly, factorisation, solve, flow and output/postprocessing, and the peak
resident memory (from /usr/bin/time -v). The reference implementation's 22.3 ms per step
(physics-spec, issue notes) is quoted as a ratio.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
MESHES = ["m5_ga3_cl1.00.msh", "m5_ga3_cl0.50.msh", "m5_ga3_cl0.25.msh"]
REFERENCE_MS_PER_STEP = 22.3


def unknowns(mesh):
    with open(os.path.join(ROOT, "inputs", "m5", mesh)) as f:
        text = f.read()
    return 2 * int(text.split("$Nodes")[1].split()[0])


DEFAULT_DECK = os.path.join(ROOT, "inputs", "decks", "m5_swelling.toml")


def run_once(vfsim, mesh, t_end, jacobian, out, deck=DEFAULT_DECK):
    cmd = ["/usr/bin/time", "-v", vfsim, "run", deck,
           "-o", out, "-q", "--set", f"mesh.file=\"../m5/{mesh}\"", "--set", f"time.t_end={t_end}",
           "--set", f"newton.jacobian=\"{jacobian}\"", "--set", "output.fields_every=0"]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"benchmark run failed ({p.returncode}):\n{p.stderr}")
    rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr).group(1))
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(out, "timing.json")) as f:
        t = json.load(f)
    wall = t["wall_time_s"]
    steps = s["steps"]
    return {
        "ms_per_step": 1e3 * wall / steps,
        "iterations": s["newton_iterations_per_step_mean"],
        "factorisations": s.get("jacobian_factorisations", float("nan")),
        "assembly": t["assembly_s"] / wall,
        "factor": t["factorisation_s"] / wall,
        "solve": t["solve_s"] / wall,
        "flow": t["flow_s"] / wall,
        "output": t["output_s"] / wall,
        "rss_mb": rss_kb / 1024.0,
    }


def print_row(label, mesh, med):
    print(f"| {label}{mesh} | {unknowns(mesh)} | {med['ms_per_step']:.3f} | "
          f"{REFERENCE_MS_PER_STEP / med['ms_per_step']:.0f}x faster | {med['iterations']:.2f} | "
          f"{med['factorisations']:.0f} | {100 * med['assembly']:.0f} % | {100 * med['factor']:.0f} % | "
          f"{100 * med['solve']:.0f} % | {100 * med['flow']:.1f} % | {100 * med['output']:.0f} % | "
          f"{med['rss_mb']:.1f} |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vfsim", default=os.path.join(ROOT, "build", "bin", "vfsim"))
    ap.add_argument("--vs", metavar="OTHER_VFSIM", help="a second build (e.g. of an older commit), run in turn "
                    "with --vfsim, run for run, and compared by the ratio of the medians")
    ap.add_argument("--vs-deck", metavar="DECK", help="the deck the --vs build runs (an older build may need the "
                    "deck of its own commit); default: this tree's inputs/decks/m5_swelling.toml")
    ap.add_argument("--t-end", type=float, default=0.05)
    ap.add_argument("--jacobian", default="reuse", choices=["exact", "reuse"])
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    builds = [("", a.vfsim, DEFAULT_DECK)] + ([("vs: ", a.vs, a.vs_deck or DEFAULT_DECK)] if a.vs else [])
    print(f"default deck, dt = 1.25e-5 s, t_end = {a.t_end} s, newton.jacobian = {a.jacobian}, "
          f"median of {a.repeat} runs" + (f"; rows 'vs:' are {a.vs}, rows without are {a.vfsim}" if a.vs else ""))
    print("| mesh | unknowns | ms/step | vs reference 22.3 ms | Newton it/step | factorisations | "
          "assembly | factor | solve | flow | output | peak RSS MB |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    ratios = []
    with tempfile.TemporaryDirectory() as tmp:
        for mesh in MESHES:
            runs = {label: [] for label, _, _ in builds}
            for k in range(a.repeat):  # alternate the builds so a drift of the machine hits both
                for label, exe, deck in builds:
                    runs[label].append(run_once(exe, mesh, a.t_end, a.jacobian, os.path.join(tmp, f"{mesh}-{k}"), deck))
            med = {label: {key: statistics.median(r[key] for r in rs) for key in rs[0]} for label, rs in runs.items()}
            for label, _, _ in builds:
                print_row(label, mesh, med[label])
            if a.vs:
                ratios.append((mesh, med["vs: "]["ms_per_step"] / med[""]["ms_per_step"]))
    for mesh, r in ratios:
        print(f"{mesh}: the --vs build takes {r:.2f}x the time per step of --vfsim")


if __name__ == "__main__":
    main()
