#!/usr/bin/env python3
"""`vfsim modal` end to end (standard library only).

  --part cli             the default M5 deck: 20 modes, every output, the folder behaviour and
                         the exit statuses (usage 2, input 1, solver failure 3)
  --part free_vibration  M5 without flow, contact and viscosity, released from a small static
                         push: the peaks of the DFT of the probes' displacement lie within the
                         DFT resolution 1/T of `vfsim modal`'s frequencies

usage: check_modal.py VFSIM SOURCE_DIR WORK_DIR --part PART
"""
import csv
import json
import math
import pathlib
import re
import subprocess
import sys

vfsim, source, work = sys.argv[1], pathlib.Path(sys.argv[2]).resolve(), pathlib.Path(sys.argv[3])
part = sys.argv[sys.argv.index("--part") + 1]
deck = source / "inputs" / "decks" / "m5_swelling.toml"
failures = []
work.mkdir(parents=True, exist_ok=True)


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def run(*args):
    p = subprocess.run([vfsim, *map(str, args)], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def read_modes(folder):
    with open(folder / "modes.csv") as f:
        return list(csv.DictReader(f))


def part_cli():
    out = work / "modal_cli"
    rc, log = run("modal", deck, "-n", 20, "-o", out, "--quiet")
    check(rc == 0, f"vfsim modal on the default deck exits 0 (got {rc}: {log[-400:]})")
    s = json.loads((out / "summary.json").read_text())
    check(s["status"] == "completed" and s["analysis"] == "modal", "summary: status completed, analysis modal")
    f = [s[f"mode_{k}_frequency_hz"] for k in range(1, 21)]
    check(all(x > 0 for x in f) and f == sorted(f), f"20 positive ascending frequencies (f1 = {f[0]:.2f} Hz)")
    rows = read_modes(out)
    check(len(rows) == 20, "modes.csv has 20 rows")
    check(all(abs(float(r["frequency_hz"]) - x) <= 1e-9 * x for r, x in zip(rows, f)),
          "modes.csv and summary.json give the same frequencies")
    check(all(abs(float(r["share_x"]) + float(r["share_y"]) - 1) < 1e-9 for r in rows), "component shares sum to 1")
    vtus = sorted((out / "modes").glob("mode_*.vtu"))
    check(len(vtus) == 20, "20 mode shape files modes/mode_NNN.vtu")
    pvd = (out / "modes.pvd").read_text()
    check(pvd.count("<DataSet") == 20 and 'file="modes/mode_020.vtu"' in pvd, "modes.pvd lists the 20 files")
    check('Name="mode_shape"' in vtus[0].read_text(), "the VTU holds the mode_shape array")
    check((out / "deck.resolved.toml").is_file() and (out / "run.log").is_file(), "deck.resolved.toml and run.log")
    t = json.loads((out / "timing.json").read_text())
    print(f"info modal_s = {t['modal_s']:.3f} s, static_s = {t['static_s']:.3f} s, wall {t['wall_time_s']:.3f} s")

    # A second analysis into the same folder replaces the first one's files.
    rc, _ = run("modal", deck, "-n", 5, "-o", out, "--quiet")
    check(rc == 0 and len(list((out / "modes").glob("mode_*.vtu"))) == 5 and len(read_modes(out)) == 5,
          "a rerun with -n 5 leaves 5 modes (the earlier 20 removed)")
    rc, _ = run("modal", deck, "-o", work / "modal_set", "--quiet", "--set", "params.v=1.0")
    s10 = json.loads((work / "modal_set" / "summary.json").read_text())
    check(rc == 0 and s10["modes"] == 10, "--set applies and the default is 10 modes")

    for args, code, what in [
        (("modal",), 2, "no deck"),
        (("modal", deck, "-n", "0"), 2, "-n 0"),
        (("modal", deck, "--frobnicate"), 2, "unknown option"),
        (("modal", source / "no_such_deck.toml"), 1, "missing deck"),
        (("modal", deck, "--set", "params.nu=0.7"), 1, "invalid parameter (nu = 0.7)"),
        (("modal", deck, "--set", "static.load_steps=1", "--set", "newton.max_iterations=1"), 3, "a static solve that fails"),
    ]:
        rc, log = run(*args, "-o", work / "modal_bad", "--quiet")
        check(rc == code, f"{what}: exit {code} (got {rc}: {log.strip().splitlines()[-1] if log.strip() else ''})")
    s = json.loads((work / "modal_bad" / "summary.json").read_text())
    check(s["status"] == "failed" and "static solve failed" in s["failure"], "the static failure is in summary.json")


def free_vibration_decks():
    """The default deck without flow, contact, postprocessors and viscosity (undamped), with
    the probes as output; the `released` variant adds a small static-only push on the surface."""
    text = deck.read_text()
    blocks = re.split(r"(?m)^(?=\[)", text)
    keep = [b for b in blocks if not re.match(r"\[(flow|contact|output)\]|\[\[postprocess\]\]", b)]
    body = "".join(keep)
    body = re.sub(r"(?m)^viscosity = .*\n", "", body)
    body = body.replace('"../m5/', '"' + str(source / "inputs" / "m5") + "/")
    body = re.sub(r"(?m)^t_end = .*$", "t_end = 0.25", body)
    body = re.sub(r"(?m)^dt = .*$", "dt = 2.5e-5", body)
    body += '\n[output]\nprobes = "separation-inf,separation-sup"\nfields_every = 0\n'
    modal = work / "free_modal.toml"
    modal.write_text(body)
    released = work / "free_released.toml"
    released.write_text(body + '\n[[traction]]\nfacets = "pressure"\nvalue = [3.0, -6.0]\nactive = "static"\n')
    return modal, released


def dft_peaks(t, x, f_max, df):
    """|DFT| of x (mean removed, Hann window) on a grid of step df up to f_max; local maxima."""
    n = len(x)
    mean = sum(x) / n
    w = [(xi - mean) * 0.5 * (1 - math.cos(2 * math.pi * i / (n - 1))) for i, xi in enumerate(x)]
    dt = t[1] - t[0]
    freqs = [k * df for k in range(1, int(f_max / df))]
    amp = []
    for f in freqs:
        c, s = 0.0, 0.0
        step_c, step_s = math.cos(2 * math.pi * f * dt), math.sin(2 * math.pi * f * dt)
        cr, si = 1.0, 0.0
        for wi in w:
            c += wi * cr
            s += wi * si
            cr, si = cr * step_c - si * step_s, si * step_c + cr * step_s
        amp.append(math.hypot(c, s))
    peaks = [(amp[i], freqs[i]) for i in range(1, len(amp) - 1) if amp[i] > amp[i - 1] and amp[i] >= amp[i + 1]]
    return sorted(peaks, reverse=True)


def part_free_vibration():
    modal, released = free_vibration_decks()
    rc, log = run("modal", modal, "-n", 12, "-o", work / "free_modal", "--quiet")
    check(rc == 0, f"modal on the undamped deck (rc {rc}: {log[-300:]})")
    modes = [float(r["frequency_hz"]) for r in read_modes(work / "free_modal")]
    rc, log = run("run", released, "-o", work / "free_run", "--quiet")
    check(rc == 0, f"the released free-vibration run (rc {rc}: {log[-300:]})")
    with open(work / "free_run" / "timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    rows = rows[1::4]  # every 4th level: 1e-4 s, far above the modes' frequencies (Nyquist 5 kHz)
    t = [float(r["t_s"]) for r in rows]
    T = t[-1] - t[0]
    resolution = 1.0 / T
    print(f"info modal frequencies (Hz): {', '.join(f'{x:.2f}' for x in modes)}; DFT resolution {resolution:.2f} Hz")
    f_max = modes[-1]
    matched = set()
    for col in ("u_y_separation-inf_m", "u_y_separation-sup_m", "u_x_separation-inf_m", "u_x_separation-sup_m"):
        if col not in rows[0]:
            check(False, f"timeseries column {col}")
            continue
        x = [float(r[col]) for r in rows]
        peaks = dft_peaks(t, x, f_max, resolution / 8)
        top = peaks[0][0]
        strong = [f for a, f in peaks if a > 0.05 * top][:4]
        for f in strong:
            near = min(modes, key=lambda m: abs(m - f))
            matched.add(near)
            check(abs(near - f) <= resolution,
                  f"{col}: DFT peak at {f:.2f} Hz is within {resolution:.2f} Hz of mode {near:.2f} Hz")
    check(modes[0] in matched, f"the lowest mode ({modes[0]:.2f} Hz) shows in the time run")
    check(len(matched) >= 3, f"at least three distinct modes show in the time run ({sorted(matched)})")


{"cli": part_cli, "free_vibration": part_free_vibration}[part]()
print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
