#!/usr/bin/env python3
"""Writes three tiny synthetic sweep folders in the layout of `vfsim sweep`, for `vfsim plot`:

  OUT/grid/          v ∈ {1.0, 1.15, 1.3} × m_slope ∈ {0, −0.8} (grid keys params.v, params.m_slope)
  OUT/isolation/     variants no_mass_change, no_gap_change, geometry_only × v (grid key params.v
                     only: m_slope comes from each case's deck.resolved.toml)
  OUT/independence/  mesh.file × time.dt (2 meshes × 3 time steps), timeseries with contact
  OUT/onset/         a `vfsim onset` sweep: v ∈ {1.0 … 1.3} × m_slope ∈ {0, −0.8}, onset pressure
                     and frequency (one case without an onset in its range)

The numbers are made up but smooth, and follow the paper's trends (f0 drops 10 Hz at m = −0.8,
σ̂_vm dips then rises by 40 %, …), so that trends.md has something to confirm. Case names, the
variant "base" and the column order are those of `vfsim sweep`. Deliberate gaps: the grid has no
collision_pressure_max_pa at all (its panel must show a note), one grid row has an empty f0_hz
that only its summary.json holds, one grid case failed (only its static areas count), and one
isolation case is still pending (no folder). Standard library only.

    make_synthetic_sweep.py OUT
"""

import csv
import json
import math
import os
import sys

# Outer surface of the M5 GA3 geometry (physics-spec §2.1), in metres.
CM = 1e-2
P1, P12, P11, P10, P9, P8 = (0.0, 0.0), (0.3657914872355453, 0.4359333190533355), \
    (0.4728477602669499, 0.4893096078135399), (0.6768325948222129, 0.5), (0.7806981537033915, 0.4014352649197235), \
    (0.7806981537033915, 0.0)
C1, R1 = (0.4806981537033915, 0.3395151776003539), 0.15
C2, R2 = (0.6819981537033917, 0.4014352649197235), 0.0987

SUMMARY_KEYS = ["cover_area_ref_m2", "cover_area_swollen_m2", "total_area_swollen_m2", "prephonatory_gap_m",
                "f0_hz", "f0_std_hz", "spl_db", "spl_corrected_db", "glottal_width_amplitude_m", "vm_cover_mean_pa",
                "visc_diss_cover_mean_w_m3", "collision_pressure_mean_pa", "collision_pressure_max_pa",
                "contact_length_mean_m", "closed_quotient"]


def line(a, b, n):
    return [(a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n) for k in range(n)]


def arc(c, r, a, b, n):
    t0, t1 = math.atan2(a[1] - c[1], a[0] - c[0]), math.atan2(b[1] - c[1], b[0] - c[0])
    if t1 > t0:  # clockwise (over the top)
        t1 -= 2 * math.pi
    return [(c[0] + r * math.cos(t0 + (t1 - t0) * k / n), c[1] + r * math.sin(t0 + (t1 - t0) * k / n))
            for k in range(n)]


def surface():
    pts = line(P1, P12, 14) + arc(C1, R1, P12, P11, 6) + line(P11, P10, 10) + arc(C2, R2, P10, P9, 8) + \
        line(P9, P8, 10) + [P8]
    return [(x * CM, y * CM) for x, y in pts]


def write_case(folder, params, summary, v, with_series, series_scale=1.0, mesh="m5.msh", dt=1.25e-5,
               status="completed"):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "summary.json"), "w") as f:
        json.dump(dict(summary, status=status, y_mid_m=5.3e-3), f, indent=1)
    with open(os.path.join(folder, "deck.resolved.toml"), "w") as f:
        f.write("[params]\n" + "".join(f"{k} = {val!r}\n" for k, val in params.items()))
        f.write(f'\n[mesh]\nfile = "{mesh}"\n\n[time]\ndt = {dt!r}\n')
    # static surface: the medial part bulges along the outward normal, growing with v
    pts = surface()
    n = len(pts)
    with open(os.path.join(folder, "static_surface.csv"), "w") as f:
        f.write("index,X_m,Y_m,x_static_m,y_static_m\n")
        for i, (x, y) in enumerate(pts):
            a, b = pts[max(i - 1, 0)], pts[min(i + 1, n - 1)]
            tx, ty = b[0] - a[0], b[1] - a[1]
            L = math.hypot(tx, ty)
            nx, ny = -ty / L, tx / L
            s = i / (n - 1)
            bump = 1.5e-4 * (v - 1.0) / 0.3 * math.sin(math.pi * s) ** 2
            f.write(f"{i},{x:.9g},{y:.9g},{x + bump * nx:.9g},{y + bump * ny:.9g}\n")
    if with_series:
        with open(os.path.join(folder, "timeseries.csv"), "w") as f:
            f.write("t_s,newton_iterations,glottal_width_m,flow_rate_m2_s,contact_force_n_per_m,contact_length_m\n")
            for k in range(1001):
                t = 1e-4 * k
                ph = math.sin(2 * math.pi * 140 * t)
                gw = 4e-4 + 5e-4 * ph * min(1.0, t / 0.02)
                force = max(0.0, -ph) * 3.0 * series_scale if t > 0.02 else 0.0
                length = (1.2e-3 * series_scale if force > 0 else 0.0)
                f.write(f"{t:.6g},2,{gw:.6g},{max(gw, 0) * 8:.6g},{force:.6g},{length:.6g}\n")


