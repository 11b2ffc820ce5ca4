#!/usr/bin/env python3
"""Time per step of the default deck on the three M5 meshes, with the breakdown by phase and
the ratio to the floor kernel.

usage: bench/run_bench.py [--vfsim build/bin/vfsim] [--vs OTHER_VFSIM [--vs-deck DECK]] [--t-end 0.05]
                          [--jacobian exact|reuse] [--repeat 3] [--cases m5,reference,3d,tract]
                          [--set KEY=VALUE ...] [--vs-set KEY=VALUE ...] [--floor build/bench/bench_floor_kernel]

For each mesh (clscale 1.0, 0.5, 0.25) it runs inputs/decks/m5_swelling.toml for t_end
seconds of phonation (Δt = 1.25e-5 s, so 0.05 s = 4000 steps), `repeat` times, and prints the
median of: ms per step, Newton iterations per step, Jacobian factorisations, the shares of
wall time in assembly, factorisation, solve, flow and output/postprocessing, and the peak
resident memory (from /usr/bin/time -v). The reference implementation's 22.3 ms per step
(physics-spec, issue notes) is quoted as a ratio. Case `reference` is the validation deck
(tests/validation/reference_nu045.toml: the reference code's 296-node mesh, Δt = 5e-5 s) for
t_end (0.1 s = 2000 steps), `3d` the 3D deck on its coarse mesh (t_end/10), `tract` the default
deck, the tract deck one-way (its tract and sound computed from the glottal flow, the fold
unloaded by it, so its motion is the default deck's bit for bit: what the tract itself costs)
and the tract deck as shipped (coupled: the fold's own, different motion), for 10 t_end (the
decks' 0.5 s), with their ratios to the default deck. The ms per step are
the time steps' loop alone: timing.json steps_s, without the static solve, the set-up and the
final postprocessing and files (one-off costs of a run, which on the coarse mesh would add
several percent to a 4000-step run). A build without steps_s (older commits) is measured as
wall time minus the static solve (its static_s, or the wall time of a t_end = 0 run); with --vs
both builds are measured that way unless both write steps_s, so that they are measured alike.

Floor: bench_floor_kernel (bench/floor_kernel.cpp) times a lean kernel on the case's mesh; with
a build's own counts per step (it solves, f factorisations) its floor is
    floor = (it + 1)·residual + f·(residual+J − residual + refactor) + it·solve
and the table shows it and the ratio ms per step / floor. Flow and postprocessing are not in
the floor (they are in vfsim's time).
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
REFERENCE_DECK = os.path.join(ROOT, "tests", "validation", "reference_nu045.toml")
DECK_3D = os.path.join(ROOT, "inputs", "decks", "m5_3d_swelling.toml")
TRACT_DECK = os.path.join(ROOT, "inputs", "decks", "m5_swelling_tract.toml")
# The tract deck with the flow's p_sup back to the constant: the tract and the sound are
# computed from the glottal flow as before, but do not load the fold, whose motion is then the
# default deck's bit for bit (what the tract itself costs).
ONE_WAY = ['flow.0.p_sup_from=""', 'flow.0.p_sup_impedance_from=""']


def case_list(names, t_end):
    """(label, deck, --set list, t_end) of each case."""
    out = []
    for name in names:
        if name == "m5":
            out += [(mesh, DEFAULT_DECK, [f"mesh.file=\"../m5/{mesh}\""], t_end) for mesh in MESHES]
        elif name == "reference":
            out.append(("reference (296 nodes, dt 5e-5)", REFERENCE_DECK, [], 2 * t_end))
        elif name == "3d":
            out.append(("3D m5_ga3_3d_nz15_cl0.75.msh", DECK_3D, [], t_end / 10))
        elif name == "tract":
            # The decks' own 0.5 s (10 t_end): the coupled fold settles into its own motion.
            out += [("default deck (clscale 0.5)", DEFAULT_DECK, [], 10 * t_end),
                    ("tract deck, one-way (the tract does not load the fold)", TRACT_DECK, ONE_WAY, 10 * t_end),
                    ("tract deck, coupled (as shipped)", TRACT_DECK, [], 10 * t_end)]
        else:
            sys.exit(f"unknown case '{name}' (m5, reference, 3d, tract)")
    return out


def floor_figures(floor, deck, sets):
    cmd = [floor, deck, "--json"] + [x for kv in sets for x in ("--set", kv)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"floor kernel failed ({p.returncode}):\n{p.stdout}{p.stderr}")
    return json.loads(p.stdout.strip().splitlines()[-1])


def floor_ms_per_step(f, iterations, factorisations_per_step):
    """The floor kernel's ms per step for the given solves and factorisations per step."""
    us = ((iterations + 1) * f["residual_us"] + iterations * f["solve_us"]
          + factorisations_per_step * (f["residual_jacobian_us"] - f["residual_us"] + f["refactor_us"]))
    return 1e-3 * us


