#!/usr/bin/env bash
# Load each homework file type in the viewer (voxel file, STL, handles file) and check the
# vertex and handle counts of what it saves against the command-line pipeline.
source "$(dirname "$0")/common.sh"
DATA=${SHARED_DIR:-}/data/hw3/BBW
if [ ! -d "$DATA" ]; then echo "SKIP: ../shared/data/hw3 is absent"; exit 77; fi

# Voxel file: the saved surface has as many vertices as the tetra command's boundary surface.
printf 'wait\nsave-mesh %s\nquit\n' "$WORK/voxel.obj" >"$WORK/v.txt"
run_view "$DATA/cube_voxel_info.txt" --script "$WORK/v.txt" || fail "voxel load failed"
"$SCADFORM" tetra "$DATA/cube_voxel_info.txt" -o "$WORK/voxel_cli.obj" >/dev/null 2>&1 ||
  fail "scadform tetra failed on the voxel file"
a=$(grep -c '^v ' "$WORK/voxel.obj"); b=$(grep -c '^v ' "$WORK/voxel_cli.obj")
[ "$a" = "$b" ] && [ "$a" -gt 0 ] || fail "voxel surface: viewer $a vertices, tetra $b"

# STL + handles file: every handle survives the load and is saved back.
printf 'wait\nsave-handles %s\nsave-mesh %s\nquit\n' "$WORK/h.txt" "$WORK/frame.obj" >"$WORK/f.txt"
run_view "$DATA/frame.stl" --handles "$DATA/frame_handles.txt" --script "$WORK/f.txt" ||
  fail "frame load failed"
want=$(awk "{ print \$1; exit }" "$DATA/frame_handles.txt")
got=$(awk "{ print \$1; exit }" "$WORK/h.txt")
[ "$want" = "$got" ] || fail "handles: file has $want positions, viewer saved $got"
[ "$(grep -c '^v ' "$WORK/frame.obj")" -gt 0 ] || fail "frame surface is empty"

# A script error names the line and exits non-zero.
printf 'wait\nmethod magic\n' >"$WORK/bad.txt"
if run_view "$DATA/frame.stl" --script "$WORK/bad.txt" 2>"$WORK/err.txt"; then
  fail "a bad script command did not fail"
fi
grep -q "bad.txt:2:" "$WORK/err.txt" || fail "script error does not name its line: $(cat "$WORK/err.txt")"
echo "viewer homework file test passed ($a voxel surface vertices, $got handles)"
