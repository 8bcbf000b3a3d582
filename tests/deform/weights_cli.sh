#!/usr/bin/env bash
# CLI tests of `scadform weights` and `scadform deform`: the homework references through the
# command line, a full pipeline on frame.stl, and bad input (clear message, non-zero exit, no
# output file). Usage: weights_cli.sh SCADFORM SHARED_DIR SCRATCH_DIR. Exit 77 = skipped.
set -u
SCADFORM=$1
SHARED=$2
TMP=$3/weights_cli.$$
BBW=$SHARED/data/hw3/BBW
if [ ! -d "$BBW" ]; then
  echo "SKIP: shared data absent ($BBW)"
  exit 77
fi
mkdir -p "$TMP"
trap 'rm -rf "$TMP"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); echo "ok   $1"; }
bad() { fail=$((fail + 1)); echo "FAIL $1"; }

# expect CODE NAME OUTFILE GREP -- command...: exit code, stderr pattern, and no output on error
expect() {
  local code=$1 name=$2 out=$3 pattern=$4
  shift 5
  rm -f "$out"
  "$@" >"$TMP/stdout" 2>"$TMP/stderr"
  local rc=$?
  if [ "$rc" != "$code" ]; then
    bad "$name: exit $rc, expected $code; stderr: $(head -c 400 "$TMP/stderr")"
    return
  fi
  if [ -n "$pattern" ] && ! grep -q -- "$pattern" "$TMP/stderr"; then
    bad "$name: stderr lacks '$pattern': $(head -c 400 "$TMP/stderr")"
    return
  fi
  if [ "$code" != 0 ] && [ -e "$out" ]; then
    bad "$name: output file left behind after an error"
    return
  fi
  if [ "$code" = 0 ] && [ ! -s "$out" ]; then
    bad "$name: no output file"
    return
  fi
  if ls "$out".tmp.* >/dev/null 2>&1; then
    bad "$name: temporary file left behind"
    return
  fi
  ok "$name"
}

# max |a - b| over the weight columns (every fourth, from the fourth) of two LBS matrices
lbs_diff() {
  paste -d' ' "$1" "$2" | awk '{ n = NF / 2; for (j = 4; j <= n; j += 4) { d = $j - $(j + n); if (d < 0) d = -d; if (d > m) m = d } } END { printf "%.3g\n", m + 0 }'
}

# 1. the frame reference through the CLI, with the homework's handle rule
expect 0 "frame fixed mesh, --handle-tolerance" "$TMP/frame_w.txt" "warning: point handle 0" -- \
  "$SCADFORM" weights --vertices "$BBW/results/frame_tetmesh_v.txt" --tets "$BBW/results/frame_tetmesh_t.txt" \
  --handles "$BBW/frame_handles.txt" --handle-tolerance 3.2e-4 -o "$TMP/frame_w.txt"
if [ -s "$TMP/frame_w.txt" ]; then
  d=$(lbs_diff "$TMP/frame_w.txt" "$BBW/results/frame_bbw_weights.txt")
  if awk -v d="$d" 'BEGIN { exit !(d < 1e-4) }'; then ok "frame reference max diff $d < 1e-4"; else bad "frame reference max diff $d"; fi
  grep -q "KKT residual" "$TMP/stderr" && ok "summary on stderr" || bad "summary on stderr"
fi
# ... and without the rule a fixed mesh snaps handle 0 (0.00265 away, well within half an edge)
# to its nearest vertex and says so
expect 0 "frame fixed mesh, handle 0 snapped" "$TMP/frame_w2.txt" "handle 0 snapped to vertex" -- \
  "$SCADFORM" weights --vertices "$BBW/results/frame_tetmesh_v.txt" --tets "$BBW/results/frame_tetmesh_t.txt" \
  --handles "$BBW/frame_handles.txt" -o "$TMP/frame_w2.txt"

# 2. the cube voxel reference (5-split)
expect 0 "cube voxel 5-split" "$TMP/cube_w.txt" "" -- \
  "$SCADFORM" weights "$BBW/cube_voxel_info.txt" --voxel-split 5 --handles "$BBW/cube_voxel_handles.txt" -o "$TMP/cube_w.txt"