PHASES = [("assembly", "assembly_s"), ("factor", "factorisation_s"), ("solve", "solve_s"), ("flow", "flow_s"),
          ("output", "output_s")]  # the shares in the table, and their timing.json keys
STATIC_S = {}  # (build, deck, sets) → static solve seconds of a build without timing.json static_s
SAME_STATIC_ESTIMATE = False  # set with --vs: every build's static time from a t_end = 0 run


def run_once(vfsim, sets, t_end, jacobian, out, deck=DEFAULT_DECK):
    cmd = ["/usr/bin/time", "-v", vfsim, "run", deck, "-o", out, "-q", "--set", f"time.t_end={t_end}",
           "--set", f"newton.jacobian=\"{jacobian}\"", "--set", "output.fields_every=0"]
    cmd += [x for kv in sets for x in ("--set", kv)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"benchmark run failed ({p.returncode}):\n{p.stderr}")
    rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr).group(1))
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(out, "timing.json")) as f:
        t = json.load(f)
    if ("static_s" not in t or SAME_STATIC_ESTIMATE) and t_end > 0:
        # An older build (or any build when two are compared, so both are measured alike): its
        # static solve timed alone, by a run with t_end = 0.
        key = (vfsim, deck, tuple(sets))
        if key not in STATIC_S:
            STATIC_S[key] = run_once(vfsim, sets, 0.0, jacobian, out + "-static", deck)["wall_s"]
        t["static_s"] = STATIC_S[key]
    wall = t["wall_time_s"] - t.get("static_s", 0.0)
    if t_end == 0:
        return {"wall_s": t["wall_time_s"]}
    steps = s["steps"]
    return {
        "loop_s": t.get("steps_s"),  # the time steps alone (None: a build without it)
        "wall_steps_s": wall,  # the time steps and the one-off costs around them
        "steps": steps,
        "iterations": s["newton_iterations_per_step_mean"],
        "factorisations": s.get("jacobian_factorisations", float("nan")),
        "factorisations_per_step": s.get("jacobian_factorisations", float("nan")) / steps,
        "phase_s": {key: t[name] for key, name in PHASES},
        "rss_mb": rss_kb / 1024.0,
    }


def per_step(r, loop):
    """ms per step and the phases' shares of the time of run r, timed by its loop (steps_s) or,
    with loop False, by its wall time minus the static solve."""
    time_s = r["loop_s"] if loop else r["wall_steps_s"]
    out = {key: r[key] for key in ("iterations", "factorisations", "factorisations_per_step", "rss_mb")}
    out["ms_per_step"] = 1e3 * time_s / r["steps"]
    out.update({key: r["phase_s"][key] / time_s for key, _ in PHASES})
    return out


