"""DIR/growth.csv of a growth study: one row per finished step, from the step folders alone (so
a resumed study writes the same bytes as an uninterrupted one). Numbers with repr() (exact).

Columns: step, T_h (step start, h), dT_h (h), p_sub_pa, x_pa (compensation Δp_sub, Pa),
y_target_pa, y_pa (voice output: p_rms of the last half, Pa), updates (Newton updates; voicing
runs = 2·updates + 1), window_samples (samples of the last-half window), f0_hz, spl_db (whole
record, paper recipe), then per region v_mean_<r> (volume mean), v_max_<r> of v_n, and
v_next_mean_<r>, v_next_max_<r> of v_{n+1}; damage_mean_w_m3 (volume mean over all cells),
damage_max_w_m3, R_d_max_per_h, R_h_min_per_h, dv_max (max_c |v_{n+1} − v_n|).
"""

import csv
import json
import os


def _row(sd, regions):
    with open(os.path.join(sd, "step.json"), encoding="utf-8") as f:
        rec = json.load(f)
    with open(os.path.join(sd, "rates.csv"), encoding="utf-8") as f:
        cells = list(csv.DictReader(f))
    row = {k: rec[k] for k in ("step", "T_h", "dT_h", "p_sub_pa", "x_pa", "y_target_pa", "y_pa", "updates")}
    row["window_samples"] = rec.get("window_samples")
    row["f0_hz"], row["spl_db"] = rec.get("f0_hz"), rec.get("spl_db")
    num = lambda c, k: float(c[k])  # noqa: E731
    for r in regions:
        mine = [c for c in cells if c["region"] == r]
        vol = sum(num(c, "measure") for c in mine)
        for key, col in (("v", "v"), ("v_next", "v_next")):
            row[f"{col}_mean_{r}"] = sum(num(c, "measure") * num(c, key) for c in mine) / vol
            row[f"{col}_max_{r}"] = max(num(c, key) for c in mine)
    vol = sum(num(c, "measure") for c in cells)
    row["damage_mean_w_m3"] = sum(num(c, "measure") * num(c, "damage") for c in cells) / vol
    row["damage_max_w_m3"] = max(num(c, "damage") for c in cells)
    row["R_d_max_per_h"] = max(num(c, "R_d_per_h") for c in cells)
    row["R_h_min_per_h"] = min(num(c, "R_h_per_h") for c in cells)
    row["dv_max"] = max(abs(num(c, "v_next") - num(c, "v")) for c in cells)
    return row


def write_growth_csv(out, model):
    steps = os.path.join(out, "steps")
    rows = []
    for name in sorted(os.listdir(steps)) if os.path.isdir(steps) else []:
        sd = os.path.join(steps, name)
        if os.path.exists(os.path.join(sd, "step.json")):
            rows.append(_row(sd, model.region_names))
    if not rows:
        return
    tmp = os.path.join(out, "growth.csv.partial")
    with open(tmp, "w", encoding="utf-8", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(list(rows[0].keys()))
        for r in rows:
            w.writerow([repr(v) if isinstance(v, float) else v for v in r.values()])
    os.replace(tmp, os.path.join(out, "growth.csv"))