if [ -s "$TMP/cube_w.txt" ]; then
  d=$(lbs_diff "$TMP/cube_w.txt" "$BBW/results/cube_voxel_bbw_weights_std.txt")
  if awk -v d="$d" 'BEGIN { exit !(d < 1e-5) }'; then ok "cube reference max diff $d < 1e-5"; else bad "cube reference max diff $d"; fi
fi

# 3. pipeline on frame.stl: weights to dmat, deform with them; identity and translation poses
expect 0 "frame.stl bbw dmat" "$TMP/frame.dmat" "" -- \
  "$SCADFORM" weights "$BBW/frame.stl" --handles "$BBW/frame_handles.txt" -o "$TMP/frame.dmat"
for m in nearest linear; do
  expect 0 "frame.stl $m plain" "$TMP/frame_$m.txt" "" -- \
    "$SCADFORM" weights "$BBW/frame.stl" --handles "$BBW/frame_handles.txt" --method $m --format plain -o "$TMP/frame_$m.txt"
done
printf '0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n' >"$TMP/identity.txt"
printf '1 0 0 2  0 1 0 -3  0 0 1 0.5\n2 -3 0.5\n2 -3 0.5\n2 -3 0.5\n2 -3 0.5\n' >"$TMP/shift.txt"
expect 0 "deform identity pose" "$TMP/rest.mesh" "" -- \
  "$SCADFORM" deform "$BBW/frame.stl" --handles "$BBW/frame_handles.txt" --pose "$TMP/identity.txt" --weights "$TMP/frame.dmat" -o "$TMP/rest.mesh"
expect 0 "deform translation pose" "$TMP/shift.mesh" "" -- \
  "$SCADFORM" deform "$BBW/frame.stl" --handles "$BBW/frame_handles.txt" --pose "$TMP/shift.txt" -o "$TMP/shift.mesh"
expect 0 "tetra of the same input" "$TMP/tetra.mesh" "" -- \
  "$SCADFORM" tetra "$BBW/frame.stl" --handles "$BBW/frame_handles.txt" -o "$TMP/tetra.mesh"
# vertex blocks of the Medit files: rest == tetra, shift == tetra + (2,-3,0.5)
verts() { awk '/^Vertices/ { getline n; for (i = 0; i < n; i++) { getline; print $1, $2, $3 } }' "$1"; }
if [ -s "$TMP/rest.mesh" ] && [ -s "$TMP/tetra.mesh" ]; then
  r=$(paste -d' ' <(verts "$TMP/rest.mesh") <(verts "$TMP/tetra.mesh") | awk '{ for (k = 1; k <= 3; k++) { d = $k - $(k + 3); if (d < 0) d = -d; if (d > m) m = d } c++ } END { printf "%d %.3g\n", c, m + 0 }')
  set -- $r
  if [ "$1" -gt 0 ] && awk -v d="$2" 'BEGIN { exit !(d <= 1e-12) }'; then ok "identity pose = rest shape ($1 vertices, max diff $2)"; else bad "identity pose: $r"; fi
  s=$(paste -d' ' <(verts "$TMP/shift.mesh") <(verts "$TMP/tetra.mesh") | awk '{ d1 = $1 - $4 - 2; d2 = $2 - $5 + 3; d3 = $3 - $6 - 0.5; for (k = 1; k <= 3; k++) { d = (k == 1 ? d1 : k == 2 ? d2 : d3); if (d < 0) d = -d; if (d > m) m = d } } END { printf "%.3g\n", m + 0 }')
  if awk -v d="$s" 'BEGIN { exit !(d <= 1e-9) }'; then ok "common translation translates the shape (max diff $s)"; else bad "translation: $s"; fi
fi
expect 0 "deform to .off surface" "$TMP/shift.off" "" -- \
  "$SCADFORM" deform "$BBW/frame.stl" --handles "$BBW/frame_handles.txt" --pose "$TMP/shift.txt" --weights "$TMP/frame.dmat" -o "$TMP/shift.off"

