"""Check C1 of physics-spec-3d-growth.md on the extruded M5 meshes.

Usage: check_mesh_c1.py SOURCE_DIR [--authors]
Without --authors: vfsim's own meshes inputs/m5/m5_ga3_3d_nz15_cl{3.00,0.75}.msh (metres).
With --authors: the authors' CL0.75 mesh in $VFSIM_SHARED_DIR or SOURCE_DIR/../shared/meshes
(cm, read in place), against the counts of spec A3; exit 77 (skip) if it is absent.
Each check prints its value; the exit status is 1 if any fails.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import m5_3d_mesh  # noqa: E402

# Exact section areas of the M5 GA3 geometry (inputs/m5/README.md), m².
COVER_AREA = 6.87979e-6
BODY_AREA = 2.122178e-5
DZ = 0.015

# Expected counts: (path, scale, nodes, nodes/plane, tets, cover, body, N, pressure tris,
# fixed z0/y0/zDZ, volume tolerance or None). Ours are fixed by gmsh 4.8.4 (byte-reproducible);
# the authors' by spec A3.
OURS = [
    ("inputs/m5/m5_ga3_3d_nz15_cl3.00.msh", 1.0, 448, 28, 1755, 1080, 675, 12, 330, (39, 120, 39), None),
    ("inputs/m5/m5_ga3_3d_nz15_cl0.75.msh", 1.0, 1824, 114, 8325, 4455, 3870, 32, 930, (185, 300, 185), 2e-3),
]
AUTHORS = ("M5_BC--GA3.00--DZ1.50e+00--NZ15--CL7.50e-01.msh", 0.01, 2064, 129, 9675, 4725, 4950, 32, 930,
           (215, 300, 215), 2e-3)


def check_mesh(path, scale, nodes, per_plane, tets, cover, body, n_strip, p_tris, fixed, vol_tol):
    r = m5_3d_mesh.analyse(path, scale)
    checks = [
        ("nodes", r["nodes"], nodes),
        ("NZ", r["nz"], 15),
        ("planes equally spaced over DZ", (r["planes_equally_spaced"], round(r["dz"], 12)), (True, DZ)),
        ("nodes per plane", r["nodes_per_plane"], [per_plane]),
        ("identical (x, y) node sets on all planes", r["identical_planes"], True),
        ("tets", r["tets"], tets),
        ("cover / body tets", (r["tets_cover"], r["tets_body"]), (cover, body)),
        ("every tet spans exactly one layer", r["tets_span_one_layer"], True),
        ("identical tet split in every layer", r["identical_tet_splits"], True),
        ("identical lateral triangle split in every layer", r["identical_lateral_splits"], True),
        ("positively oriented tets (negative count)", r["negative_tets"], 0),
        ("strip node count N per plane", r["strip_sizes"], [n_strip]),
        ("every pressure node in exactly one strip", r["pressure_nodes_in_one_strip"], True),
        ("strips run from (0, 0, z_j) to (x_max, 0, z_j)", r["strip_ends_on_wall"], True),
        ("x_max = 0.7807 cm", round(r["xmax"], 7), 0.0078070),
        ("greedy nearest-neighbour order = edge chain order", r["greedy_equals_chain"], True),
        ("pressure triangles", r["pressure_tris"], p_tris),
        ("fixed triangles z = 0 / y = 0 / z = DZ", r["fixed_tris_z0_y0_zdz"], fixed),
        ("fixed triangles elsewhere", r["fixed_tris_other"], 0),
        ("fixed nodes = 2 per-plane + (NZ - 1) y0-per-section", r["fixed_nodes"], r["fixed_nodes_expected"]),
        ("separation lines (inf, sup) segments", r["separation_lines"], (15, 15)),
    ]
    ok = True
    print(f"\n{path}")
    for name, got, want in checks:
        good = got == want
        ok &= good
        print(f"  {'ok  ' if good else 'FAIL'} {name}: {got}" + ("" if good else f" (expected {want})"))
    if vol_tol is not None:
        for region, vol, area in (("cover", r["volume_cover"], COVER_AREA), ("body", r["volume_body"], BODY_AREA)):
            rel = vol / (area * DZ) - 1
            good = abs(rel) <= vol_tol
            ok &= good
            print(f"  {'ok  ' if good else 'FAIL'} {region} volume {vol:.6e} m^3 vs exact area x DZ: "
                  f"{100 * rel:+.3f} % (tolerance {100 * vol_tol:.1f} %)")
    return ok


def main():
    source = sys.argv[1]
    if "--authors" in sys.argv[2:]:
        shared = os.environ.get("VFSIM_SHARED_DIR") or os.path.join(source, os.pardir, "shared")
        path = os.path.join(os.path.abspath(shared), "meshes", AUTHORS[0])
        if not os.path.isfile(path):
            print(f"SKIP: the authors' mesh {path} is absent")
            return 1 if os.environ.get("CI") == "true" else 77
        return 0 if check_mesh(path, *AUTHORS[1:]) else 1
    ok = all([check_mesh(os.path.join(source, p[0]), *p[1:]) for p in OURS])
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
