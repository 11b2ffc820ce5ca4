"""Validation of the 3D model against the reference implementation (shared/reference/3d).

Runs tests/validation/reference_3d.toml (the coarse 3D case of inputs/decks/m5_3d_swelling.toml
on the authors' mesh M5_BC--GA3.00--DZ1.50e+00--NZ15--CL7.50e-01.msh, read in place) for
0.02 s (400 steps) and compares, with the tolerances of shared/reference/3d/README.md:
  static  reference and swollen region volumes, the prephonatory gap, the swollen strip-node
          coordinates of planes j = 7 and j = 1 in strip order, per-plane y extrema of the
          `pressure` nodes (from fields/step_000000.vtu), the end strips' constant flow and
          every strip's flow at sample 1 (the static geometry)
  series  q̄ (trapezoid over the 16 strips), q of strips 1 and 7, the global minimum width
The strip pressures of sample 1 (static_geometry_p_*) are not compared: vfsim writes no
nodal pressure output. Usage: check_reference_3d.py VFSIM SOURCE_DIR WORK_DIR [--existing RUN_DIR]
(RUN_DIR: an earlier run of the deck to compare instead of running it). The reference
data are found as $VFSIM_SHARED_DIR or SOURCE_DIR/../shared; without them: exit 77 (skip), or 1
when CI=true. Python 3 standard library only.
"""
import math
import os
import re
import sys

sys.dont_write_bytecode = True
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, os.pardir, "m5_3d"))
import vfsim_post as post  # noqa: E402
import m5_3d_mesh  # noqa: E402

MESH = "M5_BC--GA3.00--DZ1.50e+00--NZ15--CL7.50e-01.msh"


def read_vtu_displacement(path):
    """The nodal displacement_m of an ASCII VTU file, [(ux, uy, uz)] in point order."""
    text = open(path).read()
    m = re.search(r'<DataArray[^>]*Name="displacement_m"[^>]*>(.*?)</DataArray>', text, re.S)
    v = [float(x) for x in m.group(1).split()]
    return [tuple(v[i:i + 3]) for i in range(0, len(v), 3)]


class Report:
    def __init__(self):
        self.failed = []

    def check(self, name, got, want, kind, tol):
        err = abs(got - want) if kind == "abs" else abs(got - want) / abs(want)
        ok = math.isfinite(got) and err <= tol
        print(f"  {'ok  ' if ok else 'FAIL'} {name}: vfsim {got:.12g}, reference {want:.12g}, "
              f"{kind} error {err:.3g} (tolerance {tol:g})")
        if not ok:
            self.failed.append(name)

    def check_max(self, name, errors, kind, tol):
        worst = max(errors) if errors else float("nan")
        ok = bool(errors) and all(math.isfinite(e) for e in errors) and worst <= tol
        print(f"  {'ok  ' if ok else 'FAIL'} {name}: max {kind} error {worst:.3g} over {len(errors)} values "
              f"(tolerance {tol:g})")
        if not ok:
            self.failed.append(name)


