#!/usr/bin/python3
"""Validation of vfsim against the reference implementation's own outputs (shared/reference).

    check_reference.py VFSIM SOURCE_DIR WORK_DIR --part static|transient [--case NAME]

VFSIM        the built executable
SOURCE_DIR   the source tree (for tests/validation/reference_nu045.toml)
WORK_DIR     one output folder per case is (re)created here: <case> for the static state,
             <case>_transient for the full run
--part       static:    t_end = 0 per case; areas, prephonatory gap, the 51 surface nodes
                        before (mesh read correctly) and after the static swelling solve
             transient: the full 0.5 s run per case (10 000 steps); glottal width and flow
                        rate series vs *_series.csv (reported), f0 and amplitude (checked)
             reuse-vs-exact: the deck as shipped (reused Jacobian) and with jacobian = "exact" at
                        --v and --m-slope (default 1.3, -1.6): both complete, and the results
                        agree within the reference tolerances
--case       only this case of cases.json (default: all)
--convergence reference
             transient: run with [newton] convergence = "reference" (the reference code's own
             Newton test, physics-spec §5.3) instead of the deck's; the reference tolerances
             gate as always, and the distance to kernel1_baseline.json (recorded with the
             default test) is printed for information, not gated
--record-baseline FILE
             write every numeric summary.json value (and the static surface) of the runs into
             FILE (merged with what it holds), instead of the checks against it
Besides the reference, every run is compared with tests/validation/kernel1_baseline.json: the
values vfsim gave on the same runs at the start of the kernel-2 issue (commit 69aab3f,
recorded with --record-baseline). A redesign must not move them: every numeric summary key
and static surface coordinate within 1e-10 relative (exactly where the value is 0).

The reference data are located as $VFSIM_SHARED_DIR or SOURCE_DIR/../shared. If they are
absent the script prints why and exits 77 (CTest: skipped), or 1 when CI=true.

Tolerances are those of shared/reference/README.md; its averaging window, "the second half,
samples 5000 … 10 000", is used for f0 and the amplitude: samples n ≥ ⌊N_t/2⌋ of N_t = 10 001.
Rows marked gate = info are printed for information (the issue note) and do not fail the test.
Python 3 standard library only.
"""
import argparse
import json
import math
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vfsim_post as post  # noqa: E402

# README tolerances (key: (kind, value)); "rel" is relative to the reference value.
TOL = {
    "cover_area_ref_m2": ("rel", 1e-3),
    "cover_area_swollen_m2": ("rel", 1e-3),
    "total_area_swollen_m2": ("rel", 1e-3),
    "prephonatory_gap_m": ("abs", 0.5e-6),
    # Node by node, per coordinate: the gap tolerance (the gap is a node coordinate).
    "surface_xy_swollen_m": ("abs", 0.5e-6),
    # The reference configuration: the same mesh file, read and scaled correctly.
    "surface_xy_ref_m": ("abs", 1e-12),
    "f0_hz": ("rel", 5e-3),
    "glottal_width_amplitude_m": ("rel", 1e-2),
    "closed_quotient": ("abs", 0.02),
    "collision_pressure_mean_pa": ("rel", 5e-2),
    "contact_length_mean_m": ("rel", 5e-2),
}
# Our post-processing applied to the reference's own series must give back cases.json (up to
# the 9 significant digits of the CSV): a check of the peak rule and the window.
SELF_CHECK_REL = 1e-6

HEADERS = ("key", "reference", "ours", "difference", "tolerance", "gate", "pass")


class Table:
    """Rows of the comparison table; remembers whether every gated row passed."""

    def __init__(self) -> None:
        self.rows = []
        self.notes = []
        self.ok = True

    def compare(self, key: str, ref: float, ours: float, tol=None, gate: bool = True,
                label: str = "") -> bool:
        kind, value = tol if tol is not None else TOL[key]
        diff = ours - ref
        if kind == "none":  # no tolerance: printed for information only
            self.rows.append((label or key, ref, ours, diff, "-", "info", "-"))
            return True
        limit = value * abs(ref) if kind == "rel" else value
        passed = math.isfinite(ours) and abs(diff) <= limit
        tol_text = f"{value:g} rel" if kind == "rel" else f"{value:g} abs"
        self.rows.append((label or key, ref, ours, diff, tol_text, "yes" if gate else "info",
                          passed))
        if gate and not passed:
            self.ok = False
        return passed

    def fail(self, key: str, message: str) -> None:
        self.rows.append((key, "", message, "", "", "yes", False))
        self.ok = False

    def print(self, title: str) -> None:
        post.print_table(HEADERS, self.rows, title)
        for note in self.notes:
            print("  " + note)
        if self.notes:
            print()


BASELINE_REL = 1e-10


