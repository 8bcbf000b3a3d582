#!/usr/bin/env bash
# Screenshots: the PNG has the window's size, the mesh covers a sensible fraction of the view,
# and the heat-map screenshot shows the colormap's colors (which the plain one does not).
source "$(dirname "$0")/common.sh"
HERE=$(cd "$(dirname "$0")" && pwd)
STATS=${PNG_STATS:?set PNG_STATS to the png_stats tool}

cat >"$WORK/s.txt" <<SCRIPT
wait
camera fit
camera yaw 30
camera pitch 25
screenshot $WORK/plain.png
handle-add -30 -5 5
handle-add 30 5 5
handle-add 0 5 5
method nearest
mode manipulate
wait
select-handle 0
heatmap on
screenshot $WORK/heat.png
quit
SCRIPT
run_view "$HERE/bar.scad" --script "$WORK/s.txt" || fail "viewer exited with $?"

read -r w h covered blue red green <<<"$("$STATS" "$WORK/plain.png" $PANEL)"
[ "$w" = $WIDTH ] && [ "$h" = $HEIGHT ] || fail "screenshot is ${w}x${h}, window ${WIDTH}x${HEIGHT}"
awk -v c="$covered" 'BEGIN { exit !(c > 0.05 && c < 0.9) }' || fail "mesh covers $covered of the view"
awk -v b="$blue" -v r="$red" 'BEGIN { exit !(b < 0.005 && r < 0.005) }' ||
  fail "plain screenshot already has heat-map colors (blue $blue, red $red)"

read -r w h covered blue red green <<<"$("$STATS" "$WORK/heat.png" $PANEL)"
awk -v b="$blue" -v r="$red" 'BEGIN { exit !(b > 0.01 && r > 0.01) }' ||
  fail "heat map lacks the colormap's colors (blue $blue, red $red, green $green)"
echo "screenshots: plain covers $covered; heat map blue $blue red $red green $green"