# 3b. a .scad model through the whole pipeline: render, TetGen with handles, BBW, pose
cat >"$TMP/bar.scad" <<'SCAD'
// an L-shaped bar: two cubes
union() {
  cube([6, 1, 1]);
  translate([5, 0, 0]) cube([1, 4, 1]);
}
SCAD
printf '3 3 0.5 0.5 0.5 5.5 0.5 0.5 5.5 3.5 0.5 3 0 1 2 0 2 0 2\n' >"$TMP/bar_handles.txt"
expect 0 "bar.scad bbw" "$TMP/bar_w.txt" "KKT residual" -- \
  "$SCADFORM" weights "$TMP/bar.scad" --handles "$TMP/bar_handles.txt" --switches pq1.414a0.05 --format plain -o "$TMP/bar_w.txt"
if [ -s "$TMP/bar_w.txt" ]; then
  r=$(awk '{ s = 0; for (j = 1; j <= NF; j++) { if ($j < lo || NR == 1 && j == 1) lo = $j; if ($j > hi || NR == 1 && j == 1) hi = $j; s += $j } d = s - 1; if (d < 0) d = -d; if (d > m) m = d } END { printf "%d %g %g %g\n", NR, lo, hi, m }' "$TMP/bar_w.txt")
  set -- $r
  if [ "$1" -gt 20 ] && awk -v lo="$2" -v hi="$3" -v m="$4" 'BEGIN { exit !(lo >= 0 && hi <= 1 && m < 1e-12) }'; then
    ok "bar.scad weights: $1 vertices, bounds [$2, $3], partition of unity within $4"
  else
    bad "bar.scad weights: $r"
  fi
fi
printf '0 0 0\n0 0 0\n0 0 2\n' >"$TMP/bar_pose.txt"
expect 0 "deform bar.scad (coarse surface: the --refine hint)" "$TMP/bar.stl" "refine" -- \
  "$SCADFORM" deform "$TMP/bar.scad" --handles "$TMP/bar_handles.txt" --pose "$TMP/bar_pose.txt" -o "$TMP/bar.stl"
# --refine: the 12-vertex bar gets a refined boundary, so lifting the third handle bends the arm
# (many surface vertices move part of the way) instead of shearing a handful of corners
printf '0 0 0\n0 0 0\n0 0 0\n' >"$TMP/bar_rest.txt"
expect 0 "deform bar.scad --refine" "$TMP/bar_refined.stl" "refined with TetGen switches" -- \
  "$SCADFORM" deform "$TMP/bar.scad" --handles "$TMP/bar_handles.txt" --pose "$TMP/bar_pose.txt" --refine -o "$TMP/bar_refined.stl"
expect 0 "deform bar.scad --refine, rest pose" "$TMP/bar_rest.stl" "" -- \
  "$SCADFORM" deform "$TMP/bar.scad" --handles "$TMP/bar_handles.txt" --pose "$TMP/bar_rest.txt" --refine -o "$TMP/bar_rest.stl"
stlz() { awk '$1 == "vertex" { print $4 }' "$1"; }
if [ -s "$TMP/bar_refined.stl" ] && [ -s "$TMP/bar_rest.stl" ]; then
  r=$(paste -d' ' <(stlz "$TMP/bar_refined.stl") <(stlz "$TMP/bar_rest.stl") | awk 'NR == 1 { lo = 1e9; hi = -1e9 } { d = $1 - $2; if (d < lo) lo = d; if (d > hi) hi = d; if (d > 0.3 && d < 1.7) mid++ } END { printf "%d %g %g %d\n", NR / 3, lo, hi, mid }')
  set -- $r
  if [ "$1" -gt 300 ] && [ "$4" -gt 150 ] && awk -v lo="$2" -v hi="$3" 'BEGIN { exit !(lo > -0.1 && lo < 0.05 && hi > 1.95 && hi < 2.05) }'; then
    ok "bar.scad --refine bends: $1 triangles, dz in [$2, $3], $4 corners moved part of the way"
  else
    bad "bar.scad --refine: $r"
  fi
fi