def main():
    vfsim, source, work = sys.argv[1:4]
    shared = os.path.abspath(os.environ.get("VFSIM_SHARED_DIR") or os.path.join(source, os.pardir, "shared"))
    ref_dir = os.path.join(shared, "reference", "3d")
    mesh = os.path.join(shared, "meshes", MESH)
    if not (os.path.isfile(os.path.join(ref_dir, "cases.json")) and os.path.isfile(mesh)):
        print(f"SKIP: 3D validation needs {ref_dir}/cases.json and {mesh}")
        return 1 if os.environ.get("CI") == "true" else 77
    ref = post.read_json(os.path.join(ref_dir, "cases.json"))
    case = ref["cases"]["v1.30_m-0.80"]
    deck = os.path.join(source, "tests", "validation", "reference_3d.toml")
    out = os.path.join(work, "reference_3d")
    if len(sys.argv) > 5 and sys.argv[4] == "--existing":  # compare an earlier run of this deck
        out = sys.argv[5]
    else:
        proc, wall = post.run_vfsim(vfsim, deck, out, [f"mesh.file={mesh}"])
        if proc.returncode != 0:
            print("FAIL: " + post.describe_command(proc))
            return 1
        print(f"vfsim run: {wall:.1f} s wall for the static state and 400 steps")
    summary = post.read_json(os.path.join(out, "summary.json"))
    r = Report()

    print("\nstatic swollen state")
    # In 3D the region measures are volumes (m³) under the *_area_* keys.
    r.check("V_cover_ref_m3", summary["cover_area_ref_m2"], case["V_cover_ref_m3"], "rel", 1e-12)
    r.check("V_body_ref_m3", summary["body_area_ref_m2"], case["V_body_ref_m3"], "rel", 1e-12)
    r.check("V_cover_swollen_m3", summary["cover_area_swollen_m2"], case["V_cover_swollen_m3"], "rel", 1e-8)
    r.check("V_body_swollen_m3", summary["body_area_swollen_m2"], case["V_body_swollen_m3"], "rel", 1e-8)
    r.check("gap0_m", summary["prephonatory_gap_m"], case["gap0_m"], "abs", 1e-9)
    r.check("Y_mid_m", summary["y_mid_m"], case["Y_mid_m"], "abs", 1e-15)

    layout = m5_3d_mesh.analyse(mesh, 0.01)
    # Swollen position = reference (the mesh file, exact) + the static displacement (VTU, 10 digits).
    disp = read_vtu_displacement(os.path.join(out, "fields", "step_000000.vtu"))
    nodes, _, _ = m5_3d_mesh.read_msh22(mesh)
    index = {gid: k for k, gid in enumerate(nodes)}  # msh node id → vfsim node (file order)
    swollen = lambda gid: [0.01 * nodes[gid][c] + disp[index[gid]][c] for c in range(3)]
    for j, key in ((7, "static_strip_mid_xyz_m"), (1, "static_strip_j1_xyz_m")):
        errs = [abs(a - b) for gid, want in zip(layout["strips"][j], case[key])
                for a, b in zip(swollen(gid), want)]
        if len(layout["strips"][j]) != len(case[key]):
            errs = []
        r.check_max(f"{key} (plane {j}, strip order)", errs, "abs", 1e-9)
    for ext, key in ((max, "static_ymax_pressure_nodes_per_plane_m"), (min, "static_ymin_pressure_nodes_per_plane_m")):
        errs = [abs(ext(swollen(g)[1] for g in layout["strips"][j]) - case[key][j]) for j in range(16)]
        r.check_max(key, errs, "abs", 1e-9)

    ts = post.read_csv_columns(os.path.join(out, "timeseries.csv"))
    print("\nstrips at sample 1 (static geometry) and the end strips")
    end_q = [ts[f"flow_rate_strip{j}_m2_s"][n] for j in (0, 15) for n in range(1, len(ts["t_s"]))]
    # timeseries.csv holds 11 significant digits: the README's 1e-12 plus the CSV's rounding
    # (half a unit of the 11th digit, ≤ 5e-11 relative). The closed form itself is checked to
    # 1e-14 in flows/bernoulli_strips/test_bernoulli_strips.cpp.
    r.check_max("end_strip_q_m2_s (strips 0 and 15, every sample n >= 1; CSV resolution)",
                [abs(q - case["end_strip_q_m2_s"]) / case["end_strip_q_m2_s"] for q in end_q], "rel", 1e-12 + 5e-11)
    r.check_max("static_geometry_q_all_strips_m2_s",
                [abs(ts[f"flow_rate_strip{j}_m2_s"][1] - q) / q
                 for j, q in enumerate(case["static_geometry_q_all_strips_m2_s"])], "rel", 1e-8)

    print("\nseries, first 0.02 s")
    series = post.read_csv_columns(os.path.join(ref_dir, "v1.30_m-0.80_series.csv"))
    n = len(series["t_s"])
    if len(ts["t_s"]) != n:
        print(f"  FAIL: {len(ts['t_s'])} samples, the reference has {n}")
        return 1
    tol_q = 1e-6 * max(series["q_mean_m2_s"])
    for ours, theirs in (("flow_rate_m2_s", "q_mean_m2_s"), ("flow_rate_strip1_m2_s", "q_strip1_m2_s"),
                         ("flow_rate_strip7_m2_s", "q_mid_m2_s")):
        r.check_max(f"{theirs}", [abs(a - b) for a, b in zip(ts[ours], series[theirs])], "abs", tol_q)
    r.check_max("gw_m", [abs(a - b) for a, b in zip(ts["glottal_width_m"], series["gw_m"])], "abs", 1e-9)

    if r.failed:
        print(f"\nFAIL: {len(r.failed)} check(s): {', '.join(r.failed)}")
        return 1
    print("\nall 3D reference checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
