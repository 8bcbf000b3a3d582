#!/usr/bin/env bash
# Runs one deformation demo of examples/deform and checks it against the rest shape.
#   demo_test.sh SCADFORM IN HANDLES POSE RADIUS TOL [-- RENDER_ARGS...]
# IN is a mesh or a .scad: without RENDER_ARGS a .scad is tetrahedralized directly
# (`scadform tetra IN --handles`, which keeps the rendered surface in memory); with RENDER_ARGS
# (such as -D size=90 or -p SETS.json -P SET) it is rendered to STL first. Runs
# `scadform deform` with POSE and with the identity pose (same mesh, same vertex
# order) and compares them with check_deform.awk: surface vertices within RADIUS of each
# handle follow that handle's transform (within TOL times the largest handle displacement)
# and the part visibly bends. Also checks that the comparison fails on an undeformed part and
# on a part deformed by the wrong pose (POSE's lines rotated by one), so the test can fail.
# Exits 77 when IN is absent.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
SCADFORM=$1 IN=$2 HANDLES=$3 POSE=$4 RADIUS=$5 TOL=$6
shift 6
[ "${1:-}" = "--" ] && shift
if [ ! -f "$IN" ]; then echo "SKIP: $IN is absent"; exit 77; fi
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

model=$IN
if [[ $IN == *.scad && $# -gt 0 ]]; then
  model=$WORK/model.stl
  "$SCADFORM" "$IN" "$@" -o "$model" -q || fail "scadform could not render $IN"
elif [[ $IN == *.scad ]]; then
  model=$WORK/model.mesh
  "$SCADFORM" tetra "$IN" --handles "$HANDLES" -o "$model" || fail "scadform tetra failed on $IN"
fi
# The identity pose: one zero translation per pose line.
grep -v '^[[:space:]]*\(#.*\)\?$' "$POSE" | sed 's/.*/0 0 0/' >"$WORK/identity.txt"
"$SCADFORM" deform "$model" --handles "$HANDLES" --pose "$POSE" -o "$WORK/posed.off" ||
  fail "scadform deform failed with $POSE"
"$SCADFORM" deform "$model" --handles "$HANDLES" --pose "$WORK/identity.txt" -o "$WORK/rest.off" ||
  fail "scadform deform failed with the identity pose"
awk -f "$HERE/check_deform.awk" -v radius="$RADIUS" -v tol="$TOL" \
  "$HANDLES" "$POSE" "$WORK/rest.off" "$WORK/posed.off" || fail "the deformed part does not follow the pose"
if awk -f "$HERE/check_deform.awk" -v radius="$RADIUS" -v tol="$TOL" \
  "$HANDLES" "$POSE" "$WORK/rest.off" "$WORK/rest.off" >/dev/null 2>&1; then
  fail "the check passes on the undeformed part"
fi
# The wrong pose: handle j gets handle j+1's transform.
grep -v '^[[:space:]]*\(#.*\)\?$' "$POSE" | sed 's/#.*//' | awk '{ l[NR] = $0 } END {
  for (i = 1; i <= NR; i++) print l[i % NR + 1] }' >"$WORK/wrong.txt"
"$SCADFORM" deform "$model" --handles "$HANDLES" --pose "$WORK/wrong.txt" -o "$WORK/wrong.off" ||
  fail "scadform deform failed with the rotated pose"
if awk -f "$HERE/check_deform.awk" -v radius="$RADIUS" -v tol="$TOL" \
  "$HANDLES" "$POSE" "$WORK/rest.off" "$WORK/wrong.off" >/dev/null 2>&1; then
  fail "the check passes on a part deformed by the wrong pose"
fi
echo "demo passed: $(basename "$POSE")"