def baseline_file(source_dir: str) -> str:
    return os.path.join(source_dir, "tests", "validation", "kernel1_baseline.json")


def numeric(summary: dict) -> dict:
    return {k: v for k, v in summary.items() if isinstance(v, (int, float)) and not isinstance(v, bool)}


def against_baseline(table: Table, args, key: str, values: dict, gate: bool = True) -> None:
    """Record `values` under `key`, or compare them with the recorded ones (1e-10 relative;
    with gate False the worst deviation is printed only)."""
    path = args.record_baseline or baseline_file(args.source_dir)
    if args.record_baseline:
        data = post.read_json(path) if os.path.exists(path) else {}
        data[key] = values
        with open(path, "w") as f:
            json.dump(data, f, indent=1, sort_keys=True)
            f.write("\n")
        return
    base = post.read_json(path).get(key)
    if base is None:
        table.fail(f"baseline {key}", f"not recorded in {path}")
        return
    worst_key, worst = "", 0.0
    for k, ref in base.items():
        if not gate and ("newton" in k or "factoris" in k):
            continue  # a different Newton test: its own iteration counts
        ours = values.get(k)
        if ours is None:
            table.fail(f"baseline {k}", "missing from this run")
            continue
        refs = ref if isinstance(ref, list) else [ref]
        got = ours if isinstance(ours, list) else [ours]
        if len(refs) != len(got):
            table.fail(f"baseline {k}", f"{len(got)} values, recorded {len(refs)}")
            continue
        for r, o in zip(refs, got):
            both_nan = isinstance(r, float) and isinstance(o, float) and math.isnan(r) and math.isnan(o)
            rel = 0.0 if both_nan or o == r else (abs(o - r) / abs(r) if r != 0 else math.inf)
            if rel > worst:
                worst_key, worst = k, rel
    table.rows.append((f"baseline: {len(base)} values vs 69aab3f", "", f"worst {worst:.2e} ({worst_key or '-'})",
                       "", f"{BASELINE_REL:g} rel" if gate else "-", "yes" if gate else "info",
                       worst <= BASELINE_REL if gate else "-"))
    if gate and worst > BASELINE_REL:
        table.ok = False


def reference_deck(source_dir: str) -> str:
    return os.path.join(source_dir, "tests", "validation", "reference_nu045.toml")


def case_sets(case: dict, shared: str, deck: str) -> list:
    """The --set arguments of a case (plus the mesh path if $VFSIM_SHARED_DIR is set)."""
    return ([f"params.v={case['v']}", f"params.m_slope={case['m_slope']}"]
            + post.reference_mesh_sets(deck, shared))


def max_node_deviation(ref_xy: list, xs: list, ys: list) -> tuple:
    """(max |Δx|, max |Δy|, node index of the larger one) over the nodes, in s order."""
    dx = [abs(x - r[0]) for r, x in zip(ref_xy, xs)]
    dy = [abs(y - r[1]) for r, y in zip(ref_xy, ys)]
    worst = max(range(len(dx)), key=lambda i: max(dx[i], dy[i]))
    return max(dx), max(dy), worst


# ---------------------------------------------------------------------------------------------
# Part 1: the static swollen state

def check_static(name: str, case: dict, args, shared: str) -> bool:
    deck = reference_deck(args.source_dir)
    out = os.path.join(args.work_dir, name)
    proc, wall = post.run_vfsim(args.vfsim, deck, out,
                                case_sets(case, shared, deck) + ["time.t_end=0"])
    table = Table()
    print(f"== {name}: static state (v = {case['v']}, m' = {case['m_slope']}), "
          f"{wall:.2f} s, output {out}")
    if proc.returncode != post.EXIT_OK:
        table.fail("vfsim run", f"exit {proc.returncode}")
        table.print("")
        print(post.describe_command(proc))
        return False
    summary = post.read_json(os.path.join(out, "summary.json"))
    for key in ("cover_area_ref_m2", "cover_area_swollen_m2", "total_area_swollen_m2",
                "prephonatory_gap_m"):
        table.compare(key, case[key], summary[key])

    surf = post.read_csv_columns(os.path.join(out, "static_surface.csv"))
    against_baseline(table, args, f"{name}/static",
                     dict(numeric(summary), **{c: surf[c] for c in ("X_m", "Y_m", "x_static_m", "y_static_m")}))
    for key, xcol, ycol in (("surface_xy_ref_m", "X_m", "Y_m"),
                            ("surface_xy_swollen_m", "x_static_m", "y_static_m")):
        ref_xy = case[key]
        if len(surf[xcol]) != len(ref_xy):
            table.fail(key, f"{len(surf[xcol])} surface nodes, reference has {len(ref_xy)}")
            continue
        dx, dy, worst = max_node_deviation(ref_xy, surf[xcol], surf[ycol])
        # The rows compare the worst coordinate; "reference" and "ours" are that node's.
        axis = 0 if dx >= dy else 1
        ours = (surf[xcol] if axis == 0 else surf[ycol])[worst]
        table.compare(key, ref_xy[worst][axis], ours, label=f"{key} [node {worst} {'xy'[axis]}]")
        table.notes.append(f"{key}: {len(ref_xy)} nodes in s order; max |dx| = {dx:.3g} m, "
                           f"max |dy| = {dy:.3g} m (the row shows the worst coordinate), "
                           f"tolerance {TOL[key][1]:g} m per coordinate")
    table.print("")
    return table.ok