def grid_values(v, m):
    x, s = v - 1.0, -m / 0.8
    ref = 6.887e-6
    cover = ref * (1 + 0.2 * x / 0.3 * (1 + 0.02 * s))
    drop = 0.3 + 0.2 * s
    b = (5 * 0.3 + drop) / 0.09
    c2 = 13.33 - 2.22 * s
    pc = 2500 * (1 - (1.5 + 0.5 * s) * x + 15 * x * x)
    return {
        "cover_area_ref_m2": ref,
        "cover_area_swollen_m2": cover,
        "total_area_swollen_m2": 2.8082e-5 + 1.05 * (cover - ref),
        "prephonatory_gap_m": 6e-4 - 1e-3 * x,
        "f0_hz": 146.3 - x / 0.3 * (7 + 3 * s),
        "f0_std_hz": 0.5,
        "spl_db": 70 + 5 * x - b * x * x,
        "spl_corrected_db": 66.6 + 5 * x - b * x * x,
        "glottal_width_amplitude_m": 1.07e-3 * (1 - x * (0.5 + 0.2 * s)),
        "vm_cover_mean_pa": 108 * (1 - 2 * x + c2 * x * x),
        "visc_diss_cover_mean_w_m3": 920 * (1 + x / 0.3 * (0.35 + 0.15 * s)),
        "collision_pressure_mean_pa": pc,
        "collision_pressure_max_pa": 3.2 * pc,
        "contact_length_mean_m": 1e-3 * (1 + 1.2 * x) * (1 - 0.03 * s * x / 0.3),
        "closed_quotient": 0.2 + 0.3 * x,
    }


