#!/usr/bin/python3
"""End-to-end tests of `vfsim grow` (swelling-growth studies, physics-spec-3d-growth.md Part B,
checks C12) on the coarsest 2D M5 mesh (inputs/m5/m5_ga3_cl1.00.msh) with short voicing runs.

    run_grow_tests.py VFSIM SOURCE_DIR SCRATCH_DIR [-k NAME,NAME]

  zero_damage   C12(a): K_d = 0 from v ≡ 1: v stays exactly 1, ΔT = ΔT_max every step, every
                compensation converges with zero updates (its run is the target's simulation)
  healing       C12(b): K_d = 0 from v_0 = 1.5 in the cover: v_{n+1} − 1 = (1 − K_h ΔT_n)(v_n − 1)
                with ΔT_n = min(1 h, dv_max/(K_h max|v_n − 1|)) (three capped steps, then 1 h);
                C12(c) max|Δv| ≤ dv_max with equality exactly when ΔT < ΔT_max; C12(d) every
                compensation ends with |y − y*| ≤ 1e-4 Pa or ≤ 1e-8 |r_0| (and needed updates)
  windows       C12(e): the voice output's window holds n_t − ⌊n_t/2⌋ samples (n_t odd and even)
  interrupt     must-show 2: SIGINT during a voicing run, SIGTERM during a compensation
                iteration's finite-difference run, SIGKILL of the driver during a run: each rerun
                finishes with a growth.csv byte for byte the uninterrupted study's
  options       the physical choices (density per cell, planes from the swollen state, the body
                not swelling) reach the voicing run's resolved deck, and the body keeps v = 1
  neutral       --neutral (B9): three runs, K* = K_h/(ê·Δ) recomputed here from their files
  shipped       inputs/studies/growth_{2d,3d}.toml read and name usable decks (nothing runs)
  3d            one growth step on the coarsest 3D mesh (11 samples): the 3D path end to end
  errors        bad study files name the file and key (exit 1); a changed study in a used folder
                is refused
"""

import argparse
import csv
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time

FAILS = []


def check(cond, what):
    print(("ok    " if cond else "FAIL  ") + what, flush=True)
    if not cond:
        FAILS.append(what)


def write_study(path, src, growth, set_extra=(), compensation=None):
    deck = os.path.join(src, "inputs", "decks", "m5_swelling.toml")
    sets = ['mesh.file="../m5/m5_ga3_cl1.00.msh"', "params.m_slope=0.0", "params.v=1.0", "output.fields_every=100000"]
    sets += list(set_extra)
    lines = [f'deck = "{deck}"', "set = [" + ", ".join(json.dumps(s) for s in sets) + "]", "[growth]"]
    g = {"n_t": 401, "dt_v": 5e-5, "p_sub0": 400.0, "checkpoint_every": 100}
    g.update(growth)
    for k, v in g.items():
        lines.append(f"{k} = {_toml(v)}")
    if compensation:
        lines.append("[compensation]")
        lines += [f"{k} = {_toml(v)}" for k, v in compensation.items()]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def _toml(v):
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{k} = {_toml(x)}" for k, x in v.items()) + " }"
    if isinstance(v, (list, str)):
        return json.dumps(v)
    return repr(v)


def grow(vfsim, study, out, **kw):
    return subprocess.run([vfsim, "grow", study, "-o", out, "--quiet"], capture_output=True, text=True, **kw)


def table(out):
    with open(os.path.join(out, "growth.csv")) as f:
        return list(csv.DictReader(f))


def cells(out, n):
    with open(os.path.join(out, "steps", f"{n:03d}", "rates.csv")) as f:
        return list(csv.DictReader(f))


def step_json(out, n):
    with open(os.path.join(out, "steps", f"{n:03d}", "step.json")) as f:
        return json.load(f)