# 4. bad input
printf '5 3 0 0 0 1 1 1\n' >"$TMP/short.txt"
printf '1 3 0 0 abc 1 0 0 2 0 2\n' >"$TMP/nonnum.txt"
printf '1 3 0 0 0 1 4 0 2 0 2\n' >"$TMP/range.txt"
printf '2 3 0 0 0 1 1 1 2 0 1 0 2 1 2 0 1\n' >"$TMP/cage.txt"
printf '1 3 1000 1000 1000 1 0 0 2 0 2\n' >"$TMP/outside.txt"
expect 2 "short handles file" "$TMP/o.txt" "short.txt" -- "$SCADFORM" weights "$BBW/frame.stl" --handles "$TMP/short.txt" -o "$TMP/o.txt"
expect 2 "non-numeric handles file" "$TMP/o.txt" "got 'abc'" -- "$SCADFORM" weights "$BBW/frame.stl" --handles "$TMP/nonnum.txt" -o "$TMP/o.txt"
expect 2 "index out of range" "$TMP/o.txt" "out of range" -- "$SCADFORM" weights "$BBW/frame.stl" --handles "$TMP/range.txt" -o "$TMP/o.txt"
expect 2 "cage edges refused" "$TMP/o.txt" "cage edges are not supported" -- "$SCADFORM" weights "$BBW/frame.stl" --handles "$TMP/cage.txt" -o "$TMP/o.txt"
expect 1 "handle outside the mesh (TetGen route)" "$TMP/o.txt" "andle" -- "$SCADFORM" weights "$BBW/frame.stl" --handles "$TMP/outside.txt" -o "$TMP/o.txt"
expect 1 "handle outside the mesh (fixed mesh)" "$TMP/o.txt" "point handle 0 at (1000, 1000, 1000) is not on the mesh" -- \
  "$SCADFORM" weights --vertices "$BBW/results/frame_tetmesh_v.txt" --tets "$BBW/results/frame_tetmesh_t.txt" --handles "$TMP/outside.txt" -o "$TMP/o.txt"
printf '0 0 0\n0 0 0\n' >"$TMP/pose2.txt"
expect 2 "pose with the wrong number of handles" "$TMP/o.off" "2 transform(s) but there are 5 handle(s)" -- \
  "$SCADFORM" deform "$BBW/frame.stl" --handles "$BBW/frame_handles.txt" --pose "$TMP/pose2.txt" -o "$TMP/o.off"
printf '0 0 0\n0 0\n0 0 0\n0 0 0\n0 0 0\n' >"$TMP/pose3.txt"
expect 2 "malformed pose line" "$TMP/o.off" "pose3.txt:2:" -- \
  "$SCADFORM" deform "$BBW/frame.stl" --handles "$BBW/frame_handles.txt" --pose "$TMP/pose3.txt" -o "$TMP/o.off"
expect 2 "weights file of another mesh" "$TMP/o.off" "weight rows" -- \
  "$SCADFORM" deform "$BBW/frame.stl" --handles "$BBW/frame_handles.txt" --pose "$TMP/identity.txt" --weights "$TMP/cube_w.txt" -o "$TMP/o.off"
expect 2 "unknown option" "$TMP/o.txt" "unknown option '--bogus'" -- "$SCADFORM" weights "$BBW/frame.stl" --handles "$BBW/frame_handles.txt" --bogus -o "$TMP/o.txt"
expect 2 "bad method" "$TMP/o.txt" "--method must be" -- "$SCADFORM" weights "$BBW/frame.stl" --handles "$BBW/frame_handles.txt" --method magic -o "$TMP/o.txt"
expect 2 "missing handles file" "$TMP/o.txt" "nope.txt" -- "$SCADFORM" weights "$BBW/frame.stl" --handles "$TMP/nope.txt" -o "$TMP/o.txt"
expect 2 "missing input" "$TMP/o.txt" "" -- "$SCADFORM" weights "$TMP/nope.stl" --handles "$BBW/frame_handles.txt" -o "$TMP/o.txt"

echo "weights_cli: $pass passed, $fail failed"
[ "$fail" = 0 ]
