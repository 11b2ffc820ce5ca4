"""Checks C2, C6 and C10 of physics-spec-3d-growth.md on whole 3D runs of
inputs/decks/m5_3d_swelling.toml on vfsim's coarse meshes (cl3.00; seconds each).

  C2   NZ = 1 (m5_ga3_3d_nz1_cl3.00.msh): every node lies on a clamped end plane (u ≡ 0, a
       trivial problem): vfsim refuses it as an input error, naming the reason. (The end-strip
       flow of clamped planes is checked by C6.)
  C6   NZ = 15, 100 steps: q = 0 in every strip at sample 0; q_0 = q_NZ = the closed form at
       every later sample; q̄ = the trapezoid mean of the strip columns; gw = the minimum of the
       strip widths and never above 2·half_gap.
  C10  the static swollen state does not depend on p_sub or Y_c (contact_offset): identical
       displacement fields; end-plane displacement zero.

Usage: check_runs_3d.py VFSIM SOURCE_DIR WORK_DIR. Python 3 standard library only.
"""
import math
import os
import re
import sys

sys.dont_write_bytecode = True
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, os.pardir, "validation"))
import vfsim_post as post  # noqa: E402

P_SUB, RHO, R_SEP, HALF_GAP = 400.0, 1.2, 1.2, 3e-4
Q_END = math.sqrt(2 * P_SUB / RHO) * R_SEP * 2 * HALF_GAP  # m²/s


def displacement(run_dir):
    text = open(os.path.join(run_dir, "fields", "step_000000.vtu")).read()
    m = re.search(r'<DataArray[^>]*Name="displacement_m"[^>]*>(.*?)</DataArray>', text, re.S)
    return [float(x) for x in m.group(1).split()]


def main():
    vfsim, source, work = sys.argv[1:4]
    source = os.path.abspath(source)
    deck = os.path.join(source, "inputs", "decks", "m5_3d_swelling.toml")
    mesh = lambda name: "mesh.file=" + os.path.join(source, "inputs", "m5", name)
    failed = []

    def check(ok, what):
        print(f"  {'ok  ' if ok else 'FAIL'} {what}")
        if not ok:
            failed.append(what)

    def run(name, sets):
        out = os.path.join(work, name)
        proc, wall = post.run_vfsim(vfsim, deck, out, sets)
        if proc.returncode != 0:
            print(post.describe_command(proc))
            sys.exit(1)
        print(f"\n{name}: {wall:.1f} s")
        return out

    # C2: NZ = 1 clamps every node (spec C2: u = 0, a trivial problem). A model in which nothing
    # can move is refused before computing, with the reason.
    out = os.path.join(work, "c2_nz1")
    proc, _ = post.run_vfsim(vfsim, deck, out, [mesh("m5_ga3_3d_nz1_cl3.00.msh"), "flow.planes=2"])
    check(proc.returncode == 1 and "fixes every degree of freedom of the mesh: nothing can move" in proc.stderr,
          f"C2: NZ = 1 (every node on a clamped end plane) is refused as an input error (exit {proc.returncode})")

    # C6
    out = run("c6_nz15", [mesh("m5_ga3_3d_nz15_cl3.00.msh"), "time.t_end=0.005"])
    ts = post.read_csv_columns(os.path.join(out, "timeseries.csv"))
    n_t = len(ts["t_s"])
    check(n_t == 101, f"C6: 101 samples ({n_t})")
    check(all(ts[f"flow_rate_strip{j}_m2_s"][0] == 0.0 for j in range(16)), "C6: q = 0 in every strip at sample 0")
    check(all(abs(ts[f"flow_rate_strip{j}_m2_s"][n] - Q_END) <= 5e-11 * Q_END for j in (0, 15) for n in range(1, n_t)),
          "C6: q_0 = q_NZ = sqrt(2 p_sub/rho) r_sep 2 half_gap at every sample n >= 1")
    worst = max(abs(ts["flow_rate_m2_s"][n] - (0.5 * ts["flow_rate_strip0_m2_s"][n] + 0.5 * ts["flow_rate_strip15_m2_s"][n]
                                              + sum(ts[f"flow_rate_strip{j}_m2_s"][n] for j in range(1, 15))) / 15)
                for n in range(n_t))
    check(worst <= 1e-12, f"C6: q-bar = trapezoid mean of the strips (max difference {worst:.2g} m^2/s)")
    gw_ok = all(abs(ts["glottal_width_m"][n] - min(ts[f"glottal_width_strip{j}_m"][n] for j in range(16))) <= 1e-14
                and ts["glottal_width_m"][n] <= 2 * HALF_GAP + 1e-15 for n in range(n_t))
    check(gw_ok, "C6: gw = min over the strips and never above 2 half_gap")
    check(min(ts["glottal_width_m"][1:]) < 2 * HALF_GAP - 1e-5, "C6: the interior strips do narrow (not vacuous)")

    # C10
    base = run("c10_base", [mesh("m5_ga3_3d_nz15_cl3.00.msh"), "time.t_end=0"])
    other = run("c10_psub_yc", [mesh("m5_ga3_3d_nz15_cl3.00.msh"), "time.t_end=0", "flow.p_sub=600",
                                "flow.contact_offset=5e-5"])
    u0, u1 = displacement(base), displacement(other)
    check(u0 == u1 and max(abs(x) for x in u0) > 1e-6, "C10: static state identical for p_sub 400/600 Pa and Y_c")
    nodes_per_plane, planes = 28, 16
    sys.path.insert(0, here)
    import m5_3d_mesh  # noqa: E402
    nodes, _, _ = m5_3d_mesh.read_msh22(os.path.join(source, "inputs", "m5", "m5_ga3_3d_nz15_cl3.00.msh"))
    end_u = [abs(u0[3 * k + i]) for k, x in enumerate(nodes.values()) if x[2] in (0.0, 0.015) for i in range(3)]
    check(len(end_u) == 3 * 2 * nodes_per_plane and max(end_u) == 0.0,
          f"C10: zero displacement on both end planes ({len(end_u) // 3} nodes, {planes} planes)")

    if failed:
        print(f"\nFAIL: {len(failed)} check(s)")
        return 1
    print("\nall 3D run checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
