#!/usr/bin/env bash
# Renders the README gallery with scadform's scripted viewer (under Xvfb): one image of each
# parameter set of examples/parametric_lattice.scad and examples/htree_trivet.scad, and a
# before/after pair of the lattice and trivet deformation demos of examples/deform/.
#
#   docs/make_gallery.sh [BUILD_DIR]      (BUILD_DIR defaults to ./build)
#
# Writes docs/img/gallery_*.png. Each parameter set becomes a small .scad that includes the
# example and assigns the set's values (as -D would), which `scadform tetra` renders and
# tetrahedralizes in memory; the viewer then shows that tet mesh. (Going through an STL file
# does not work for the lattice: the STL's 6-digit coordinates leave T-junctions where the
# holes meet the rim, and the tetrahedralizer rejects the surface.)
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

# sets JSON: "name k=v k=v ..." per parameter set of a customizer file.
sets() {
  awk '/^[ \t]*"[^"]+"[ \t]*:[ \t]*\{/ && !/parameterSets/ {
    line = $0; gsub(/[{},"]/, " ", line); n = split(line, a, /[ \t:]+/); out = ""
    for (i = 1; i <= n; i++) if (a[i] != "") out = out (out == "" ? "" : " ") a[i]
    n = split(out, b, " "); s = b[1]
    for (i = 2; i + 1 <= n; i += 2) s = s " " b[i] "=" b[i + 1]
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

# mesh NAME SCAD [HANDLES] k=v ...: writes WORK/NAME.scad (SCAD included, then the values) and
# its tet mesh WORK/NAME.mesh; the surface is not simplified (the viewer would simplify one of
# more than 10000 triangles, and on fine_lace that makes it self-intersect).
mesh() {
  local name=$1 scad=$2 handles=()
  shift 2
  if [ $# -gt 0 ] && [ -f "$1" ]; then handles=(--handles "$1"); shift; fi
  { echo "include <$scad>"; for kv in "$@"; do echo "${kv%%=*} = ${kv#*=};"; done; } >"$WORK/$name.scad"
  "$SCADFORM" tetra "$WORK/$name.scad" "${handles[@]}" --max-faces 0 -o "$WORK/$name.mesh" \
    >"$WORK/$name.tetra.log" 2>&1 ||
    { cat "$WORK/$name.tetra.log" >&2; echo "scadform tetra failed on $name" >&2; exit 1; }
}

# Each parameter set of each example.
while read -r name values; do
  # shellcheck disable=SC2086
  mesh "lattice_$name" "$REPO/examples/parametric_lattice.scad" $values
  view "lattice_$name" "lattice_$name.mesh" "$ANGLE"
done < <(sets "$REPO/examples/parametric_lattice.json")
while read -r name values; do
  # shellcheck disable=SC2086
  mesh "trivet_$name" "$REPO/examples/htree_trivet.scad" $values
  view "trivet_$name" "trivet_$name.mesh" 'camera pitch -30\ncamera yaw 10'
done < <(sets "$REPO/examples/htree_trivet.json")

# Deformation demos: the rest part tetrahedralized with its handles inserted, the same tet
# mesh deformed by `scadform deform`, both shown in one viewer session from the same direction.
# pair NAME SCAD HANDLES POSE CAMERA_LINES [k=v ...]
pair() {
  local name=$1 scad=$2 handles=$3 pose=$4 lines=$5
  shift 5
  mesh "${name}_rest" "$scad" "$handles" "$@"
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
read -r _ lattice1 < <(sets "$REPO/examples/parametric_lattice.json" | grep '^parametric1 ')
read -r _ coaster < <(sets "$REPO/examples/htree_trivet.json" | grep '^small_coaster ')
# shellcheck disable=SC2086
pair lattice "$REPO/examples/parametric_lattice.scad" "$D/lattice_handles.txt" \
  "$D/lattice_pose.txt" "$SIDE" $lattice1
# shellcheck disable=SC2086
pair trivet "$REPO/examples/htree_trivet.scad" "$D/trivet_handles.txt" "$D/trivet_pose.txt" \
  "$SIDE" $coaster