def write_study(folder, grid_keys, rows, drop_columns=(), blank=None):
    """rows: (case, variant, {grid key: value}, summary dict[, status])."""
    os.makedirs(os.path.join(folder, "cases"), exist_ok=True)
    keys = [k for k in SUMMARY_KEYS if k not in drop_columns]
    with open(os.path.join(folder, "study.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["case", "variant"] + grid_keys + ["status"] + keys)
        for case, variant, g, summ, *status in rows:
            cells = [("" if blank == (case, k) or k not in summ else repr(summ[k])) for k in keys]
            w.writerow([case, variant] + [g[k] for k in grid_keys] + (status or ["completed"]) + cells)


def main():
    out = sys.argv[1]
    vs, ms = (1.0, 1.15, 1.3), (0.0, -0.8)

    rows = []
    for m in ms:
        for v in vs:
            case = f"base__v={v:.2f}__m_slope={m:.2f}"
            summ = grid_values(v, m)
            del summ["collision_pressure_max_pa"]  # not in the grid at all: its panel shows a note
            rows.append((case, "base", {"params.v": v, "params.m_slope": m}, summ))
            write_case(os.path.join(out, "grid", "cases", case), {"v": v, "m_slope": m}, summ, v, True)
    # a failed case: its static state only (the transient values must not be plotted)
    case = "base__v=1.15__m_slope=-1.60"
    summ = {k: x for k, x in grid_values(1.15, -1.6).items() if k.startswith("cover") or k.startswith("total")}
    rows.append((case, "base", {"params.v": 1.15, "params.m_slope": -1.6}, summ, "failed"))
    write_case(os.path.join(out, "grid", "cases", case), {"v": 1.15, "m_slope": -1.6}, summ, 1.15, False,
               status="failed")
    write_study(os.path.join(out, "grid"), ["params.v", "params.m_slope"], rows,
                drop_columns=("collision_pressure_max_pa",), blank=("base__v=1.15__m_slope=-0.80", "f0_hz"))

    # the 3D model: its summaries have flow_strips, areas are volumes (× 1.5 cm), contact areas
    rows = []
    for m in ms:
        for v in vs:
            case = f"base__v={v:.2f}__m_slope={m:.2f}"
            summ = grid_values(v, m)
            for k in ("cover_area_ref_m2", "cover_area_swollen_m2", "total_area_swollen_m2"):
                summ[k] *= 0.015
            summ["contact_length_mean_m"] *= 0.01
            rows.append((case, "base", {"params.v": v, "params.m_slope": m}, summ))
            write_case(os.path.join(out, "grid3d", "cases", case), {"v": v, "m_slope": m}, dict(summ, flow_strips=16),
                       v, False)
    write_study(os.path.join(out, "grid3d"), ["params.v", "params.m_slope"], rows)

    rows = []
    factor = {"no_mass_change": (0.97, 0.85, 0.9), "no_gap_change": (1.02, 0.9, 0.8), "geometry_only": (0.9, 0.6, 0.5)}
    for variant, (fv, fw, fp) in factor.items():
        m = 0.0 if variant == "geometry_only" else -0.8
        for v in vs:
            case = f"{variant}__v={v:.2f}"
            summ = grid_values(v, m)
            x = v - 1.0
            summ["vm_cover_mean_pa"] *= 1 + (fv - 1) * x / 0.3
            summ["visc_diss_cover_mean_w_m3"] = 920 * (1 + (summ["visc_diss_cover_mean_w_m3"] / 920 - 1) * fw)
            summ["collision_pressure_mean_pa"] = 2500 * (1 + (summ["collision_pressure_mean_pa"] / 2500 - 1) * fp)
            rows.append((case, variant, {"params.v": v}, summ))
            write_case(os.path.join(out, "isolation", "cases", case), {"v": v, "m_slope": m}, summ, v, False)
    rows.append(("no_gap_change__v=1.20", "no_gap_change", {"params.v": 1.2}, {}, "pending"))  # never ran
    write_study(os.path.join(out, "isolation"), ["params.v"], rows)

    rows = []
    for mesh, h in (("m5_cl1.00.msh", 1.0), ("m5_cl0.50.msh", 0.5)):
        for dt in (5e-5, 2.5e-5, 1.25e-5):
            f = 5e-5 / dt
            case = f"base__file={mesh}__dt={dt:.3g}"
            summ = grid_values(1.3, -1.6)
            summ["vm_cover_mean_pa"] *= 1 + 0.03 / f + 0.01 * h
            summ["visc_diss_cover_mean_w_m3"] *= 1 - 0.05 / f + 0.02 * h
            rows.append((case, "base", {"mesh.file": "../m5/" + mesh, "time.dt": dt}, summ))
            write_case(os.path.join(out, "independence", "cases", case), {"v": 1.3, "m_slope": -1.6}, summ, 1.3, True,
                       series_scale=1 + 0.04 / f + 0.02 * h, mesh="../m5/" + mesh, dt=dt)
    write_study(os.path.join(out, "independence"), ["mesh.file", "time.dt"], rows)
    write_onset_study(os.path.join(out, "onset"))


def write_onset_study(folder):
    """A sweep of `vfsim onset` over v × m_slope: onset pressure and frequency per case; the
    case v = 1.3, m_slope = 0 found no onset in its range (onset_found false, no values)."""
    keys = ["onset_found", "onset_pressure_pa", "onset_frequency_hz"]
    rows = []
    for m in (0.0, -0.8):
        for v in (1.0, 1.1, 1.2, 1.3):
            case = f"base__v={v:.2f}__m_slope={m:.2f}"
            x = v - 1.0
            summ = {"status": "completed", "analysis": "onset", "onset_found": True,
                    "onset_pressure_pa": 260.0 + 400.0 * x * (1 + m), "onset_frequency_hz": 120.0 - 60.0 * x * (1 - m)}
            if v == 1.3 and m == 0.0:
                summ = {"status": "completed", "analysis": "onset", "onset_found": False}
            os.makedirs(os.path.join(folder, "cases", case), exist_ok=True)
            with open(os.path.join(folder, "cases", case, "summary.json"), "w") as f:
                json.dump(summ, f)
            rows.append([case, "base", repr(v), repr(m), "completed"] +
                        [("" if k not in summ else repr(summ[k]) if not isinstance(summ[k], bool)
                          else str(summ[k]).lower()) for k in keys])
    with open(os.path.join(folder, "study.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["case", "variant", "params.v", "params.m_slope", "status"] + keys)
        w.writerows(rows)


if __name__ == "__main__":
    main()
