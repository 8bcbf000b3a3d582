#!/usr/bin/env bash
# Load a .scad bar, click three handles onto it in Create mode, switch to BBW and Manipulate,
# drag handle 0 upwards, and check the saved handles, weights and deformed mesh.
source "$(dirname "$0")/common.sh"
HERE=$(cd "$(dirname "$0")" && pwd)

# The bar spans [-30,30] x [-5,5] x [-5,5]; its top face z = 5 faces the camera.
BOX="-30 -5 -5 30 5 5"
read -r ax ay <<<"$(pixel $BOX -27 -3 5)"
read -r bx by <<<"$(pixel $BOX 27 -3 5)"
read -r cx cy <<<"$(pixel $BOX 27 3 5)"
ty=$(awk -v y="$ay" 'BEGIN { print y - 80 }')

cat >"$WORK/s.txt" <<SCRIPT
wait
camera fit
mode create
click $ax $ay
click $bx $by
click $cx $cy
save-handles $WORK/h.txt
method bbw
mode manipulate
wait
save-mesh $WORK/rest.obj
save-weights $WORK/w.dmat
drag $ax $ay $ax $ty
save-mesh $WORK/moved.obj
save-pose $WORK/pose.txt
quit
SCRIPT
run_view "$HERE/bar.scad" --script "$WORK/s.txt" || fail "viewer exited with $?"

n=$(awk "{ print \$1; exit }" "$WORK/h.txt")
[ "$n" = 3 ] || fail "expected 3 handles, the saved file has $n"

# dmat: "cols rows", then the values column by column.
awk 'NR == 1 { cols = $1; rows = $2; next }
     { for (i = 1; i <= NF; ++i) { v = $i; r = k % rows; sum[r] += v; k++;
         if (v < -1e-9 || v > 1 + 1e-9) bad++ } }
     END {
       if (cols != 3) { print "weights have " cols " columns, not 3"; exit 1 }
       if (k != rows * cols) { print "weights: " k " values for " rows "x" cols; exit 1 }
       if (bad) { print bad " weights outside [0,1]"; exit 1 }
       for (r = 0; r < rows; ++r) if (sum[r] < 1 - 1e-9 || sum[r] > 1 + 1e-9) {
         print "row " r " sums to " sum[r]; exit 1 }
     }' "$WORK/w.dmat" || fail "weights are not bounded partitions of unity"

# The first click made handle 0 on the top face near (-27,-3,5), snapped to a mesh vertex.
read -r hx hy hz <<<"$(awk '{ print $3, $4, $5 }' "$WORK/h.txt")"
awk -v x="$hx" -v y="$hy" -v z="$hz" 'BEGIN {
  exit !((x + 27)^2 + (y + 3)^2 + (z - 5)^2 < 4 && z > 4.999) }' ||
  fail "handle 0 is at ($hx, $hy, $hz), not on the top face where the first click was"

# The vertex at the dragged handle moved up; vertices at the far end stayed.
paste -d' ' <(grep '^v ' "$WORK/rest.obj") <(grep '^v ' "$WORK/moved.obj") | awk -v hx="$hx" -v hy="$hy" -v hz="$hz" '
  { dx = $6 - $2; dy = $7 - $3; dz = $8 - $4; d = sqrt(dx*dx + dy*dy + dz*dz);
    near = sqrt(($2 - hx)^2 + ($3 - hy)^2 + ($4 - hz)^2);
    if (near < 1e-6) { hit = 1; up = dy }
    if ($2 > 29.9) { far++; if (d > maxfar) maxfar = d } }
  END {
    if (!hit) { print "no vertex at the dragged handle"; exit 1 }
    if (up < 3) { print "the dragged handle moved only " up " up"; exit 1 }
    if (!far || maxfar > 0.05 * up) { print "the far end moved by " maxfar; exit 1 }
    printf "dragged handle moved %.3f up; far end moved at most %.2g\n", up, maxfar
  }' || fail "deformation is not where the drag was"
echo "viewer click/drag test passed"
