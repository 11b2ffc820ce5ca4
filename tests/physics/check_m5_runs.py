#!/usr/bin/python3
"""Physics-level checks of whole vfsim runs on the M5 vocal-fold decks.

    check_m5_runs.py VFSIM SOURCE_DIR WORK_DIR --part PART

VFSIM        the built executable
SOURCE_DIR   the source tree (inputs/decks, tests/validation/reference_nu045.toml)
WORK_DIR     one output folder per run is (re)created here
PART         full_run:        the default deck (m5_swelling.toml) over the full 0.5 s:
                              completed, 40 000 steps; f0 in 80…250 Hz, periodic glottal
                              width, collision in the last half (about 25 s)
             newton_failure:  an absurd subglottal pressure makes Newton fail within a few
                              steps: exit 3, a precise message, a "failed" summary and an
                              intact time series of the completed steps
             deck_params:     --set params.v=1.2 --set params.m_slope=-0.4 is accepted by
                              every shipped deck and reaches the cover material
             swelling_table:  our mesh (m5_swelling.toml, m' = -0.8, t_end = 0) for
                              v = 1.0 … 1.3: cover area, its % change, prephonatory gap

Post-processing follows physics-spec §7 (tests/validation/vfsim_post.py): "last half" is
W_B, the last ⌊N_t/2⌋ samples; f0 from peaks ≥ 0.8·max (scipy find_peaks semantics).
Python 3 standard library only.
"""
import argparse
import glob
import os
import re
import sys
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(HERE, os.pardir, "validation"))
import vfsim_post as post  # noqa: E402

DEFAULT_DECK = os.path.join("inputs", "decks", "m5_swelling.toml")
REFERENCE_DECK = os.path.join("tests", "validation", "reference_nu045.toml")

# (a) acceptance bounds of the default run
STEPS_EXPECTED = 40_000
F0_RANGE_HZ = (80.0, 250.0)
MIN_PEAKS = 30
MAX_PERIOD_CV = 0.05  # std/mean of the peak-to-peak periods

# (b) a load that makes Newton fail within a few steps: p_sub = 1e5 Pa (333 × the nominal
# 300 Pa) inverts a cover cell at step 4, after three completed steps (p_sub = 1e9 fails
# already at step 2, leaving a single completed step to check the series with).
FAILURE_SETS = ["flow.p_sub=1e5", "time.t_end=0.01"]

# (c) the overrides every deck must accept
PARAM_SETS = ["params.v=1.2", "params.m_slope=-0.4"]

# (d) the swelling ratios of the table
TABLE_V = (1.0, 1.1, 1.2, 1.3)
TABLE_M_SLOPE = -0.8


class Checks:
    """Collects named pass/fail checks and prints each as it is made."""

    def __init__(self) -> None:
        self.failed = []

    def __call__(self, ok: bool, what: str) -> bool:
        print(f"  [{'pass' if ok else 'FAIL'}] {what}")
        if not ok:
            self.failed.append(what)
        return ok

    def exit_status(self, part: str) -> int:
        if self.failed:
            print(f"\nFAIL ({part}): {len(self.failed)} check(s) failed:")
            for what in self.failed:
                print(f"  - {what}")
            return 1
        print(f"\nPASS ({part})")
        return 0


def load_toml(path: str) -> dict:
    with open(path, "rb") as f:
        return tomllib.load(f)