# ---------------------------------------------------------------------------------------------
# Part 2: the full transient run

def second_half(values: list) -> list:
    """README window: samples ⌊N_t/2⌋ … N_t − 1 (5000 … 10 000 for N_t = 10 001)."""
    return values[len(values) // 2:]


def series_report(name: str, ref: dict, ours: dict) -> None:
    """Max abs differences of the glottal width and flow rate series (not gated)."""
    rows = []
    n = len(ref["t_s"])
    for col in ("glottal_width_m", "flow_rate_m2_s"):
        r, o = ref[col], ours[col]
        scale = max(abs(v) for v in r)
        for window, lo in (("all", 0), ("second half", n // 2)):
            diffs = [abs(a - b) for a, b in zip(r[lo:], o[lo:])]
            k = max(range(len(diffs)), key=diffs.__getitem__)
            rows.append((col, window, max(diffs), max(diffs) / scale, ref["t_s"][lo + k]))
    post.print_table(("series", "window", "max |ours − ref|", "/ max|ref|", "at t (s)"), rows,
                     f"{name}: series vs {name}_series.csv (reported, not gated)")


def check_transient(name: str, case: dict, args, shared: str) -> bool:
    deck = reference_deck(args.source_dir)
    reference_test = args.convergence == "reference"
    out = os.path.join(args.work_dir, name + ("_transient_refconv" if reference_test else "_transient"))
    sets = case_sets(case, shared, deck) + (['newton.convergence="reference"'] if reference_test else [])
    proc, wall = post.run_vfsim(args.vfsim, deck, out, sets)
    dt = case["dt_s"]
    steps_expected = round(case["t_end_s"] / dt)
    table = Table()
    print(f"== {name}: transient run (v = {case['v']}, m' = {case['m_slope']}, "
          f"newton.convergence = {args.convergence or 'as the deck'}, "
          f"Δt = {dt:g} s, {steps_expected} steps), {wall:.1f} s, output {out}")
    if proc.returncode != post.EXIT_OK:
        table.fail("vfsim run", f"exit {proc.returncode}")
        table.print("")
        print(post.describe_command(proc))
        return False
    summary = post.read_json(os.path.join(out, "summary.json"))
    ours = post.read_csv_columns(os.path.join(out, "timeseries.csv"))
    against_baseline(table, args, f"{name}/transient", numeric(summary), gate=not reference_test)
    ref = post.read_csv_columns(os.path.join(shared, "reference", f"{name}_series.csv"))
    n = len(ref["t_s"])
    if summary.get("status") != "completed" or summary.get("steps") != steps_expected:
        table.fail("status/steps", f"{summary.get('status')}, {summary.get('steps')} steps")
    if len(ours["t_s"]) != n:
        table.fail("timeseries rows", f"{len(ours['t_s'])} rows, reference has {n}")
        table.print("")
        return False
    t_mismatch = max(abs(a - b) for a, b in zip(ref["t_s"], ours["t_s"]))
    if t_mismatch > 1e-3 * dt:
        table.fail("t_s", f"time columns differ by up to {t_mismatch:g} s")
    series_report(name, ref, ours)

    gw_ours, gw_ref = second_half(ours["glottal_width_m"]), second_half(ref["glottal_width_m"])
    f_ours, f_ref = post.f0_from_width(gw_ours, dt), post.f0_from_width(gw_ref, dt)
    table.compare("f0_hz", case["f0_hz"], f_ours["f0"])
    table.compare("glottal_width_amplitude_m", case["glottal_width_amplitude_m"],
                  post.amplitude(gw_ours))
    table.compare("prephonatory_gap_m", case["prephonatory_gap_m"],
                  ours["glottal_width_m"][0], label="prephonatory_gap_m (gw at t = 0)")
    # Self-check of the post-processing on the reference's own series.
    table.compare("f0_hz", case["f0_hz"], f_ref["f0"], tol=("rel", SELF_CHECK_REL),
                  label="f0_hz from ref series (self-check)")
    table.compare("glottal_width_amplitude_m", case["glottal_width_amplitude_m"],
                  post.amplitude(gw_ref), tol=("rel", SELF_CHECK_REL),
                  label="amplitude from ref series (self-check)")
    # For information: the contact scalars of the README (§7.7, same window) and Newton.
    contact = post.contact_metrics(second_half(ours["t_s"]),
                                   second_half(ours["contact_force_n_per_m"]),
                                   second_half(ours["contact_length_m"]))
    for key, value in contact.items():
        if key in case:
            table.compare(key, case[key], value, gate=False)
    table.compare("newton_iterations_per_step_mean", case["newton_iterations_per_step_mean"],
                  summary["newton_iterations_total"] / summary["steps"], tol=("none", 0.0),
                  gate=False)
    table.print(f"{name}: {len(f_ours['peaks'])} peaks ≥ 0.8 max in the window "
                f"(reference series: {len(f_ref['peaks'])}), f0 std {f_ours['f0_std']:.3g} Hz")
    return table.ok


# Keys of summary.json compared between the shipped (reused-Jacobian) and the exact-Jacobian
# run, with the reference tolerances above (and 0.1 dB for SPL, as shared/reference/README.md).
REUSE_KEYS = ("f0_hz", "glottal_width_amplitude_m", "prephonatory_gap_m", "closed_quotient",
              "collision_pressure_mean_pa", "contact_length_mean_m", "spl_db")
REUSE_TOL = dict(TOL, spl_db=("abs", 0.1))


def check_reuse_vs_exact(v: float, m: float, args, shared: str) -> bool:
    """The validation deck as shipped (jacobian = "reuse", policy = "stop") must complete a case
    that exact Newton completes, with the same results within the reference tolerances."""
    deck = reference_deck(args.source_dir)
    case = {"v": v, "m_slope": m}
    name = f"v{v:.2f}_m{m:.2f}"
    table = Table()
    runs = {}
    for jac in ("reuse", "exact"):
        out = os.path.join(args.work_dir, f"{name}_{jac}")
        sets = case_sets(case, shared, deck) + ([] if jac == "reuse" else ["newton.jacobian=exact"])
        proc, wall = post.run_vfsim(args.vfsim, deck, out, sets)
        print(f"== {name}, jacobian = {jac}: exit {proc.returncode}, {wall:.1f} s, output {out}")
        if proc.returncode != post.EXIT_OK:
            table.fail(f"vfsim run ({jac})", f"exit {proc.returncode}")
            print(post.describe_command(proc))
            continue
        runs[jac] = post.read_json(os.path.join(out, "summary.json"))
    if len(runs) == 2:
        for key in REUSE_KEYS:
            table.compare(key, runs["exact"][key], runs["reuse"][key], tol=REUSE_TOL[key])
        table.compare("newton_fallbacks", 0, runs["reuse"].get("newton_fallbacks", 0), tol=("none", 0.0), gate=False)
    table.print(f"{name}: the shipped deck (reuse) against exact Newton")
    return table.ok


# ---------------------------------------------------------------------------------------------

def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("vfsim")
    ap.add_argument("source_dir")
    ap.add_argument("work_dir")
    ap.add_argument("--part", choices=("static", "transient", "reuse-vs-exact"), required=True)
    ap.add_argument("--v", type=float, default=1.3, help="reuse-vs-exact: swelling ratio v")
    ap.add_argument("--m-slope", type=float, default=-1.6, help="reuse-vs-exact: m_slope")
    ap.add_argument("--case", help="only this case of cases.json")
    ap.add_argument("--convergence", choices=("reference",),
                    help="transient: [newton] convergence = \"reference\" (baseline not gated)")
    ap.add_argument("--record-baseline", metavar="FILE", help="record the runs' values into FILE")
    args = ap.parse_args()

    shared = post.locate_shared(args.source_dir)
    if shared is None:
        return post.missing_shared_exit(f"validation ({args.part})", args.source_dir)
    if args.part == "reuse-vs-exact":
        ok = check_reuse_vs_exact(args.v, args.m_slope, args, shared)
        print("PASS" if ok else "FAIL", f"reuse vs exact at v = {args.v}, m' = {args.m_slope}")
        return 0 if ok else 1
    cases = post.read_json(os.path.join(shared, "reference", "cases.json"))
    if args.case:
        if args.case not in cases:
            print(f"FAIL: no case {args.case!r} in cases.json (has {', '.join(cases)})")
            return 1
        cases = {args.case: cases[args.case]}
    print(f"reference data: {shared}/reference, deck: {reference_deck(args.source_dir)}\n")

    check = check_static if args.part == "static" else check_transient
    failed = [name for name, case in cases.items() if not check(name, case, args, shared)]
    if failed:
        print(f"FAIL: {', '.join(failed)} disagree with the reference (see the tables above)")
        return 1
    print(f"PASS: all {len(cases)} case(s) agree with the reference ({args.part})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
