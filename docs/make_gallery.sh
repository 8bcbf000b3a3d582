#!/usr/bin/env bash
# Renders the README gallery with scadform's scripted viewer (under Xvfb): one image of each
# parameter set of examples/parametric_lattice.scad and examples/htree_trivet.scad, and a
# before/after pair of the lattice and trivet deformation demos of examples/deform/.
#
#   docs/make_gallery.sh [BUILD_DIR]      (BUILD_DIR defaults to ./build)
#
# Writes docs/img/gallery_*.png. The models are rendered to STL and tetrahedralized by scadform
# first (the viewer takes the tet mesh); the lattice goes through examples/deform/lattice_deform.scad, the same part
# with its rim overlapping the layers by 0.05 mm, because the flush lattice's exported surface
# has T-junctions the viewer's tetrahedralizer rejects (see examples/deform/README.md).
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$REPO/build}
SCADFORM=${SCADFORM:-$BUILD/cli/scadform}
IMG=$REPO/docs/img
SIZE=960x640
[ -x "$SCADFORM" ] || { echo "no scadform binary at $SCADFORM" >&2; exit 1; }
SCADFORM=$(realpath "$SCADFORM")  # the viewer runs in the work folder
command -v xvfb-run >/dev/null || { echo "xvfb-run is missing (apt-get install xvfb)" >&2; exit 1; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$IMG"

# sets JSON: "name -D k=v -D k=v ..." per parameter set of a customizer file.
sets() {
  awk '/^[ \t]*"[^"]+"[ \t]*:[ \t]*\{/ && !/parameterSets/ {
    line = $0; gsub(/[{},"]/, " ", line); n = split(line, a, /[ \t:]+/); out = ""
    for (i = 1; i <= n; i++) if (a[i] != "") out = out (out == "" ? "" : " ") a[i]
    n = split(out, b, " "); s = b[1]
    for (i = 2; i + 1 <= n; i += 2) s = s " -D " b[i] "=" b[i + 1]
    print s
  }' "$1"
}

# view NAME MODEL SCRIPT_LINES [VIEW ARGS...]: one screenshot of MODEL (a path relative to the
# work folder, where the viewer runs) after SCRIPT_LINES.
view() {
  local name=$1 model=$2 lines=$3; shift 3
  printf 'wait\ncamera fit\n%b\nscreenshot %s\nquit\n' "$lines" "$name.png" >"$WORK/$name.txt"
  (cd "$WORK" && xvfb-run -a -s "-screen 0 1280x800x24" "$SCADFORM" view "$model" --size $SIZE \
    --script "$name.txt" "$@") >"$WORK/$name.log" 2>&1 ||
    { cat "$WORK/$name.log" >&2; echo "viewer failed on $name" >&2; exit 1; }
  mv "$WORK/$name.png" "$IMG/gallery_$name.png"
  echo "docs/img/gallery_$name.png"
}

ANGLE='camera pitch -55\ncamera yaw 25'

# Each parameter set of each example.
render() {  # render SCAD OUT.stl DEFINES...
  local scad=$1 out=$2; shift 2
  "$SCADFORM" "$scad" "$@" -q -o "$out" || { echo "scadform failed on $scad $*" >&2; exit 1; }
}
# mesh IN.stl: prints the path of IN's tet mesh, made without simplifying the surface (the
# viewer simplifies a surface of more than 10000 triangles, and on fine_lace that makes it
# self-intersect).
mesh() {
  "$SCADFORM" tetra "$1" --max-faces 0 -o "${1%.stl}.mesh" >/dev/null 2>&1 ||
    { echo "scadform tetra failed on $1" >&2; exit 1; }
  basename "${1%.stl}.mesh"
}
while read -r name defines; do
  # shellcheck disable=SC2086
  render "$REPO/examples/deform/lattice_deform.scad" "$WORK/lattice_$name.stl" $defines
  m=$(mesh "$WORK/lattice_$name.stl")
  view "lattice_$name" "$m" "$ANGLE"
done < <(sets "$REPO/examples/parametric_lattice.json")
while read -r name defines; do
  # shellcheck disable=SC2086
  render "$REPO/examples/htree_trivet.scad" "$WORK/trivet_$name.stl" $defines
  m=$(mesh "$WORK/trivet_$name.stl")
  view "trivet_$name" "$m" 'camera pitch -30\ncamera yaw 10'
done < <(sets "$REPO/examples/htree_trivet.json")

# Deformation demos: the rest part tetrahedralized with its handles inserted, the same tet
# mesh deformed by `scadform deform`, both shown in one viewer session from the same direction.
# pair NAME REST.stl HANDLES POSE CAMERA_LINES
pair() {
  local name=$1 rest=$2 handles=$3 pose=$4 lines=$5
  "$SCADFORM" tetra "$rest" --handles "$handles" -o "$WORK/${name}_rest.mesh" >/dev/null 2>&1 ||
    { echo "scadform tetra failed on $rest" >&2; exit 1; }
  "$SCADFORM" deform "$WORK/${name}_rest.mesh" --handles "$handles" --pose "$pose" \
    -o "$WORK/${name}_posed.mesh" 2>/dev/null || { echo "scadform deform failed on $name" >&2; exit 1; }
  printf 'wait\ncamera fit\n%b\nscreenshot %s\nload %s\nwait\ncamera fit\n%b\nscreenshot %s\nquit\n' \
    "$lines" "${name}_before.png" "${name}_posed.mesh" "$lines" "${name}_after.png" >"$WORK/$name.txt"
  (cd "$WORK" && xvfb-run -a -s "-screen 0 1280x800x24" "$SCADFORM" view "${name}_rest.mesh" \
    --handles "$handles" --size $SIZE --script "$name.txt") >"$WORK/$name.log" 2>&1 ||
    { cat "$WORK/$name.log" >&2; echo "viewer failed on $name" >&2; exit 1; }
  for s in before after; do
    mv "$WORK/${name}_$s.png" "$IMG/gallery_${name}_$s.png"
    echo "docs/img/gallery_${name}_$s.png"
  done
}
D=$REPO/examples/deform
SIDE='camera pitch -70\ncamera yaw 15'
pair lattice "$WORK/lattice_parametric1.stl" "$D/lattice_handles.txt" "$D/lattice_pose.txt" "$SIDE"
pair trivet "$WORK/trivet_small_coaster.stl" "$D/trivet_handles.txt" "$D/trivet_pose.txt" "$SIDE"
