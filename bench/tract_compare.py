#!/usr/bin/env python3
"""Source–tract comparison of finished runs: voice measures with and without a vocal tract.

usage: bench/tract_compare.py RUN_DIR [RUN_DIR ...]

For each run folder (summary.json, timeseries.csv, timing.json) it prints f0 (glottal width),
SPL (the paper's monopole spl_db, its true-RMS spl_corrected_db, and radiated_spl_db from the
tract's radiated pressure at 1 m when there is one), the closed quotient, the glottal flow's
skewing and the time per step. On the averaging window W_A (n >= floor(N_t/2)), per cycle of the
glottal flow q (m²/s per unit depth) between its successive minima m_k, m_{k+1}:
  open phase   the samples where q > q_min + 5 % (q_peak - q_min) (q_min, q_peak of that cycle)
  skew         (t_peak - t_open) / (t_close - t_open): 0.5 symmetric, > 0.5 skewed to the right
  SQ           speed quotient (t_peak - t_open) / (t_close - t_peak)
both the median over the cycles. Cycles are delimited by the flow's peaks >= 0.8 max q on the
window, at most one per 0.6/f0 (f0_hz of the summary; formant ripple makes several per cycle).
Python 3 standard library only.
"""
import csv
import json
import os
import statistics
import sys


def load(run):
    with open(os.path.join(run, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(run, "timeseries.csv")) as f:
        rows = list(csv.reader(f))
    h = rows[0]
    cols = {k: [float(r[i]) for r in rows[1:]] for i, k in enumerate(h) if k in ("t_s", "flow_rate_m2_s")}
    timing = {}
    if os.path.isfile(os.path.join(run, "timing.json")):
        with open(os.path.join(run, "timing.json")) as f:
            timing = json.load(f)
    return s, cols, timing


def skewing(t, q, f0):
    n0 = len(q) // 2
    t, q = t[n0:], q[n0:]
    top = max(q)
    peaks = [i for i in range(1, len(q) - 1) if q[i] > q[i - 1] and q[i] >= q[i + 1] and q[i] >= 0.8 * top]
    # one peak per cycle: drop peaks closer than half the median spacing
    if len(peaks) < 3:
        return float("nan"), float("nan"), 0
    gaps = 1.2 / (f0 * (t[1] - t[0]))  # samples: peaks closer than 0.6 T are one cycle's ripple
    kept = [peaks[0]]
    for p in peaks[1:]:
        if p - kept[-1] > gaps / 2:
            kept.append(p)
        elif q[p] > q[kept[-1]]:
            kept[-1] = p
    minima = [min(range(a, b + 1), key=lambda i: q[i]) for a, b in zip(kept, kept[1:])]
    skews, sqs = [], []
    for m0, m1 in zip(minima, minima[1:]):
        pk = max(range(m0, m1 + 1), key=lambda i: q[i])
        qmin = min(q[m0], q[m1])
        thr = qmin + 0.05 * (q[pk] - qmin)
        i0 = next(i for i in range(m0, pk + 1) if q[i] > thr)
        i1 = next(i for i in range(m1, pk - 1, -1) if q[i] > thr)
        if i1 <= i0:
            continue
        skews.append((t[pk] - t[i0]) / (t[i1] - t[i0]))
        if t[i1] > t[pk]:
            sqs.append((t[pk] - t[i0]) / (t[i1] - t[pk]))
    if not skews:
        return float("nan"), float("nan"), 0
    return statistics.median(skews), statistics.median(sqs), len(skews)


def main():
    keys = [("f0_hz", "f0 (Hz)"), ("radiated_f0_hz", "f0 radiated (Hz)"), ("spl_db", "SPL monopole (dB)"),
            ("spl_corrected_db", "SPL monopole RMS (dB)"), ("radiated_spl_db", "SPL radiated (dB)"),
            ("closed_quotient", "closed quotient"), ("acoustic_power_w", "acoustic power (W)")]
    print("| run | " + " | ".join(k[1] for k in keys) + " | q max (m²/s) | skew | SQ | ms/step |")
    print("|---" * (len(keys) + 5) + "|")
    for run in sys.argv[1:]:
        s, c, timing = load(run)
        sk, sq, n = skewing(c["t_s"], c["flow_rate_m2_s"], s["f0_hz"])
        q = c["flow_rate_m2_s"][len(c["flow_rate_m2_s"]) // 2:]
        ms = 1e3 * timing.get("wall_time_s", float("nan")) / s.get("steps", float("nan"))
        vals = []
        for k, _ in keys:
            v = s.get(k)
            vals.append("–" if v is None else (f"{v:.4g}" if isinstance(v, float) else str(v)))
        print(f"| {os.path.basename(run.rstrip('/'))} | " + " | ".join(vals) +
              f" | {max(q):.4g} | {sk:.3f} ({n} cycles) | {sq:.3f} | {ms:.3f} |")


if __name__ == "__main__":
    main()
