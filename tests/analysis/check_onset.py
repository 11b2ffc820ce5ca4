#!/usr/bin/env python3
"""`vfsim onset` end to end (standard library only).

  --part cli        the default deck: outputs, the scan's bracket, Newton on the Hopf conditions
                    (converged, superlinear from a wide bracket, equal to regula falsi's root),
                    exit statuses (usage 2, input 1, a state in contact 3 with the reason)
  --part sweep      `vfsim sweep` with command = "onset" over v = 1.0, 1.3: study.csv holds the
                    single runs' onset pressures; `vfsim plot` draws fig_onset.png from it
  --part time_runs  at v = 1.0 and 1.3: `vfsim run` at 0.9x and 1.1x the computed onset
                    pressure (0.15 s, no contact): the glottal width's component at the onset
                    frequency decays below and grows above the onset, and the early
                    frequency of the 1.1x run is within 2 % of the onset frequency

usage: check_onset.py VFSIM SOURCE_DIR WORK_DIR --part PART
"""
import csv
import json
import math
import pathlib
import shutil
import subprocess
import sys

vfsim, source, work = sys.argv[1], pathlib.Path(sys.argv[2]).resolve(), pathlib.Path(sys.argv[3])
part = sys.argv[sys.argv.index("--part") + 1]
deck = source / "inputs" / "decks" / "m5_swelling.toml"
failures = []
shutil.rmtree(work, ignore_errors=True)  # a rerun must not find an earlier run's folders ("skipped (done)")
work.mkdir(parents=True)


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def run(*args):
    p = subprocess.run([vfsim, *map(str, args)], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def part_cli():
    out = work / "onset_cli"
    rc, log = run("onset", deck, "-o", out, "--quiet")
    check(rc == 0, f"vfsim onset on the default deck exits 0 (got {rc}: {log[-300:]})")
    s = json.loads((out / "summary.json").read_text())
    check(s["status"] == "completed" and s["onset_found"], "summary: completed, onset found")
    p, f = s["onset_pressure_pa"], s["onset_frequency_hz"]
    print(f"info onset {p:.3f} Pa, {f:.3f} Hz; timing {json.loads((out / 'timing.json').read_text())}")
    check(s["onset_bracket_lo_pa"] <= p <= s["onset_bracket_hi_pa"], "the onset lies in the final bracket")
    check(s["onset_bracket_hi_pa"] - s["onset_bracket_lo_pa"] <= 0.01, "final bracket <= 0.01 Pa")
    with open(out / "scan.csv") as fh:
        rows = list(csv.DictReader(fh))
    lo = [r for r in rows if float(r["p_sub_pa"]) == s["onset_bracket_lo_pa"]]
    hi = [r for r in rows if float(r["p_sub_pa"]) == s["onset_bracket_hi_pa"]]
    check(len(lo) == 1 and float(lo[0]["growth_rate_1_s"]) < 0, "growth rate < 0 at the bracket's low end")
    check(len(hi) == 1 and float(hi[0]["growth_rate_1_s"]) >= 0, "growth rate >= 0 at the bracket's high end")
    scan = [r for r in rows if r["phase"] == "scan"]
    check(float(scan[0]["growth_rate_1_s"]) < 0 <= float(scan[-1]["growth_rate_1_s"]),
          "the scan brackets the sign change")
    # Newton on the Hopf conditions (spec §4.5): it refined the bracket, converged to a growth
    # rate at round-off, and agrees with regula falsi (and with itself from a wider bracket).
    check(s["onset_refined_by"] == "newton", f"refined by Newton on the Hopf conditions ({s['onset_refined_by']})")
    check(s["flow_derivative"] == "plugin", "the flow plugin's own derivative is used")
    newton = [r for r in rows if r["phase"] == "newton"]
    check(1 <= len(newton) == s["hopf_newton_iterations"] <= 10, f"{len(newton)} Newton iterates in scan.csv")
    g = [abs(float(r["growth_rate_1_s"])) for r in newton]
    lam = 2 * math.pi * f
    print("info Newton |Re λ|: " + ", ".join(f"{x:.3e}" for x in g) + f" 1/s (|λ| ≈ {lam:.1f} 1/s)")
    check(g[-1] <= 1e-8 * lam, f"Newton's last |Re λ| = {g[-1]:.2e} 1/s <= 1e-8 |λ|")
    rc, _ = run("onset", deck, "-o", work / "onset_rf", "--quiet", "--refine", "regula-falsi")
    rf = json.loads((work / "onset_rf" / "summary.json").read_text())
    check(rc == 0 and rf["onset_refined_by"] == "regula_falsi" and rf["hopf_newton_iterations"] == 0,
          "--refine regula-falsi: no Newton")
    check(abs(rf["onset_pressure_pa"] - p) <= 0.01, f"Newton {p:.6f} Pa vs regula falsi {rf['onset_pressure_pa']:.6f}"
          f" Pa: within the 0.01 Pa bracket")
    # Regula falsi's Illinois steps overshoot its 0.01 Pa tolerance to a bracket of ~1e-6 Pa,
    # whose ends carry growth rates down to ~1e-10 1/s: the eigenvalue's round-off (~1e-12 |λ|)
    # that is, ~1e-8 Pa. Both roots must agree far below the tolerance, to 1e-6 Pa.
    check(abs(rf["onset_pressure_pa"] - p) <= 1e-6,
          f"Newton and regula falsi agree to 1e-6 Pa ({abs(rf['onset_pressure_pa'] - p):.2e} Pa)")
    check(abs(rf["onset_frequency_hz"] - f) <= 1e-4 * f, f"onset frequencies agree ({f:.6f} vs "
          f"{rf['onset_frequency_hz']:.6f} Hz)")
    # From a 500 Pa scan step Newton starts farther away: more iterates, the quadratic range shows.
    rc, _ = run("onset", deck, "-o", work / "onset_wide", "--quiet", "--p-step", 500)
    wide = json.loads((work / "onset_wide" / "summary.json").read_text())
    with open(work / "onset_wide" / "scan.csv") as fh:
        gw = [abs(float(r["growth_rate_1_s"])) for r in csv.DictReader(fh) if r["phase"] == "newton"]
    print("info Newton from a 500 Pa bracket, |Re λ|: " + ", ".join(f"{x:.3e}" for x in gw))
    check(rc == 0 and wide["onset_refined_by"] == "newton" and abs(wide["onset_pressure_pa"] - p) <= 1e-3,
          f"from a 500 Pa bracket Newton finds the same onset ({wide.get('onset_pressure_pa')} Pa)")
    # Convergence order from the contraction ratios r_k = |g_{k+1}|/|g_k| over the steps above
    # round-off (|g_{k+1}| > 1e-11 |λ|): quadratic convergence (g_{k+1} ≈ C g_k²) gives
    # r_{k+1} ≈ r_k². Quadratic is asserted while r_{k+1} ≥ 1e-4; below, the O(δ²) ≈ 1e-6
    # error of the differenced dT/dp makes the steps linear with a tiny factor, and superlinear
    # (r_{k+1} ≤ 10 r_k^1.5) is asserted.
    ratios = [gw[k + 1] / gw[k] for k in range(len(gw) - 1) if gw[k + 1] > 1e-11 * lam]
    pairs = [(ratios[k], ratios[k + 1]) for k in range(len(ratios) - 1)]
    print("info ratios |g_k+1|/|g_k|: " + ", ".join(f"{x:.3e}" for x in ratios))
    check(len(ratios) >= 2 and all(r < 0.1 for r in ratios), "each Newton step cuts |Re λ| by > 10x")
    quad = [(a, b) for a, b in pairs if b >= 1e-4]
    check(len(quad) >= 1 and all(b <= 10 * a * a for a, b in quad),
          f"quadratic: r_k+1 <= 10 r_k^2 ({', '.join(f'{a:.2e} -> {b:.2e}' for a, b in quad)})")
    check(all(b <= 10 * a ** 1.5 for a, b in pairs), "superlinear over every step above round-off")
    rc, _ = run("onset", deck, "-o", work / "onset_narrow", "--quiet", "--p-min", 50, "--p-max", 120)
    s2 = json.loads((work / "onset_narrow" / "summary.json").read_text())
    check(rc == 0 and s2["onset_found"] is False, "no onset below 120 Pa: exit 0, onset_found false")
    for args, code, what in [
        (("onset",), 2, "no deck"),
        (("onset", deck, "--p-min", "abc"), 2, "--p-min abc"),
        (("onset", deck, "--p-min", "500", "--p-max", "100"), 2, "--p-max below --p-min"),
        (("onset", source / "no_such_deck.toml"), 1, "missing deck"),
        # Y_c = y_max + 0.05 mm: the swollen fold (v = 1.3) reaches beyond it already at rest.
        (("onset", deck, "--set", "flow.contact_offset=2.5e-4"), 3, "a state in contact"),
    ]:
        rc, log = run(*args, "-o", work / "onset_bad", "--quiet")
        check(rc == code, f"{what}: exit {code} (got {rc})")
    s = json.loads((work / "onset_bad" / "summary.json").read_text())
    check(s["status"] == "failed" and "in contact" in s["failure"], "the contact refusal is in summary.json")


def component(t, x, f, t0, t1):
    """Amplitude of x's component at frequency f over [t0, t1] (Hann window, mean removed)."""
    seg = [(ti, xi) for ti, xi in zip(t, x) if t0 <= ti < t1]
    n = len(seg)
    m = sum(xi for _, xi in seg) / n
    c = s = 0.0
    for i, (ti, xi) in enumerate(seg):
        w = (xi - m) * (0.5 - 0.5 * math.cos(2 * math.pi * i / (n - 1)))
        c += w * math.cos(2 * math.pi * f * ti)
        s += w * math.sin(2 * math.pi * f * ti)
    return 4 * math.hypot(c, s) / n


def part_time_runs():
    for v in ("1.0", "1.3"):
        out = work / f"onset_v{v}"
        rc, _ = run("onset", deck, "-o", out, "--quiet", "--set", f"params.v={v}")
        s = json.loads((out / "summary.json").read_text())
        check(rc == 0 and s["onset_found"], f"v = {v}: onset found")
        p, f = s["onset_pressure_pa"], s["onset_frequency_hz"]
        print(f"info v = {v}: onset {p:.3f} Pa, {f:.3f} Hz")
        for fac in (0.9, 1.1):
            run_dir = work / f"run_v{v}_{fac}"
            rc, log = run("run", deck, "-o", run_dir, "--quiet", "--set", f"params.v={v}", "--set",
                          f"flow.p_sub={p * fac!r}", "--set", "time.t_end=0.15", "--set", "output.fields_every=0")
            check(rc == 0, f"v = {v}, {fac} x onset: the run completes (rc {rc})")
            with open(run_dir / "timeseries.csv") as fh:
                rows = list(csv.DictReader(fh))[::4]
            t = [float(r["t_s"]) for r in rows]
            w = [float(r["glottal_width_m"]) for r in rows]
            contact = max(float(r["contact_force_n_per_m"]) for r in rows)
            check(contact == 0.0, f"v = {v}, {fac} x onset: no contact (max force {contact})")
            a0, a1 = component(t, w, f, 0.0, 0.03), component(t, w, f, 0.075, 0.105)
            ratio = a1 / a0
            if fac < 1:
                check(ratio < 0.9, f"v = {v}, 0.9 x onset: the {f:.1f} Hz component decays ({a0:.3g} -> {a1:.3g} m)")
            else:
                check(ratio > 1.1, f"v = {v}, 1.1 x onset: the {f:.1f} Hz component grows ({a0:.3g} -> {a1:.3g} m)")
                # The early frequency: the peak of the width's spectrum over 0.03-0.15 s, on a
                # 0.05 Hz grid between 0.5 f and 2 f.
                grid = [0.5 * f + 0.05 * k for k in range(int(1.5 * f / 0.05))]
                amps = [component(t, w, g, 0.03, 0.15) for g in grid]
                f_run = grid[max(range(len(grid)), key=amps.__getitem__)]
                err = abs(f_run - f) / f
                check(err < 0.02, f"v = {v}: time run's early frequency {f_run:.2f} Hz vs onset {f:.2f} Hz "
                                  f"({100 * err:.2f} %)")


def part_sweep():
    out = work / "onset_sweep"
    rc, log = run("sweep", source / "tests" / "analysis" / "onset_study.toml", "-o", out, "-j", 1)
    check(rc == 0, f"vfsim sweep over onset exits 0 (got {rc}: {log[-300:]})")
    with open(out / "study.csv") as fh:
        rows = list(csv.DictReader(fh))
    check(len(rows) == 2 and "onset_pressure_pa" in rows[0], "study.csv: two cases with onset_pressure_pa")
    for r in rows:
        v = r.get("v") or r.get("params.v")
        single = work / f"onset_single_{v}"
        run("onset", deck, "-o", single, "--quiet", "--set", f"params.v={v}")
        s = json.loads((single / "summary.json").read_text())
        check(float(r["onset_pressure_pa"]) == s["onset_pressure_pa"],
              f"v = {v}: the sweep's onset pressure {r['onset_pressure_pa']} is the single run's")
    # `vfsim plot` draws the onset figure from the sweep (when matplotlib is there).
    has_mpl = subprocess.run(["/usr/bin/python3", "-I", "-c", "import matplotlib"], capture_output=True).returncode == 0
    if has_mpl:
        rc, log = run("plot", out, "-o", work / "onset_figures")
        fig = work / "onset_figures" / "fig_onset.png"
        check(rc == 0 and fig.is_file() and fig.stat().st_size > 15000,
              f"vfsim plot on the onset sweep writes fig_onset.png (rc {rc}: {log[-200:]})")
    else:
        print("skip vfsim plot: /usr/bin/python3 has no matplotlib")


{"cli": part_cli, "time_runs": part_time_runs, "sweep": part_sweep}[part]()
print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