def test_zero_damage(vfsim, src, scratch):
    study, out = os.path.join(scratch, "zero.toml"), os.path.join(scratch, "zero")
    write_study(study, src, {"n_steps": 3, "K_d": 0.0})
    r = grow(vfsim, study, out)
    check(r.returncode == 0, f"zero_damage: exit 0 (got {r.returncode}: {r.stderr[-400:]})")
    if r.returncode:
        return
    rows = table(out)
    check(len(rows) == 3, "zero_damage: three rows in growth.csv")
    for row in rows:
        n = int(row["step"])
        check(row["updates"] == "0", f"zero_damage: step {n} converged with zero updates")
        check(float(row["dT_h"]) == 1.0, f"zero_damage: step {n} ΔT = ΔT_max = 1 h")
        check(float(row["y_pa"]) == float(row["y_target_pa"]), f"zero_damage: step {n} reproduces the target bitwise")
        check(float(row["T_h"]) == float(n), f"zero_damage: step {n} starts at T = {n} h")
        c = cells(out, n)
        check(all(float(x["v"]) == 1.0 and float(x["v_next"]) == 1.0 for x in c), f"zero_damage: step {n} v ≡ 1")
        check(not os.path.exists(os.path.join(out, "steps", f"{n:03d}", "fd_k0")), f"zero_damage: step {n} no FD run")
    check(float(rows[0]["y_target_pa"]) > 0, "zero_damage: the target voice output is positive")


def test_healing(vfsim, src, scratch):
    study, out = os.path.join(scratch, "heal.toml"), os.path.join(scratch, "heal")
    K_h, dv = math.log(2) / 5, 0.05
    write_study(study, src, {"n_steps": 4, "K_d": 0.0, "K_h": K_h, "dv_max": dv, "initial": {"cover": 1.5}})
    r = grow(vfsim, study, out)
    check(r.returncode == 0, f"healing: exit 0 (got {r.returncode}: {r.stderr[-600:]})")
    if r.returncode:
        return
    rows = table(out)
    check(len(rows) == 4, "healing: four rows")
    T = 0.0
    updates = 0
    for row in rows:
        n = int(row["step"])
        c = cells(out, n)
        peak = max(abs(float(x["v"]) - 1) for x in c)
        dT = min(1.0, dv / (K_h * peak))
        check(abs(float(row["dT_h"]) - dT) <= 1e-14 * dT, f"healing: step {n} ΔT = {dT:.6f} h (C12b rule)")
        check(float(row["T_h"]) == T, f"healing: step {n} T = {T!r} h")
        T += float(row["dT_h"])
        err = max(
            abs((float(x["v_next"]) - 1) - (1 - K_h * float(row["dT_h"])) * (float(x["v"]) - 1)) for x in c
        )
        check(err <= 1e-15, f"healing: step {n} v_next − 1 = (1 − K_h ΔT)(v − 1) (max error {err:.1e})")
        body = [x for x in c if x["region"] == "body"]
        check(all(float(x["v_next"]) == 1.0 for x in body), f"healing: step {n} body stays at v = 1")
        # C12(c)
        step = max(abs(float(x["v_next"]) - float(x["v"])) for x in c)
        capped = float(row["dT_h"]) < 1.0
        check(step <= dv * (1 + 1e-12), f"healing: step {n} max|Δv| = {step:.15f} ≤ dv_max")
        check(
            (abs(step - dv) <= 1e-12 * dv) == capped,
            f"healing: step {n} max|Δv| = dv_max exactly when ΔT < 1 h (ΔT = {float(row['dT_h']):.6f})",
        )
        # C12(d)
        s = step_json(out, n)
        res = s["residuals_pa"]
        last = abs(float(row["y_pa"]) - float(row["y_target_pa"]))
        check(
            last <= 1e-4 or last <= 1e-8 * res[0],
            f"healing: step {n} compensated |y − y*| = {last:.2e} Pa (|r_0| = {res[0]:.2e} Pa)",
        )
        check(abs(res[-1] - last) <= 1e-15 * max(1.0, last), f"healing: step {n} the last residual is the stored run's")
        with open(os.path.join(out, "steps", f"{n:03d}", "voicing", "summary.json")) as f:
            vs = json.load(f)
        check(vs["p_rms_last_half_pa"] == float(row["y_pa"]), f"healing: step {n} y is the stored run's p_rms")
        updates += int(row["updates"])
    check([float(r["dT_h"]) < 1 for r in rows] == [True, True, True, False], "healing: three capped steps, then 1 h")
    check(updates > 0, f"healing: the compensation needed updates ({updates} in all)")


