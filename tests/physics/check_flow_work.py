#!/usr/bin/python3
"""Energy balance of the flow_work postprocessor on the unswollen M5 deck (models spec §5, §6 item 8).

    check_flow_work.py VFSIM SOURCE_DIR WORK_DIR

m5_unswollen.toml with a [[postprocess]] flow_work block, 0.3 s (W_A = 0.15 … 0.3 s, 21 whole
cycles of the steady oscillation), at Δt = 5e-5, 2.5e-5 and 1.25e-5 s. Over whole cycles the
elastic, kinetic and contact energies return, so the flow's work per cycle equals the viscous
dissipation per cycle up to the time discretisation (the staggered coupling's one-step pressure
lag). Checks: the flow does positive work; |flow_work_dissipated_fraction − 1| < 3 % at every Δt
(the spec's "a few per cent"), < 1 % at the decks' 1.25e-5 s, and it shrinks by more than 1.5×
at each halving of Δt (measured: 2.80 %, 1.16 %, 0.42 %). Python 3 standard library only.
"""
import json
import os
import shutil
import subprocess
import sys

VFSIM, SOURCE, WORK = sys.argv[1:4]
failed = []


def check(ok, what):
    print(f"  {'ok  ' if ok else 'FAIL'} {what}", flush=True)
    if not ok:
        failed.append(what)
    return ok


def main():
    os.makedirs(WORK, exist_ok=True)
    with open(os.path.join(SOURCE, "inputs", "decks", "m5_unswollen.toml")) as f:
        text = f.read()
    text = text.replace('file = "../m5/', 'file = "' + os.path.join(SOURCE, "inputs", "m5") + "/")
    text += '\n[[postprocess]]\ntype = "flow_work"\n'
    deck = os.path.join(WORK, "m5_flow_work.toml")
    with open(deck, "w") as f:
        f.write(text)
    errors = []
    for dt in ("5e-5", "2.5e-5", "1.25e-5"):
        out = os.path.join(WORK, "dt_" + dt)
        if os.path.isdir(out):
            shutil.rmtree(out)
        p = subprocess.run([VFSIM, "run", deck, "-o", out, "-q", "--set", "time.dt=" + dt, "--set", "time.t_end=0.3",
                            "--set", "output.fields_every=0"], capture_output=True, text=True, timeout=600)
        if not check(p.returncode == 0, f"dt = {dt} s: the run completes (exit {p.returncode}) {p.stderr[-400:]}"):
            return 1
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        w, d, frac = s["flow_work_per_cycle_j_m"], s["viscous_dissipation_per_cycle_j_m"], s["flow_work_dissipated_fraction"]
        print(f"  dt = {dt} s: {s['flow_work_cycles']:.0f} cycles, flow work {w:.6g} J/m, viscous dissipation "
              f"{d:.6g} J/m per cycle, fraction {frac:.6f}, mean power {s['flow_power_mean_w_m']:.6g} W/m")
        check(s["flow_work_cycles"] >= 15, f"dt = {dt} s: at least 15 whole cycles ({s['flow_work_cycles']})")
        check(w > 0 and s["flow_power_mean_w_m"] > 0, f"dt = {dt} s: the flow does positive work on the fold")
        check(abs(frac - 1) < 0.03, f"dt = {dt} s: work and dissipation per cycle balance within 3 % ({frac - 1:+.4f})")
        errors.append(abs(frac - 1))
    check(errors[-1] < 0.01, f"dt = 1.25e-5 s: within 1 % ({errors[-1]:.4f})")
    for a, b, dt in zip(errors, errors[1:], ("2.5e-5", "1.25e-5")):
        check(b < a / 1.5, f"halving dt to {dt} s shrinks the imbalance by more than 1.5x ({a:.4f} -> {b:.4f})")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
