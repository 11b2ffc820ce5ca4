#!/usr/bin/python3
"""The 2.5D anterior–posterior tension deck (inputs/decks/m5_ap_tension.toml) raises f0.

    check_ap_tension.py VFSIM SOURCE_DIR WORK_DIR

m5_ap_tension.toml over 0.2 s (f0 from the glottal width on 0.1 … 0.2 s) with the fibre prestress
σ_m = params.muscle_stress = 10 kPa and 0, and m5_unswollen.toml (no AP term): the AP stiffness
2(μ + σ_m)/ℓ² per volume stiffens every mode, so f0 must rise from the run without it to σ_m = 0
(the shear modulus alone: about 1 %) and by more than 3 % more at 10 kPa (measured over 0.3 s:
145.85, 147.50, 155.49 Hz; over 0.2 s 146.00, 147.45, 155.62 Hz). Python 3 standard library only.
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


def f0(deck, name, sets):
    out = os.path.join(WORK, name)
    if os.path.isdir(out):
        shutil.rmtree(out)
    cmd = [VFSIM, "run", os.path.join(SOURCE, "inputs", "decks", deck), "-o", out, "-q", "--set", "time.t_end=0.2",
           "--set", "output.fields_every=0"]
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if not check(p.returncode == 0, f"{name}: the run completes (exit {p.returncode}) {p.stderr[-400:]}"):
        return float("nan")
    with open(os.path.join(out, "summary.json")) as f:
        v = json.load(f)["f0_hz"]
    print(f"  {name}: f0 = {v:.3f} Hz")
    return v


def main():
    os.makedirs(WORK, exist_ok=True)
    none = f0("m5_unswollen.toml", "no_ap", [])
    shear = f0("m5_ap_tension.toml", "ap_sigma_0", ["params.muscle_stress=0"])
    tense = f0("m5_ap_tension.toml", "ap_sigma_10kpa", [])
    check(none < shear < none * 1.03, f"the AP term alone (σ_m = 0) raises f0 a little: {none:.2f} -> {shear:.2f} Hz")
    check(tense > shear * 1.03, f"σ_m = 10 kPa raises f0 by more than 3 %: {shear:.2f} -> {tense:.2f} Hz")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
