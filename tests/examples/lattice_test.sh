#!/usr/bin/env bash
# lattice_test.sh SCADFORM MESH_SYMDIFF SHARED_DIR SET : examples/parametric_lattice.scad with
# parameter set parametricN must match the homework's parametricN.stl: symmetric difference at
# most 0.5% of its volume, Hausdorff distance at most 1% of its bounding-box diagonal.
set -euo pipefail
scadform=$1 symdiff=$2 shared=$3 set=$4
ref="$shared/data/hw3/CSG/$set.stl"
[ -f "$ref" ] || { echo "SKIP: $ref is absent"; exit 77; }
here=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$scadform" "$here/examples/parametric_lattice.scad" -p "$here/examples/parametric_lattice.json" \
  -P "$set" -o "$work/$set.stl" 2>"$work/err.txt" || { cat "$work/err.txt"; exit 1; }
if grep -q WARNING "$work/err.txt"; then cat "$work/err.txt"; echo "warnings while rendering"; exit 1; fi
"$symdiff" "$work/$set.stl" "$ref" --max-symdiff 0.005 --max-hausdorff 0.01
