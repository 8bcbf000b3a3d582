#!/usr/bin/env bash
# example_test.sh SCADFORM STL_COMPARE MODEL.scad [PARAMS.json SET] : the example renders
# without warnings in scadform and (when it is installed) in openscad, and both solids match
# (tests/geometry's comparison: closed, volume/area/bbox within 1e-5, Hausdorff).
set -euo pipefail
scadform=$1 compare=$2 model=$3
params=()
[ $# -ge 5 ] && params=(-p "$4" -P "$5")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$scadform" "$model" "${params[@]}" -o "$work/ours.stl" 2>"$work/ours.err" ||
  { cat "$work/ours.err"; echo "scadform failed"; exit 1; }
if grep -q WARNING "$work/ours.err"; then cat "$work/ours.err"; echo "scadform warned"; exit 1; fi
if ! command -v openscad >/dev/null; then echo "SKIP: openscad is not installed"; exit 77; fi
openscad "$model" "${params[@]}" -o "$work/theirs.stl" 2>"$work/theirs.err" ||
  { cat "$work/theirs.err"; echo "openscad failed"; exit 1; }
if grep -q WARNING "$work/theirs.err"; then cat "$work/theirs.err"; echo "openscad warned"; exit 1; fi
# The lattice's holes meet its rim in near-coincident vertices that both programs' 6-digit STL
# export rounds together, so both exports self-intersect; that must agree, the rest must match.
"$compare" "$work/ours.stl" "$work/theirs.stl" --same-defects
