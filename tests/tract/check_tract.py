#!/usr/bin/python3
"""The vocal tract through the CLI.

    check_tract.py VFSIM DECK_DIR SCRATCH_DIR

1. tract_pulse.toml (prescribed flow pulse → tract, 0.05 s): completes; tract_sections = 80;
   sound.wav exists and `sox --i` reads 44100 Hz, 1 channel, floor(t_end·44100)+1 samples,
   and summary.json's sound_frames/sound_rate_hz agree; the radiated pressure is not zero;
   the tract's p_g follows p_g = depth·Z0·q at the first level of the pulse (no backward wave yet).
2. An impossible section count (--set flow.1.length=0.1746): refused, the message names the
   block, the key, the numbers (N = 81.4…) and a length that works. The same length in a deck
   file: `vfsim check` refuses it naming the file and the key's line (and [time] dt's), and the
   run refuses it at that line before the static solve (no timeseries.csv).
3. area = "table" from a CSV next to a copy of the deck (a relative path): a uniform table gives
   byte for byte the timeseries of area = "uniform" with the same area.
4. m5_swelling_tract.toml, 0.02 s: completes; the flow's p_sup is the tract's p_g at the same
   level (tract_p_glottis_pa = tract_p_back_pa of the level before + Z·q, 1e-9 of max |p_g|);
   a run with --checkpoint-every 500 then --restart: summary.json, timeseries.csv and sound.wav
   byte for byte those of the uninterrupted run.
Python 3 standard library and sox.
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys

VFSIM, DECKS, SCRATCH = sys.argv[1:4]
failed = []


def check(ok, what):
    print(f"  {'ok  ' if ok else 'FAIL'} {what}", flush=True)
    if not ok:
        failed.append(what)
    return ok


def run(deck, out, sets=(), extra=(), fresh=True):
    if fresh and os.path.isdir(out):
        shutil.rmtree(out)
    cmd = [VFSIM, "run", deck, "-o", out, "-q"]
    for s in sets:
        cmd += ["--set", s]
    return subprocess.run(cmd + list(extra), capture_output=True, text=True, timeout=900)


def read(out, name):
    with open(os.path.join(out, name), "rb") as f:
        return f.read()


def columns(out):
    with open(os.path.join(out, "timeseries.csv")) as f:
        rows = list(csv.reader(f))
    return {h: [float(r[i]) for r in rows[1:]] for i, h in enumerate(rows[0])}


def sox_info(path):
    info = {}
    for flag, key in (("-r", "rate"), ("-c", "channels"), ("-s", "samples"), ("-D", "duration")):
        p = subprocess.run(["sox", "--i", flag, path], capture_output=True, text=True)
        info[key] = p.stdout.strip() if p.returncode == 0 else None
    return info


def main():
    os.makedirs(SCRATCH, exist_ok=True)
    pulse_deck = os.path.join(DECKS, "tract_pulse.toml")
    pulse = os.path.join(SCRATCH, "pulse")
    p = run(pulse_deck, pulse)
    if not check(p.returncode == 0, f"tract_pulse.toml completes (exit {p.returncode}) {p.stderr[-600:]}"):
        return 1
    s = json.loads(read(pulse, "summary.json"))
    check(s.get("tract_sections") == 80, f"tract_sections = 80 (got {s.get('tract_sections')})")
    wav = os.path.join(pulse, "sound.wav")
    if check(os.path.isfile(wav), "sound.wav written"):
        frames = int(0.05 * 44100) + 1
        info = sox_info(wav)
        check(info["rate"] == "44100", f"sox --i: rate 44100 (got {info['rate']})")
        check(info["channels"] == "1", f"sox --i: 1 channel (got {info['channels']})")
        check(info["samples"] == str(frames), f"sox --i: {frames} samples (got {info['samples']})")
        check(info["duration"] is not None and abs(float(info["duration"]) - frames / 44100) < 1e-5,
              f"sox --i: duration {frames / 44100:.6f} s (got {info['duration']})")
        check(s.get("sound_frames") == frames and s.get("sound_rate_hz") == 44100,
              f"summary sound_frames = {s.get('sound_frames')}, sound_rate_hz = {s.get('sound_rate_hz')}")
    c = columns(pulse)
    pr = c["tract_p_radiated_pa"]
    check(max(abs(v) for v in pr) > 1e-4, f"the radiated pressure is not zero (max |p_r| = {max(abs(v) for v in pr):.3g} Pa)")
    q, pg, z = c["prescribed_flow_rate_m2_s"], c["tract_p_glottis_pa"], c["tract_impedance_pa_s_m2"]
    first = next(n for n, v in enumerate(q) if v > 0)
    check(abs(pg[first] - z[first] * q[first]) <= 1e-9 * abs(pg[first]),
          f"first level of the pulse: p_g = depth·Z0·q ({pg[first]:.6g} vs {z[first] * q[first]:.6g} Pa)")
    for k in ("radiated_spl_db", "radiated_pressure_rms_pa", "acoustic_power_w", "lip_pressure_rms_pa"):
        check(k in s, f"summary has {k} = {s.get(k)}")

    bad = os.path.join(SCRATCH, "impossible")
    p = run(pulse_deck, bad, ["flow.1.length=0.1746"])
    msg = p.stderr
    check(p.returncode != 0, f"length = 0.1746 m at dt = 1.25e-5 s is refused (exit {p.returncode})")
    check("[[flow]] #2 (wra_tract)" in msg and "length = 0.1746" in msg and re.search(r"N = 81\.4", msg)
          and "length = 0.1715 m (N = 80)" in msg, f"the refusal names the block, key and numbers: {msg.strip()[-400:]}")

    # area table next to a copy of the deck, named relative to it
    tdir = os.path.join(SCRATCH, "table_deck")
    os.makedirs(tdir, exist_ok=True)
    with open(pulse_deck) as f:
        text = f.read()
    text = text.replace('file = "../m5/', 'file = "' + os.path.join(os.path.dirname(os.path.abspath(DECKS)), "m5") + "/")
    with open(os.path.join(tdir, "deck.toml"), "w") as f:
        f.write(text)
    with open(os.path.join(tdir, "uniform.csv"), "w") as f:
        f.write("# a uniform tube\nx_m,area_m2\n0.0,3e-4\n0.1715,3e-4\n")
    deck = os.path.join(tdir, "deck.toml")

    # `vfsim check` refuses an impossible section count at the key's line, with the numbers
    bad_deck = os.path.join(tdir, "impossible.toml")
    lines = text.splitlines(keepends=True)
    length_line = next(i for i, l in enumerate(lines) if l.startswith("length = 0.1715")) + 1
    dt_line = next(i for i, l in enumerate(lines) if l.startswith("dt = ")) + 1
    lines[length_line - 1] = "length = 0.1746          # m: N = 81.4 at dt = 1.25e-5 s\n"
    with open(bad_deck, "w") as f:
        f.write("".join(lines))
    p = subprocess.run([VFSIM, "check", bad_deck], capture_output=True, text=True, timeout=300)
    msg = p.stdout + p.stderr
    check(p.returncode != 0, f"vfsim check refuses length = 0.1746 m at dt = 1.25e-5 s (exit {p.returncode})")
    check(f"impossible.toml:{length_line}:" in msg and "[[flow]] #2 (wra_tract): length:" in msg
          and re.search(r"N = 81\.4", msg) and "length = 0.1715 m (N = 80)" in msg
          and f"[time] dt (" in msg and f"impossible.toml:{dt_line}:" in msg,
          f"check names the file, the key's line {length_line}, the numbers and [time] dt's line {dt_line}: "
          f"{msg.strip()[-500:]}")
    out = os.path.join(SCRATCH, "impossible_run")
    p = run(bad_deck, out)
    check(p.returncode != 0 and f"impossible.toml:{length_line}:" in p.stderr,
          f"the run refuses it at the same line (exit {p.returncode})")
    check(not os.path.isfile(os.path.join(out, "timeseries.csv")),
          "before the static solve: no timeseries.csv is started")
    a, b = os.path.join(SCRATCH, "table"), os.path.join(SCRATCH, "uniform")
    pa = run(deck, a, ['flow.1.area="table"', 'flow.1.area_file="uniform.csv"', "time.t_end=0.01"])
    pb = run(deck, b, ['flow.1.area="uniform"', "flow.1.area_m2=3e-4", "time.t_end=0.01"])
    check(pa.returncode == 0 and pb.returncode == 0, f"table and uniform runs complete ({pa.returncode}, {pb.returncode}) {pa.stderr[-300:]}")
    if pa.returncode == 0 and pb.returncode == 0:
        check(read(a, "timeseries.csv") == read(b, "timeseries.csv"),
              "area table (relative to the deck) of a uniform tube = area = \"uniform\", byte for byte")
        check(read(a, "timeseries.csv") != read(pulse, "timeseries.csv")[: len(read(a, "timeseries.csv"))],
              "and it differs from Story's neutral tract")

    coupled_deck = os.path.join(DECKS, "m5_swelling_tract.toml")
    sets = ["time.t_end=0.02", "output.fields_every=0"]
    ref = os.path.join(SCRATCH, "coupled")
    p = run(coupled_deck, ref, sets)
    if not check(p.returncode == 0, f"m5_swelling_tract.toml (0.02 s) completes (exit {p.returncode}) {p.stderr[-600:]}"):
        return 1
    c = columns(ref)
    q, pg, pb, z = c["flow_rate_m2_s"], c["tract_p_glottis_pa"], c["tract_p_back_pa"], c["tract_impedance_pa_s_m2"]
    scale = max(abs(v) for v in pg)
    worst = max(abs(pg[n] - (pb[n - 1] + z[n] * q[n])) for n in range(1, len(q)))
    check(scale > 1.0, f"the tract carries a pressure (max |p_g| = {scale:.3g} Pa)")
    check(worst <= 1e-9 * scale, f"p_g(n) = P_b(n−1) + Z q(n) at every level: the flow's p_sup is the tract's p_g "
          f"(max error {worst:.2e} Pa)")
    rs = os.path.join(SCRATCH, "restart")
    p = run(coupled_deck, rs, sets, ["--checkpoint-every", "500"])
    check(p.returncode == 0, f"with --checkpoint-every 500 (exit {p.returncode})")
    p = run(coupled_deck, rs, sets, ["--restart"], fresh=False)
    check(p.returncode == 0 and "step 1500" in p.stderr, f"--restart from step 1500 (exit {p.returncode}) {p.stderr[-300:]}")
    for f in ("summary.json", "timeseries.csv", "sound.wav"):
        check(read(rs, f) == read(ref, f), f"restarted through the tract: {f} byte for byte")

    print(f"FAIL: {len(failed)} check(s) failed" if failed else "PASS: all checks")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
