#!/bin/bash
# CLI-level checks of `scadform tetra` and `scadform voxelize`: exit codes, messages, and that
# no output file (or temporary) is left behind on failure.
# usage: tetra_cli.sh SCADFORM SHARED_DIR WORK_DIR
set -u
bin=$1
shared=$2
work=$3/tetra_cli.$$
mkdir -p "$work"
trap 'rm -rf "$work"' EXIT
hw=$shared/data/hw3/BBW
fail=0
pass=0

# expect CODE PATTERN OUT -- command...: exit code CODE, stderr matching PATTERN, and for a
# non-zero code no OUT (nor OUT.tmp.*) afterwards.
expect() {
  local code=$1 pattern=$2 out=$3
  shift 4
  rm -f "$out"
  "$@" >"$work/stdout" 2>"$work/stderr"
  local got=$?
  local ok=1
  if [ "$got" != "$code" ]; then ok=0; echo "FAIL: exit $got, expected $code: $*"; fi
  if ! grep -Eq -- "$pattern" "$work/stderr" "$work/stdout"; then
    ok=0; echo "FAIL: output does not match '$pattern': $*"
  fi
  if [ "$code" != 0 ] && { [ -e "$out" ] || ls "$out".tmp.* >/dev/null 2>&1; }; then
    ok=0; echo "FAIL: output file left behind: $out"
  fi
  if [ "$code" = 0 ] && [ ! -s "$out" ]; then ok=0; echo "FAIL: no output $out: $*"; fi
  if [ $ok = 1 ]; then pass=$((pass + 1)); else fail=$((fail + 1)); sed 's/^/  stderr: /' "$work/stderr"; fi
}

# Inputs made here: a closed box, the box with a face missing, two overlapping boxes.
box() {  # box x0 y0 z0 x1 y1 z1 -> OFF body (8 vertices, 12 triangles)
  local a=($@)
  for c in 0 1 2 3 4 5 6 7; do
    echo "$( ((c & 4)) && echo ${a[3]} || echo ${a[0]}) $( ((c & 2)) && echo ${a[4]} || echo ${a[1]}) $( ((c & 1)) && echo ${a[5]} || echo ${a[2]})"
  done
}
faces() {  # faces OFFSET [skip_last_two]
  local o=$1
  local f=(0 1 3 0 3 2 4 6 7 4 7 5 0 4 5 0 5 1 2 3 7 2 7 6 0 2 6 0 6 4 1 5 7 1 7 3)
  local n=${2:-12}
  for ((i = 0; i < n; ++i)); do
    echo "3 $((f[3 * i] + o)) $((f[3 * i + 1] + o)) $((f[3 * i + 2] + o))"
  done
}
{ echo OFF; echo "8 12 0"; box 0 0 0 1 1 1; faces 0; } >"$work/box.off"
{ echo OFF; echo "8 10 0"; box 0 0 0 1 1 1; faces 0 10; } >"$work/open.off"
{ echo OFF; echo "16 24 0"; box 0 0 0 1 1 1; box 0.5 0.5 0.5 1.5 1.5 1.5; faces 0; faces 8; } >"$work/cross.off"
printf 'solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0' >"$work/trunc.stl"
printf 'solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex nan 0 0\n  vertex 0 1 0\n endloop\nendfacet\nendsolid t\n' >"$work/nan.stl"
printf 'solid t\nendsolid t\n' >"$work/zero.stl"
: >"$work/empty_voxel_info.txt"
echo "3 3 0.5 0.5 0.5 0.25 0.25 0.25 0.2 0.8 0.2 3 0 1 2 0 2 0 2" >"$work/box_handles.txt"
echo "1 3 4 4 4 1 0 0 2 0 2" >"$work/outside_handles.txt"

out=$work/out.mesh
expect 0 "tetra: [0-9]+ vertices, [0-9]+ tets, 0 handles" "$out" -- "$bin" tetra "$work/box.off" -o "$out"
expect 0 "tetra: .* 3 handles" "$out" -- "$bin" tetra "$work/box.off" --handles "$work/box_handles.txt" -o "$out"
grep -q "^0.5 0.5 0.5 0$" "$out" || { echo "FAIL: handle 0 is not a vertex of $out"; fail=$((fail + 1)); }
expect 0 "tetra:" "$work/out.vtk" -- "$bin" tetra "$work/box.off" -o "$work/out.vtk" --switches pq1.2aY
expect 0 "tetra:" "$work/out.node" -- "$bin" tetra "$work/box.off" -o "$work/out.node"
[ -s "$work/out.ele" ] || { echo "FAIL: no .ele beside .node"; fail=$((fail + 1)); }
expect 0 "tetra:" "$work/again.mesh" -- "$bin" tetra "$work/out.node" -o "$work/again.mesh"
expect 0 "tetra:" "$work/b.stl" -- "$bin" tetra "$work/out.mesh" -o "$work/b.stl"
expect 0 "voxelize: .* filled voxels" "$work/v_voxel_info.txt" -- "$bin" voxelize "$work/box.off" --dx 0.1 -o "$work/v_voxel_info.txt"
expect 0 "tetra: .* 6000 tets" "$work/v.mesh" -- "$bin" tetra "$work/v_voxel_info.txt" -o "$work/v.mesh"
expect 0 "tetra: .* 5000 tets" "$work/v5.mesh" -- "$bin" tetra "$work/v_voxel_info.txt" --voxel-split 5 -o "$work/v5.mesh"
expect 0 "tetra: .* 6000 tets" "$work/vv.mesh" -- "$bin" tetra "$work/box.off" --voxel 0.1 -o "$work/vv.mesh"

