#!/usr/bin/env bash
# The homework's BBW scenarios on frame, spot, tyra and bunny (read from ../shared/data/hw3/BBW,
# never copied): tetrahedralize once with the handles inserted (MODEL.mesh), compute the weights
# on that mesh with every method (nearest, linear, BBW, BBW without bounds, BBW without
# normalization), and deform it with this folder's MODEL_pose.txt using each method's weights
# (OUT_DIR/MODEL_deformed_METHOD.off, the deformed boundary surface).
#
#   examples/deform/homework.sh [BUILD_DIR] [OUT_DIR] [MODEL ...]
#
# BUILD_DIR defaults to ./build (the scadform binary is BUILD_DIR/cli/scadform), OUT_DIR to
# ./homework_out, MODEL to all four. SHARED_DIR (default: ../shared next to the repository)
# locates the data. Exits 77 when the data is absent, 1 when a command fails.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
REPO=$(cd "$HERE/../.." && pwd)
BUILD=${1:-$REPO/build}
OUT=${2:-homework_out}
shift $(($# > 2 ? 2 : $#))
MODELS=("$@")
[ ${#MODELS[@]} -gt 0 ] || MODELS=(frame spot tyra bunny)
SCADFORM=${SCADFORM:-$BUILD/cli/scadform}
DATA=${SHARED_DIR:-$REPO/../shared}/data/hw3/BBW
if [ ! -d "$DATA" ]; then echo "SKIP: $DATA is absent" >&2; exit 77; fi
[ -x "$SCADFORM" ] || { echo "no scadform binary at $SCADFORM" >&2; exit 1; }
mkdir -p "$OUT"

# run NAME CMD...: runs a command, prints its wall time.
run() {
  local name=$1; shift
  local t0 t1
  t0=$(date +%s.%N)
  if ! "$@" >"$OUT/$name.log" 2>&1; then
    echo "FAILED: $*" >&2; cat "$OUT/$name.log" >&2; exit 1
  fi
  t1=$(date +%s.%N)
  printf '%-30s %8.3f s   %s\n' "$name" "$(echo "$t1 - $t0" | bc)" "$(tail -n 1 "$OUT/$name.log")"
}

for m in "${MODELS[@]}"; do
  in=$DATA/$m.stl
  h=$DATA/${m}_handles.txt
  pose=$HERE/${m}_pose.txt
  echo "== $m"
  run "${m}_tetra" "$SCADFORM" tetra "$in" --handles "$h" -o "$OUT/$m.mesh"
  for method in nearest linear bbw; do
    run "${m}_weights_$method" "$SCADFORM" weights "$OUT/$m.mesh" --handles "$h" --method $method \
      -o "$OUT/${m}_$method.dmat"
  done
  # Homework questions 3.1 (no [0,1] bounds) and 3.2 (no row normalization).
  run "${m}_weights_bbw_nobounds" "$SCADFORM" weights "$OUT/$m.mesh" --handles "$h" --no-bounds \
    -o "$OUT/${m}_bbw_nobounds.dmat"
  run "${m}_weights_bbw_nonorm" "$SCADFORM" weights "$OUT/$m.mesh" --handles "$h" --no-normalize \
    -o "$OUT/${m}_bbw_nonorm.dmat"
  for w in nearest linear bbw bbw_nobounds bbw_nonorm; do
    run "${m}_deform_$w" "$SCADFORM" deform "$OUT/$m.mesh" --handles "$h" --pose "$pose" \
      --weights "$OUT/${m}_$w.dmat" -o "$OUT/${m}_deformed_$w.off"
  done
  # frame also has the homework's own tet mesh and reference weights: the homework's handle
  # rule (squared distance 1e-7, i.e. distance 3.2e-4) on that mesh.
  if [ "$m" = frame ] && [ -f "$DATA/results/frame_tetmesh_v.txt" ]; then
    run frame_weights_reference_mesh "$SCADFORM" weights --vertices "$DATA/results/frame_tetmesh_v.txt" \
      --tets "$DATA/results/frame_tetmesh_t.txt" --handles "$h" --handle-tolerance 3.2e-4 \
      --format lbs -o "$OUT/frame_reference_mesh_bbw.txt"
  fi
done
echo "outputs in $OUT"