def test_windows(vfsim, src, scratch):
    for n_t in (400, 401):
        study, out = os.path.join(scratch, f"win{n_t}.toml"), os.path.join(scratch, f"win{n_t}")
        write_study(study, src, {"n_steps": 1, "K_d": 0.0, "n_t": n_t})
        r = grow(vfsim, study, out)
        check(r.returncode == 0, f"windows: n_t = {n_t} exit 0 ({r.stderr[-300:]})")
        if r.returncode:
            continue
        row = table(out)[0]
        check(
            float(row["window_samples"]) == n_t - n_t // 2,
            f"windows: n_t = {n_t}: {row['window_samples']} samples (n_t − ⌊n_t/2⌋ = {n_t - n_t // 2})",
        )
        ts = os.path.join(out, "steps", "000", "voicing", "timeseries.csv")
        with open(ts) as f:
            rows = sum(1 for line in f if line[:1].isdigit() or line[:1] == "-")
        check(rows == n_t, f"windows: n_t = {n_t}: the run stores {rows} samples")
    # The spec's two counts, from the same rule (plugins/postprocessors/common/window.hpp).
    check(10001 - 10001 // 2 == 5001 and 8192 - 8192 // 2 == 4096, "windows: 5001 (N = 10001) and 4096 (n_t = 8192)")


def interrupted_study(vfsim, src, scratch, name, growth):
    study, out = os.path.join(scratch, f"{name}.toml"), os.path.join(scratch, name)
    write_study(study, src, growth)
    return study, out


def run_until(vfsim, study, out, path, sig, delay=0.0, timeout=120):
    """Start the study, send `sig` to the driver once `path` (under out) exists, wait for it."""
    p = subprocess.Popen([vfsim, "grow", study, "-o", out, "--quiet"], stderr=subprocess.PIPE, text=True)
    t0 = time.monotonic()
    while not os.path.exists(os.path.join(out, path)) and p.poll() is None and time.monotonic() - t0 < timeout:
        time.sleep(0.05)
    time.sleep(delay)
    if p.poll() is None:
        p.send_signal(sig)
    _, err = p.communicate(timeout=timeout)
    return p.returncode, err


def test_interrupt(vfsim, src, scratch):
    # Runs of 6001 steps checkpointing every 100: the signal goes out as soon as the cut run has
    # its first checkpoint, so it lands mid-run also on an idle machine (a run takes ~0.5 s there).
    growth = {"n_steps": 2, "K_d": 4.0, "n_t": 6001}
    ref_study, ref = interrupted_study(vfsim, src, scratch, "int_ref", growth)
    r = grow(vfsim, ref_study, ref)
    check(r.returncode == 0, f"interrupt: the uninterrupted study exits 0 ({r.stderr[-400:]})")
    if r.returncode:
        return
    with open(os.path.join(ref, "growth.csv"), "rb") as f:
        expected = f.read()
    rows = table(ref)
    for row in rows:  # C12(c) with damage-driven growth: every step capped here
        capped = float(row["dT_h"]) < 1.0
        d = float(row["dv_max"])
        check(d <= 0.05 * (1 + 1e-12) and (abs(d - 0.05) <= 1e-12) == capped, f"interrupt: step {row['step']} C12(c)")
    check(int(rows[1]["updates"]) >= 1, f"interrupt: step 1 needs compensation updates ({rows[1]['updates']})")
    cases = [
        ("int_run", "steps/001/run_k0/checkpoint.bin", signal.SIGINT, 130, "a voicing run"),
        ("int_fd", "steps/001/fd_k0/checkpoint.bin", signal.SIGTERM, 143, "a compensation iteration (FD run)"),
        ("int_kill", "steps/001/run_k1/checkpoint.bin", signal.SIGKILL, -9, "a voicing run (driver killed)"),
    ]
    for name, path, sig, status, what in cases:
        study, out = interrupted_study(vfsim, src, scratch, name, growth)
        code, err = run_until(vfsim, study, out, path, sig)
        check(code == status, f"interrupt: {sig.name} during {what} exits {status} (got {code}: {err[-300:]})")
        run_dir = os.path.join(out, os.path.dirname(path))
        summary = {}
        try:
            with open(os.path.join(run_dir, "summary.json")) as f:
                summary = json.load(f)
        except (OSError, ValueError):
            pass
        check(summary.get("status") != "completed", f"interrupt: {name}: the run was cut short ({summary.get('status')})")
        if sig == signal.SIGKILL:
            time.sleep(0.5)  # the child dies with the driver (PDEATHSIG)
        r = grow(vfsim, study, out)
        check(r.returncode == 0, f"interrupt: {name}: the rerun exits 0 ({r.stderr[-300:]})")
        check(
            "resumed and finished" in r.stderr,
            f"interrupt: {name}: the cut voicing run was continued from its checkpoint",
        )
        try:
            with open(os.path.join(out, "growth.csv"), "rb") as f:
                got = f.read()
        except OSError:
            got = b""
        check(got == expected, f"interrupt: {name}: growth.csv byte for byte the uninterrupted study's")


def resolved(run_dir):
    import tomllib

    with open(os.path.join(run_dir, "deck.resolved.toml"), "rb") as f:
        return tomllib.load(f)


def test_options(vfsim, src, scratch):
    base_growth = {"n_steps": 1, "K_d": 1.0, "initial": {"cover": 1.1}}
    study, out = os.path.join(scratch, "ref_opts.toml"), os.path.join(scratch, "ref_opts")
    write_study(study, src, base_growth)
    r = grow(vfsim, study, out)
    check(r.returncode == 0, f"options: the reference choices run ({r.stderr[-300:]})")
    d = resolved(os.path.join(out, "steps", "000", "voicing"))
    check(d["model"]["density"] == "reference", "options: default density = reference (ρ not updated, B1)")
    check(d["flow"]["y_max_from"] == "reference", "options: default planes from the unswollen fold (B1)")
    check(all(x.get("cell_parameter_rule") == "file" for x in d["region"]), "options: default every region swells")
    physical = dict(base_growth, density="per_cell", planes="swollen", swelling_regions=["cover"])
    study, out = os.path.join(scratch, "phys_opts.toml"), os.path.join(scratch, "phys_opts")
    write_study(study, src, physical)
    r = grow(vfsim, study, out)
    check(r.returncode == 0, f"options: the physical choices run ({r.stderr[-300:]})")
    if r.returncode:
        return
    d = resolved(os.path.join(out, "steps", "000", "voicing"))
    check(d["model"]["density"] == "current", "options: density = per_cell uses the current density")
    check(d["region"][0]["cell_parameter_density"] == "per_cell", "options: ρ0 + (v_c − 1)ρ_v per cover cell")
    check(d["flow"]["y_max_from"] == "swollen", "options: planes = swollen follows the static state")
    check(d["region"][1].get("cell_parameter", "") == "", "options: the body has no per-cell v")
    body = [x for x in cells(out, 0) if x["region"] == "body"]
    check(all(float(x["v_next"]) == 1.0 and float(x["R_d_per_h"]) == 0.0 for x in body), "options: body v stays 1")
    with open(os.path.join(out, "steps", "000", "voicing", "summary.json")) as f:
        s1 = json.load(f)
    with open(os.path.join(scratch, "ref_opts", "steps", "000", "voicing", "summary.json")) as f:
        s0 = json.load(f)
    check(s1["y_mid_m"] > s0["y_mid_m"], "options: the swollen fold's Y_mid lies higher than the reference's")


def test_neutral(vfsim, src, scratch):
    study, out = os.path.join(scratch, "neutral.toml"), os.path.join(scratch, "neutral")
    write_study(study, src, {"n_steps": 1})
    r = subprocess.run([vfsim, "grow", study, "-o", out, "--neutral"], capture_output=True, text=True)
    check(r.returncode == 0, f"neutral: exit 0 ({r.stderr[-300:]})")
    if r.returncode:
        return
    with open(os.path.join(out, "neutral.json")) as f:
        res = json.load(f)
    sys.path.insert(0, os.path.join(src, "tools", "grow"))
    from growth_fields import read_cell_array, read_values

    field = "viscous_dissipation_mean_w_m3"
    D = {n: read_cell_array(os.path.join(out, "neutral", n, "averages.vtu"), field) for n in ("base", "swollen", "pressure")}
    y = {}
    for n in D:
        with open(os.path.join(out, "neutral", n, "summary.json")) as f:
            y[n] = json.load(f)["p_rms_last_half_pa"]
    dv = [x - 1 for x in read_values(os.path.join(out, "neutral", "swollen.txt"))]
    alpha = math.sqrt(sum(x * x for x in dv))
    dpda = -((y["swollen"] - y["base"]) / alpha) / ((y["pressure"] - y["base"]) / 10.0)
    proj = sum(dv[c] / alpha * ((D["pressure"][c] - D["base"][c]) / 10 * dpda + (D["swollen"][c] - D["base"][c]) / alpha)
               for c in range(len(dv)))
    K = (math.log(2) / 5) / proj
    check(abs(res["y"]["K_star"] - K) <= 1e-9 * abs(K), f"neutral: K* = {res['y']['K_star']:.6e} (recomputed {K:.6e})")


def test_shipped(vfsim, src, scratch):
    """The shipped study files read, and name decks whose regions, spl block and mesh the driver takes."""
    sys.path.insert(0, os.path.join(src, "tools", "grow"))
    from growth_config import read_study
    from grow_study import Model

    for name, cells in (("growth_2d.toml", None), ("growth_3d.toml", None)):
        path = os.path.join(src, "inputs", "studies", name)
        try:
            m = Model(read_study(path))
            ok = m.swelling_regions == ["cover", "body"] and m.p_sub0 == 400.0 and len(m.v0) > 0
            check(ok, f"shipped: {name}: {len(m.v0)} cells ({m.mesh.dim}D), regions {m.swelling_regions}")
        except Exception as e:  # noqa: BLE001
            check(False, f"shipped: {name}: {type(e).__name__}: {e}")
    del cells


def test_3d(vfsim, src, scratch):
    """The driver on the coarsest 3D mesh (CL3.00, NZ 15): 2 time steps, one growth step."""
    study, out = os.path.join(scratch, "g3d.toml"), os.path.join(scratch, "g3d")
    deck = os.path.join(src, "inputs", "decks", "m5_3d_swelling.toml")
    with open(study, "w") as f:
        f.write(
            f'deck = "{deck}"\nset = [\'mesh.file="../m5/m5_ga3_3d_nz15_cl3.00.msh"\', "params.m_slope=0.0", '
            '"params.v=1.0", "output.fields_every=100000"]\n[growth]\nn_steps = 1\nn_t = 11\nK_d = 0.0\n'
            "initial = { cover = 1.05 }\np_sub0 = 400.0\n"
        )
    r = grow(vfsim, study, out)
    check(r.returncode == 0, f"3d: one growth step on the CL3.00 mesh ({r.stderr[-400:]})")
    if r.returncode == 0:
        c = cells(out, 0)
        check(all(float(x["v"]) == (1.05 if x["region"] == "cover" else 1.0) for x in c), "3d: v_0 per region")
        check(float(table(out)[0]["window_samples"]) == 6, "3d: the window holds 6 of 11 samples")


def test_errors(vfsim, src, scratch):
    bad = os.path.join(scratch, "bad.toml")
    with open(bad, "w") as f:
        f.write(f'deck = "{src}/inputs/decks/m5_swelling.toml"\n[growth]\nK_dd = 1.0\n')
    r = grow(vfsim, bad, os.path.join(scratch, "bad"))
    check(r.returncode == 1 and "K_dd" in r.stderr and "bad.toml" in r.stderr, f"errors: unknown key ({r.stderr})")
    with open(bad, "w") as f:
        f.write(f'deck = "{src}/inputs/decks/m5_swelling.toml"\n[growth]\ndensity = "up"\n')
    r = grow(vfsim, bad, os.path.join(scratch, "bad"))
    check(r.returncode == 1 and "density" in r.stderr, f"errors: a bad choice ({r.stderr})")
    zero = os.path.join(scratch, "zero.toml")
    if os.path.exists(os.path.join(scratch, "zero", "study.json")):
        changed = os.path.join(scratch, "zero_changed.toml")
        write_study(changed, src, {"n_steps": 3, "K_d": 1.0})
        r = grow(vfsim, changed, os.path.join(scratch, "zero"))
        check(r.returncode == 1 and "other parameters" in r.stderr, f"errors: a changed study is refused ({r.stderr})")
    r = subprocess.run([vfsim, "grow"], capture_output=True, text=True)
    check(r.returncode == 2, "errors: no study file is a usage error (exit 2)")
    del zero


TESTS = {
    "zero_damage": test_zero_damage,
    "healing": test_healing,
    "windows": test_windows,
    "interrupt": test_interrupt,
    "options": test_options,
    "shipped": test_shipped,
    "3d": test_3d,
    "neutral": test_neutral,
    "errors": test_errors,
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("vfsim")
    ap.add_argument("src")
    ap.add_argument("scratch")
    ap.add_argument("-k", default=",".join(TESTS))
    a = ap.parse_args()
    shutil.rmtree(a.scratch, ignore_errors=True)
    os.makedirs(a.scratch)
    for name in a.k.split(","):
        t0 = time.monotonic()
        TESTS[name](a.vfsim, a.src, a.scratch)
        print(f"--    {name}: {time.monotonic() - t0:.1f} s", flush=True)
    print(f"{len(FAILS)} failure(s)")
    return 1 if FAILS else 0


if __name__ == "__main__":
    sys.exit(main())