def last_half(values: list) -> list:
    """W_B: the last ⌊N_t/2⌋ samples (spec §7)."""
    return values[len(values) - len(values) // 2:]


# ---------------------------------------------------------------------------------------------
# (a) the default deck, full run

def part_full_run(args, check: Checks) -> None:
    deck = os.path.join(args.source_dir, DEFAULT_DECK)
    out = os.path.join(args.work_dir, "full_run")
    print(f"== default deck {DEFAULT_DECK}, full run, output {out}")
    proc, wall = post.run_vfsim(args.vfsim, deck, out)
    if not check(proc.returncode == post.EXIT_OK, f"vfsim run exits 0 (got {proc.returncode})"):
        print(post.describe_command(proc))
        return
    summary = post.read_json(os.path.join(out, "summary.json"))
    dt = load_toml(deck)["time"]["dt"]
    check(summary.get("status") == "completed", f"status completed ({summary.get('status')})")
    check(summary.get("steps") == STEPS_EXPECTED,
          f"{STEPS_EXPECTED} steps ({summary.get('steps')})")
    check(summary.get("newton_failures") == 0,
          f"no Newton failures ({summary.get('newton_failures')})")
    series = post.read_csv_columns(os.path.join(out, "timeseries.csv"))
    n_t = len(series["t_s"])
    check(n_t == STEPS_EXPECTED + 1, f"timeseries.csv has {STEPS_EXPECTED + 1} rows ({n_t})")
    check(sum(series["newton_iterations"]) == summary["newton_iterations_total"],
          "the per-step Newton iterations add up to newton_iterations_total")

    gw = last_half(series["glottal_width_m"])
    f0 = post.f0_from_width(gw, dt)
    amp = post.amplitude(gw)
    force = last_half(series["contact_force_n_per_m"])
    contact_fraction = sum(1 for f in force if f > 0.0) / len(force)
    cv = f0["period_std"] / f0["period_mean"]
    post.print_table(
        ("quantity", "value"),
        [("f0 (Hz)", f0["f0"]), ("f0 std (Hz)", f0["f0_std"]),
         ("peaks >= 0.8 max (last half)", len(f0["peaks"])),
         ("period mean (s)", f0["period_mean"]), ("period std / mean", cv),
         ("glottal width amplitude (m)", amp),
         ("glottal width min / max (m)", f"{min(gw):.6g} / {max(gw):.6g}"),
         ("contact fraction (last half, force > 0)", contact_fraction),
         ("prephonatory gap (m)", summary["prephonatory_gap_m"]),
         ("Newton iterations per step", summary["newton_iterations_total"] / summary["steps"]),
         ("wall time (s)", f"{wall:.1f} (solver {post.read_json(os.path.join(out, 'timing.json'))['wall_time_s']:.1f})")],
        f"\nm5_swelling.toml (v = 1.3, m' = -0.8), last half = last {len(gw)} of {n_t} samples")
    lo, hi = F0_RANGE_HZ
    check(lo <= f0["f0"] <= hi, f"f0 = {f0['f0']:.2f} Hz in [{lo:g}, {hi:g}] Hz")
    check(len(f0["peaks"]) >= MIN_PEAKS, f"{len(f0['peaks'])} peaks >= {MIN_PEAKS} (periodic)")
    check(cv < MAX_PERIOD_CV, f"period std/mean = {cv:.3g} < {MAX_PERIOD_CV:g} (periodic)")
    check(contact_fraction > 0.0, f"collision in the last half: contact fraction "
          f"{contact_fraction:.4f} > 0")


# ---------------------------------------------------------------------------------------------
# (b) a forced Newton failure

def part_newton_failure(args, check: Checks) -> None:
    deck = os.path.join(args.source_dir, DEFAULT_DECK)
    out = os.path.join(args.work_dir, "newton_failure")
    sets = FAILURE_SETS
    print(f"== {DEFAULT_DECK} --set {' --set '.join(sets)}, output {out}")
    proc, wall = post.run_vfsim(args.vfsim, deck, out, sets)
    stderr = proc.stderr.strip()
    print(f"  exit {proc.returncode} after {wall:.2f} s; stderr:\n    {stderr}")
    check(proc.returncode == post.EXIT_SOLVER, f"exit status 3 (got {proc.returncode})")
    m = re.search(r"\bstep (\d+)\b.*?\bt = ([-+0-9.eE]+)", stderr)
    check(m is not None, 'stderr names the step ("step N") and the time ("t = ...")')
    check("residual history" in stderr, 'stderr shows the "residual history"')

    summary_path = os.path.join(out, "summary.json")
    series_path = os.path.join(out, "timeseries.csv")
    if not check(os.path.isfile(summary_path), "summary.json exists"):
        return
    summary = post.read_json(summary_path)
    check(summary.get("status") == "failed", f"summary status failed ({summary.get('status')})")
    failure = summary.get("failure", "")
    check(bool(failure) and "residual history" in failure and (m is None or
          f"step {m.group(1)}" in failure),
          f"summary failure text names the step and the residual history: {failure!r}")
    if not check(os.path.isfile(series_path), "timeseries.csv exists (committed)"):
        return
    with open(series_path, "rb") as f:
        raw = f.read()
    check(raw.endswith(b"\n"), "timeseries.csv ends with a complete line")
    try:
        series = post.read_csv_columns(series_path)
    except ValueError as e:
        check(False, f"every row of timeseries.csv parses: {e}")
        return
    steps = summary.get("steps")
    rows = len(series["t_s"])
    check(steps is not None and rows == steps + 1,
          f"one row per completed step: {rows} rows = 1 (t = 0) + {steps} steps")
    dt = load_toml(deck)["time"]["dt"]
    t_expected = [k * dt for k in range(rows)]
    check(all(abs(a - b) <= 1e-6 * dt for a, b in zip(series["t_s"], t_expected)),
          f"the rows are t = 0, Δt, …, {rows - 1}·Δt (Δt = {dt:g} s)")
    if m is not None and steps is not None:
        check(int(m.group(1)) == steps + 1, f"the failed step ({m.group(1)}) is the one after "
              f"the last completed step ({steps})")
        check(abs(float(m.group(2)) - (steps + 1) * dt) <= 1e-6 * dt,
              f"the failure time t = {m.group(2)} s is (steps + 1)·Δt")
    print("  completed rows:")
    for k in range(rows):
        print("    " + ", ".join(f"{c} = {series[c][k]:.6g}" for c in series))


# ---------------------------------------------------------------------------------------------
# (c) params.v / params.m_slope on every shipped deck

# Shipped decks whose deck_params static run uses a coarser mesh of the same geometry.
COARSE_MESH_FOR = {os.path.join("inputs", "decks", "m5_3d_swelling.toml"):
                   os.path.join("inputs", "m5", "m5_ga3_3d_nz15_cl3.00.msh")}


def shipped_decks(source_dir: str) -> list:
    decks = sorted(glob.glob(os.path.join(source_dir, "inputs", "decks", "*.toml")))
    return decks + [os.path.join(source_dir, REFERENCE_DECK)]


def cover_regions(resolved: dict) -> list:
    return [r for r in resolved.get("region", []) if r.get("cells") == "cover"]


def part_deck_params(args, check: Checks) -> None:
    shared = post.locate_shared(args.source_dir)
    rows = []
    for deck in shipped_decks(args.source_dir):
        rel = os.path.relpath(deck, args.source_dir)
        sets = list(PARAM_SETS)
        if "v" not in load_toml(deck).get("params", {}):
            # Not a swelling deck (e.g. the cantilever): the same --set is then a typo and
            # must be refused, not silently added as an unused value.
            proc = post.subprocess.run([args.vfsim, "check", deck, "--set", PARAM_SETS[0]],
                                       capture_output=True, text=True)
            check(proc.returncode == 1 and "has no 'v' in [params]" in proc.stderr,
                  f"{rel}: has no params.v, and --set {PARAM_SETS[0]} is refused (exit {proc.returncode})")
            rows.append((rel, "no params.v", "-", "-", "-"))
            continue
        if rel == REFERENCE_DECK:
            if shared is None:
                status = post.missing_shared_exit(f"{rel} in deck_params", args.source_dir)
                check(status == post.EXIT_SKIP,
                      f"{rel}: reference mesh absent, deck skipped (an error when CI=true)")
                rows.append((rel, "skipped", "-", "-", "-"))
                continue
            sets += post.reference_mesh_sets(deck, shared)
        if rel in COARSE_MESH_FOR:
            # The 3D deck's static solve takes minutes on its own mesh: the substitution of
            # params is what is checked here, so its static run uses the coarse test mesh.
            sets.append("mesh.file=" + os.path.join(args.source_dir, COARSE_MESH_FOR[rel]))
        print(f"== {rel}")
        proc = post.subprocess.run(
            [args.vfsim, "check", deck] + [a for s in sets for a in ("--set", s)],
            capture_output=True, text=True)
        check_ok = check(proc.returncode == post.EXIT_OK,
                         f"{rel}: vfsim check {' '.join(PARAM_SETS)} exits 0 "
                         f"(got {proc.returncode})"
                         + ("" if proc.returncode == 0 else f": {proc.stderr.strip()}"))
        out = os.path.join(args.work_dir, "deck_params", os.path.splitext(os.path.basename(deck))[0])
        proc, _ = post.run_vfsim(args.vfsim, deck, out, sets + ["time.t_end=0"])
        if not check(proc.returncode == post.EXIT_OK,
                     f"{rel}: static run (t_end = 0) exits 0 (got {proc.returncode})"):
            print(post.describe_command(proc))
            rows.append((rel, check_ok, "-", "-", "-"))
            continue
        resolved = load_toml(os.path.join(out, "deck.resolved.toml"))
        params = resolved.get("params", {})
        check(params.get("v") == 1.2 and params.get("m_slope") == -0.4,
              f"{rel}: resolved [params] v = {params.get('v')}, m_slope = {params.get('m_slope')}")
        covers = cover_regions(resolved)
        if not covers:
            # e.g. the cantilever: params are free-form named values, unused there.
            print(f"  {rel}: no cover region; the named values are accepted and unused")
            rows.append((rel, check_ok, "(no cover region)", "-", "-"))
            continue
        material = covers[0]["material"]
        check(material.get("v") == 1.2, f"{rel}: cover material v = {material.get('v')} (1.2)")
        check(material.get("m_slope") == -0.4,
              f"{rel}: cover material m_slope = {material.get('m_slope')} (-0.4)")
        rows.append((rel, check_ok, material.get("type"), material.get("v"),
                     material.get("m_slope")))
    print()
    post.print_table(("deck", "check ok", "cover material", "v", "m_slope"), rows,
                     f"--set {' --set '.join(PARAM_SETS)} (resolved deck, t_end = 0):")


# ---------------------------------------------------------------------------------------------
# (d) the static swelling table on our mesh

def part_swelling_table(args, check: Checks) -> None:
    deck = os.path.join(args.source_dir, DEFAULT_DECK)
    rows, results = [], []
    for v in TABLE_V:
        out = os.path.join(args.work_dir, "swelling_table", f"v{v:.2f}")
        proc, wall = post.run_vfsim(args.vfsim, deck, out, [
            f"params.v={v}", f"params.m_slope={TABLE_M_SLOPE}", "time.t_end=0"])
        if not check(proc.returncode == post.EXIT_OK, f"v = {v}: static run exits 0 "
                     f"(got {proc.returncode})"):
            print(post.describe_command(proc))
            continue
        s = post.read_json(os.path.join(out, "summary.json"))
        ref, swollen = s["cover_area_ref_m2"], s["cover_area_swollen_m2"]
        change = 100.0 * (swollen - ref) / ref
        share = 100.0 * swollen / s["total_area_swollen_m2"]
        results.append((v, swollen, s["prephonatory_gap_m"], change))
        rows.append((f"{v:.1f}", ref, swollen, f"{change:+.3f}", f"{share:.3f}",
                     s["prephonatory_gap_m"], f"{wall:.2f}"))
    post.print_table(
        ("v", "cover_area_ref_m2", "cover_area_swollen_m2", "change %", "cover/total %",
         "prephonatory_gap_m", "wall s"), rows,
        f"\nour mesh ({DEFAULT_DECK}), m' = {TABLE_M_SLOPE}, static state (t_end = 0):")
    if len(results) != len(TABLE_V):
        return
    check(abs(results[0][3]) < 1e-9, f"v = 1.0: the cover area is unchanged "
          f"({results[0][3]:+.2e} %)")
    check(all(a[1] < b[1] for a, b in zip(results, results[1:])),
          "the swollen cover area grows with v")
    check(all(a[2] > b[2] for a, b in zip(results, results[1:])),
          "the prephonatory gap shrinks with v")


# ---------------------------------------------------------------------------------------------

PARTS = {
    "full_run": part_full_run,
    "newton_failure": part_newton_failure,
    "deck_params": part_deck_params,
    "swelling_table": part_swelling_table,
}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("vfsim")
    ap.add_argument("source_dir")
    ap.add_argument("work_dir")
    ap.add_argument("--part", choices=sorted(PARTS), required=True)
    args = ap.parse_args()
    check = Checks()
    PARTS[args.part](args, check)
    return check.exit_status(args.part)


if __name__ == "__main__":
    sys.exit(main())
