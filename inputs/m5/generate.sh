#!/bin/sh
# Regenerate the M5 GA3 meshes from m5_ga3.geo (gmsh 4.8, Debian package "gmsh").
# Works from any cwd: everything is resolved relative to this script.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for cl in 0.50 1.00 0.25; do
    out="$here/m5_ga3_cl$cl.msh"
    # -format msh22 only restates the .geo's Mesh.MshFileVersion, to keep it explicit.
    gmsh -2 -setnumber clscale "$cl" -format msh22 -o "$out" "$here/m5_ga3.geo" >"$log" 2>&1
    # gmsh reports e.g. unknown field options as "Error" yet still writes a mesh and exits 0.
    if grep -q '^Error' "$log"; then
        grep '^Error' "$log" >&2
        exit 1
    fi
    echo "wrote $out"
done
