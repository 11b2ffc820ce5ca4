#!/usr/bin/python3
"""Swapping the laws of the default deck from the command line, with the same binary.

    check_swap.py VFSIM SOURCE_DIR WORK_DIR [--t-end T] [--report]

Runs inputs/decks/m5_swelling.toml four times with `--set time.t_end=T`:
    svk        as shipped (swelling_svk, bernoulli_separation)
    neohookean region.0/1.material.type=swelling_neohookean
    fixed      flow replaced by bernoulli_fixed_separation separating at "separation-inf" (a
               whole-table override: the shipped [flow] has r_sep, which that model does not
               declare)
    both       both swaps
and checks that each completes (exit 0, "status": "completed", every step written) and that
the resolved deck records the swapped types. With --report it prints, per run, the static
cover area, the prephonatory gap and the dominant frequency of glottal_width_m over the last
half of the run (peak of the periodogram of the mean-removed signal, refined by parabolic
interpolation). Python 3 standard library only (numpy is used for the frequency if present).
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tomllib

NH = ["region.0.material.type=swelling_neohookean", "region.1.material.type=swelling_neohookean"]
# Separation at P10 ("separation-inf", the end of the medial surface, next to the glottal
# minimum), or at the narrowest section upstream of it when the glottis diverges before P10
# (see flows/bernoulli_fixed_separation/README.md).
FIXED = ['flow={type="bernoulli_fixed_separation", facets="pressure", p_sub=300.0, p_sup=0.0, rho_air=1.2, '
         'separation_point="separation-inf"}']
CASES = {"svk": [], "neohookean": NH, "fixed": FIXED, "both": NH + FIXED}


def dominant_frequency(t, y):
    """Frequency (Hz) of the largest peak of |DFT|² of y − mean(y), sampled at constant dt."""
    n = len(y)
    dt = (t[-1] - t[0]) / (n - 1)
    m = sum(y) / n
    z = [v - m for v in y]
    try:
        import numpy as np
        spec = np.abs(np.fft.rfft(np.array(z) * np.hanning(n))) ** 2
        spec = list(spec)
    except ImportError:  # plain DFT on the lowest 400 bins
        spec = []
        for k in range(min(n // 2, 400)):
            re_ = sum(z[j] * math.cos(2 * math.pi * k * j / n) for j in range(n))
            im_ = sum(z[j] * math.sin(2 * math.pi * k * j / n) for j in range(n))
            spec.append(re_ * re_ + im_ * im_)
    k = max(range(1, len(spec) - 1), key=lambda i: spec[i])
    a, b, c = spec[k - 1], spec[k], spec[k + 1]
    shift = 0.5 * (a - c) / (a - 2 * b + c) if (a - 2 * b + c) != 0 else 0.0
    return (k + shift) / (n * dt)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("vfsim")
    ap.add_argument("source")
    ap.add_argument("work")
    ap.add_argument("--t-end", type=float, default=0.02)
    ap.add_argument("--report", action="store_true")
    a = ap.parse_args()
    deck = os.path.join(a.source, "inputs", "decks", "m5_swelling.toml")
    with open(deck, "rb") as f:
        dt = tomllib.load(f)["time"]["dt"]
    steps = round(a.t_end / dt)
    failed = []
    rows = []
    env = dict(os.environ)
    env.pop("VFSIM_PLUGIN_PATH", None)
    for name, sets in CASES.items():
        out = os.path.join(a.work, name)
        cmd = [a.vfsim, "run", deck, "-o", out, "--quiet", "--set", f"time.t_end={a.t_end}"]
        for s in sets:
            cmd += ["--set", s]
        r = subprocess.run(cmd, capture_output=True, text=True, env=env)
        ok = r.returncode == 0
        summary = {}
        if ok:
            summary = json.load(open(os.path.join(out, "summary.json")))
            ok = summary.get("status") == "completed" and summary.get("steps") == steps
            with open(os.path.join(out, "deck.resolved.toml"), "rb") as f:
                resolved = tomllib.load(f)
            mats = {reg["material"]["type"] for reg in resolved["region"]}
            want_mat = "swelling_neohookean" if name in ("neohookean", "both") else "swelling_svk"
            want_flow = "bernoulli_fixed_separation" if name in ("fixed", "both") else "bernoulli_separation"
            ok = ok and mats == {want_mat} and resolved["flow"]["type"] == want_flow
        print(("  ok    " if ok else "  FAIL  ") + f"{name}: exit {r.returncode}, status {summary.get('status')}, "
              f"steps {summary.get('steps')} (want {steps})" + ("" if ok else "\n" + r.stderr[-2000:]), flush=True)
        if not ok:
            failed.append(name)
            continue
        if a.report:
            with open(os.path.join(out, "timeseries.csv")) as f:
                data = list(csv.DictReader(f))
            t = [float(d["t_s"]) for d in data]
            w = [float(d["glottal_width_m"]) for d in data]
            half = len(t) // 2
            f0 = dominant_frequency(t[half:], w[half:])
            rows.append((name, summary["cover_area_swollen_m2"], summary["prephonatory_gap_m"], f0,
                         max(w[half:]), min(w[half:])))
    if rows:
        print("\ncase        cover_area_swollen_m2  prephonatory_gap_m  f0 (last half, Hz)  width max/min (last half, m)")
        for n, area, gap, f0, wmax, wmin in rows:
            print(f"{n:<11} {area:<22.6e} {gap:<19.6e} {f0:<19.2f} {wmax:.3e} / {wmin:.3e}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
