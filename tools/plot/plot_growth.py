"""vfsim plot on a `vfsim grow` folder (growth.csv + steps/NNN/): the figures of a growth study.

    fig_growth.png          against slow time T (h): mean and max v per region, the compensated
                            p_sub (Pa), the voice output y and its target (Pa), the damage rate
                            (volume mean and max, W m⁻³)
    fig_swelling_NNN.png    the swelling field v_n per cell of step NNN on the mesh (2D: the
                            section; 3D: the tetrahedra cut by the mid-plane z = z_mid, drawn
                            as their (x, y) triangles of the nodes nearest the plane)
The mesh comes from the converged voicing run's averages.vtu (points and cells, the kernel's
cell order), v from steps/NNN/rates.csv. Called by plot_study.py when a DIR holds growth.csv.
"""

import csv
import os
import xml.etree.ElementTree as ET


def _rows(folder):
    with open(os.path.join(folder, "growth.csv")) as f:
        return list(csv.DictReader(f))


def _mesh(vtu):
    """(points [(x, y, z)], cells [[node ids]]) of an ASCII .vtu."""
    root = ET.parse(vtu).getroot()
    piece = next(root.iter("Piece"))
    pts = [float(t) for t in next(piece.iter("Points")).find("DataArray").text.split()]
    points = [tuple(pts[i : i + 3]) for i in range(0, len(pts), 3)]
    arrays = {a.get("Name"): a.text.split() for a in next(piece.iter("Cells")).iter("DataArray")}
    conn, offsets = [int(x) for x in arrays["connectivity"]], [int(x) for x in arrays["offsets"]]
    cells, start = [], 0
    for end in offsets:
        cells.append(conn[start:end])
        start = end
    return points, cells


def fig_growth(plt, folder, rows, out):
    T = [float(r["T_h"]) for r in rows]
    regions = sorted({k[len("v_mean_") :] for k in rows[0] if k.startswith("v_mean_")})
    fig, ax = plt.subplots(2, 2, figsize=(9, 6.5))
    for name in regions:
        ax[0, 0].plot(T, [float(r[f"v_mean_{name}"]) for r in rows], "o-", label=f"{name} mean")
        ax[0, 0].plot(T, [float(r[f"v_max_{name}"]) for r in rows], "s--", label=f"{name} max")
    ax[0, 0].set(xlabel="T (h)", ylabel="swelling v", title="swelling v_n at the step start")
    ax[0, 0].legend()
    ax[0, 1].plot(T, [float(r["p_sub_pa"]) for r in rows], "o-")
    ax[0, 1].set(xlabel="T (h)", ylabel="p_sub (Pa)", title="compensated subglottal pressure")
    ax[1, 0].plot(T, [float(r["y_pa"]) for r in rows], "o-", label="y (achieved)")
    ax[1, 0].plot(T, [float(r["y_target_pa"]) for r in rows], "k:", label="y* (target)")
    ax[1, 0].set(xlabel="T (h)", ylabel="p_rms, last half (Pa)", title="voice output")
    ax[1, 0].legend()
    ax[1, 1].plot(T, [float(r["damage_mean_w_m3"]) for r in rows], "o-", label="volume mean")
    ax[1, 1].plot(T, [float(r["damage_max_w_m3"]) for r in rows], "s--", label="max")
    ax[1, 1].set(xlabel="T (h)", ylabel="damage rate (W/m³)", title="damage rate of the compensated run")
    ax[1, 1].legend()
    fig.suptitle(f"growth study {os.path.basename(os.path.abspath(folder))}")
    fig.tight_layout()
    path = os.path.join(out, "fig_growth.png")
    fig.savefig(path)
    plt.close(fig)
    return path


def fig_swelling(plt, folder, step, out, vmin, vmax):
    sd = os.path.join(folder, "steps", f"{step:03d}")
    with open(os.path.join(sd, "rates.csv")) as f:
        v = [float(r["v"]) for r in csv.DictReader(f)]
    points, cells = _mesh(os.path.join(sd, "voicing", "averages.vtu"))
    from matplotlib.collections import PolyCollection

    polys, values = [], []
    if len(cells[0]) == 3:
        for c, nodes in enumerate(cells):
            polys.append([points[n][:2] for n in nodes])
            values.append(v[c])
        title = "section"
    else:
        zs = sorted({p[2] for p in points})
        z_mid = min(zs, key=lambda z: abs(z - (zs[0] + zs[-1]) / 2))
        for c, nodes in enumerate(cells):
            z = [points[n][2] for n in nodes]
            if min(z) <= z_mid < max(z) or (z_mid == zs[-1] and min(z) < z_mid <= max(z)):
                on = [points[n][:2] for n in nodes if points[n][2] == min(z)]
                if len(on) == 3:  # the tet's face on the layer's lower plane
                    polys.append(on)
                    values.append(v[c])
        title = f"layer above z = {z_mid:.4g}"
    fig, ax = plt.subplots(figsize=(6, 4.5))
    pc = PolyCollection(polys, array=values, cmap="viridis", edgecolors="face")
    pc.set_clim(vmin, vmax)
    ax.add_collection(pc)
    ax.autoscale()
    ax.set_aspect("equal")
    fig.colorbar(pc, ax=ax, label="v")
    ax.set(xlabel="x (m)", ylabel="y (m)", title=f"swelling field v, step {step} ({title})")
    fig.tight_layout()
    path = os.path.join(out, f"fig_swelling_{step:03d}.png")
    fig.savefig(path)
    plt.close(fig)
    return path


def plot_growth(plt, folder, out):
    """Every figure of one growth folder into `out`; returns the paths written."""
    rows = _rows(folder)
    os.makedirs(out, exist_ok=True)
    written = [fig_growth(plt, folder, rows, out)]
    steps = [int(r["step"]) for r in rows]
    lo = min(min(float(r[k]) for k in r if k.startswith("v_mean_")) for r in rows)
    hi = max(max(float(r[k]) for k in r if k.startswith("v_max_")) for r in rows)
    for n in steps:
        written.append(fig_swelling(plt, folder, n, out, lo, hi if hi > lo else lo + 1e-9))
    return written