# Bad input: clear message, non-zero exit, no output.
expect 1 "open.off: surface is not closed" "$out" -- "$bin" tetra "$work/open.off" -o "$out"
expect 1 "cross.off: surface intersects itself" "$out" -- "$bin" tetra "$work/cross.off" -o "$out"
expect 1 "handle 0 .* outside the solid" "$out" -- "$bin" tetra "$work/box.off" --handles "$work/outside_handles.txt" -o "$out"
# TetGen 1.5 segfaults on this switch; it runs in a child process, so that is a message.
expect 1 "TetGen (crashed|failed)" "$out" -- "$bin" tetra "$work/box.off" --switches pYT1e30 -o "$out"
expect 2 "empty voxel file" "$out" -- "$bin" tetra "$work/empty_voxel_info.txt" -o "$out"
expect 2 "trunc.stl:[0-9]+: .*" "$out" -- "$bin" tetra "$work/trunc.stl" -o "$out"
expect 2 "nan.stl:5: .*finite" "$out" -- "$bin" tetra "$work/nan.stl" -o "$out"
expect 2 "zero.stl: no triangles" "$out" -- "$bin" tetra "$work/zero.stl" -o "$out"
expect 2 "missing.stl: cannot open" "$out" -- "$bin" tetra "$work/missing.stl" -o "$out"
expect 2 "cannot open" "$out" -- "$bin" tetra "$work/box.off" --handles "$work/missing_handles.txt" -o "$out"
expect 2 "no output file" "$out" -- "$bin" tetra "$work/box.off"
expect 2 "voxel-split must be 5 or 6" "$out" -- "$bin" tetra "$work/box.off" --voxel-split 7 -o "$out"
expect 2 "unknown option" "$out" -- "$bin" tetra "$work/box.off" --bogus -o "$out"
expect 2 "missing.scad" "$out" -- "$bin" tetra "$work/missing.scad" -o "$out"
# .scad input is rendered through the interpreter and csg first.
echo 'union() { cube(10); translate([10, 5, 5]) sphere(4, $fn = 16); }' >"$work/model.scad"
echo 'square(3);' >"$work/flat.scad"
expect 0 "tetra: [0-9]+ vertices" "$work/model.mesh" -- "$bin" tetra "$work/model.scad" -o "$work/model.mesh"
expect 0 "voxelize: .* filled voxels" "$work/m_voxel_info.txt" -- "$bin" voxelize "$work/model.scad" --dx 1 -o "$work/m_voxel_info.txt"
expect 1 "flat.scad: the model is not a 3D solid" "$out" -- "$bin" tetra "$work/flat.scad" -o "$out"
expect 1 "unknown output format" "$work/out.xyz" -- "$bin" tetra "$work/box.off" -o "$work/out.xyz"
expect 1 "cannot write" "$work/nodir/out.mesh" -- "$bin" tetra "$work/box.off" -o "$work/nodir/out.mesh"
expect 1 "open.off: surface is not closed" "$work/o_voxel_info.txt" -- "$bin" voxelize "$work/open.off" --dx 0.1 -o "$work/o_voxel_info.txt"
expect 2 "needs a positive voxel size" "$work/o_voxel_info.txt" -- "$bin" voxelize "$work/box.off" --dx -1 -o "$work/o_voxel_info.txt"
expect 2 "zero.stl: no triangles" "$work/o_voxel_info.txt" -- "$bin" voxelize "$work/zero.stl" --dx 0.1 -o "$work/o_voxel_info.txt"

# The homework's models, when ../shared is there.
if [ -d "$hw" ]; then
  expect 0 "tetra: .* 6 handles" "$work/spot.mesh" -- "$bin" tetra "$hw/spot.stl" --handles "$hw/spot_handles.txt" -o "$work/spot.mesh"
  expect 0 "simplified the surface from 13828 to" "$work/bunny.vtk" -- "$bin" tetra "$hw/bunny.stl" --handles "$hw/bunny_handles.txt" -o "$work/bunny.vtk"
  expect 0 "tetra: 148 vertices, 342 tets" "$work/frame.mesh" -- "$bin" tetra --vertices "$hw/results/frame_tetmesh_v.txt" --tets "$hw/results/frame_tetmesh_t.txt" -o "$work/frame.mesh"
  expect 0 "tetra: 8 vertices, 5 tets" "$work/cube.mesh" -- "$bin" tetra "$hw/cube_voxel_info.txt" --voxel-split 5 -o "$work/cube.mesh"
else
  echo "shared data absent ($hw): homework model checks skipped"
fi

echo "tetra_cli: $pass passed, $fail failed"
[ $fail = 0 ]
