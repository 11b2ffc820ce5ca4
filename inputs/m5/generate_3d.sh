#!/bin/sh
# Regenerate the extruded 3D M5 GA3 meshes from m5_ga3_3d.geo (gmsh 4.8, Debian package
# "gmsh"). Works from any cwd. Output: m5_ga3_3d_nz<NZ>_cl<clscale>.msh next to this script.
#   cl3.00: the coarse mesh of the tests (28 nodes per plane, 12 strip nodes)
#   cl0.75: near the authors' CL0.75 mesh of the coarse 3D studies (32 strip nodes)
#   nz1 cl3.00: one layer, every node on a clamped end plane (spec C2, the degenerate case)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for spec in "15 3.00" "15 0.75" "1 3.00"; do
    set -- $spec
    out="$here/m5_ga3_3d_nz$1_cl$2.msh"
    gmsh -3 -setnumber nz "$1" -setnumber clscale "$2" -format msh22 -o "$out" "$here/m5_ga3_3d.geo" >"$log" 2>&1
    # gmsh reports e.g. unknown field options as "Error" yet still writes a mesh and exits 0.
    if grep -q '^Error' "$log"; then
        grep '^Error' "$log" >&2
        exit 1
    fi
    echo "wrote $out"
done
