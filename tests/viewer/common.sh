# Shared helpers of the viewer tests: run the viewer under Xvfb and map world points to window
# pixels with the camera documented in viewer/include/viewer/viewer.h.
set -euo pipefail

SCADFORM=${SCADFORM:?set SCADFORM to the scadform binary}
WIDTH=1280
HEIGHT=800
PANEL=320
FOV=30

WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

# run_view ARGS... : the viewer under a private X server.
run_view() {
  if ! command -v xvfb-run >/dev/null; then echo "xvfb-run missing" >&2; exit 1; fi
  xvfb-run -a -s "-screen 0 ${WIDTH}x${HEIGHT}x24" "$SCADFORM" view "$@"
}

# pixel LO_X LO_Y LO_Z HI_X HI_Y HI_Z X Y Z [YAW] : window pixel of world point (X,Y,Z) after
# `camera fit` on the box [LO,HI] (eye on +z, looking down -z, +y up, distance r/sin(fov/2)).
pixel() {
  awk -v lx="$1" -v ly="$2" -v lz="$3" -v hx="$4" -v hy="$5" -v hz="$6" \
      -v x="$7" -v y="$8" -v z="$9" -v W="$WIDTH" -v H="$HEIGHT" -v P="$PANEL" -v F="$FOV" 'BEGIN {
    pi = atan2(0, -1); t = sin(F * pi / 360) / cos(F * pi / 360);
    cx = (lx + hx) / 2; cy = (ly + hy) / 2; cz = (lz + hz) / 2;
    r = sqrt((hx - lx)^2 + (hy - ly)^2 + (hz - lz)^2) / 2;
    d = r / sin(F * pi / 360);
    vw = W - P; vh = H; aspect = vw / vh;
    depth = d - (z - cz);
    ndcx = (x - cx) / (depth * t * aspect); ndcy = (y - cy) / (depth * t);
    printf "%.2f %.2f\n", P + (ndcx + 1) / 2 * vw, (1 - ndcy) / 2 * vh;
  }'
}