def print_row(label, case, n, med, floor):
    fl = floor_ms_per_step(floor, med["iterations"], med["factorisations_per_step"]) if floor else float("nan")
    print(f"| {label}{case} | {n} | {med['ms_per_step']:.3f} | "
          f"{REFERENCE_MS_PER_STEP / med['ms_per_step']:.0f}x faster | {fl:.3f} | {med['ms_per_step'] / fl:.2f} | "
          f"{med['iterations']:.2f} | {med['factorisations_per_step']:.3f} | "
          f"{100 * med['assembly']:.0f} % | {100 * med['factor']:.0f} % | "
          f"{100 * med['solve']:.0f} % | {100 * med['flow']:.1f} % | {100 * med['output']:.0f} % | "
          f"{med['rss_mb']:.1f} |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vfsim", default=os.path.join(ROOT, "build", "bin", "vfsim"))
    ap.add_argument("--vs", metavar="OTHER_VFSIM", help="a second build (e.g. of an older commit), run in turn "
                    "with --vfsim, run for run, and compared by the ratio of the medians")
    ap.add_argument("--vs-deck", metavar="DECK", help="the deck the --vs build runs on the m5 cases (an older build "
                    "may need the deck of its own commit); default: this tree's inputs/decks/m5_swelling.toml")
    ap.add_argument("--t-end", type=float, default=0.05)
    ap.add_argument("--jacobian", default="reuse", choices=["exact", "reuse"])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--cases", default="m5", help="comma-separated: m5 (the three 2D meshes), reference, 3d")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="deck override for --vfsim")
    ap.add_argument("--vs-set", action="append", default=[], metavar="KEY=VALUE", help="deck override for --vs")
    ap.add_argument("--floor", default=os.path.join(ROOT, "build", "bench", "bench_floor_kernel"),
                    help="the floor kernel; 'none' leaves the floor columns empty")
    a = ap.parse_args()
    global SAME_STATIC_ESTIMATE
    SAME_STATIC_ESTIMATE = bool(a.vs)
    builds = [("", a.vfsim, None, a.set)] + ([("vs: ", a.vs, a.vs_deck, a.vs_set)] if a.vs else [])
    print(f"dt = 1.25e-5 s (m5), 5e-5 s (reference, 3d), t_end = {a.t_end} s (reference 2x, 3d /10), "
          f"newton.jacobian = {a.jacobian}, median of {a.repeat} runs; ms per time step without the static solve"
          + (f"; rows 'vs:' are {a.vs} {' '.join(a.vs_set)}, rows without are {a.vfsim} {' '.join(a.set)}"
             if a.vs else ""))
    print("| case | unknowns | ms/step | vs reference 22.3 ms | floor ms/step | vfsim/floor | Newton it/step | "
          "factorisations/step | assembly | factor | solve | flow | output | peak RSS MB |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    ratios, tract, default_ms = [], [], float("nan")
    with tempfile.TemporaryDirectory() as tmp:
        for ci, (case, deck, sets, t_end) in enumerate(case_list(a.cases.split(","), a.t_end)):
            # The tract decks' fold is the default deck's system: the same floor.
            floor = None if a.floor == "none" else floor_figures(a.floor, DEFAULT_DECK if deck == TRACT_DECK else deck,
                                                                 [] if deck == TRACT_DECK else sets)
            n = floor["unknowns"] if floor else (unknowns(case) if case in MESHES else "?")
            runs = {label: [] for label, _, _, _ in builds}
            for k in range(a.repeat):  # alternate the builds so a drift of the machine hits both
                for label, exe, own_deck, extra in builds:
                    d = own_deck if (own_deck and deck == DEFAULT_DECK) else deck
                    runs[label].append(run_once(exe, sets + extra, t_end, a.jacobian,
                                                os.path.join(tmp, f"{ci}-{k}"), d))
            # Every build of the case timed alike: by its loop if all write steps_s, else by wall time
            # minus the static solve.
            loop = all(r["loop_s"] is not None for rs in runs.values() for r in rs)
            rows = {label: [per_step(r, loop) for r in rs] for label, rs in runs.items()}
            med = {label: {key: statistics.median(r[key] for r in rs) for key in rs[0]} for label, rs in rows.items()}
            for label, _, _, _ in builds:
                print_row(label, case, n, med[label], floor)
            if floor:
                print(f"|  floor kernel: residual {floor['residual_us']:.1f} us, residual+J "
                      f"{floor['residual_jacobian_us']:.1f} us, solve {floor['solve_us']:.1f} us, refactor "
                      f"{floor['refactor_us']:.1f} us (same R, J as vfsim to {max(floor['check_residual'], floor['check_jacobian']):.0e}) |")
            if a.vs:
                ratios.append((case, med["vs: "]["ms_per_step"] / med[""]["ms_per_step"]))
            if deck == DEFAULT_DECK and not sets:
                default_ms = med[""]["ms_per_step"]
            elif deck == TRACT_DECK:
                tract.append((case, med[""]["ms_per_step"] / default_ms))
    for case, r in ratios:
        print(f"{case}: the --vs build takes {r:.2f}x the time per step of --vfsim")
    for case, r in tract:
        print(f"{case}: {r:.3f}x the default deck's ms per step ({100 * (r - 1):+.1f} %)")


if __name__ == "__main__":
    main()
