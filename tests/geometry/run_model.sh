#!/bin/sh
# Renders one corpus model with scadform and with openscad (live) and compares the solids with
# stl_compare. Directives in the model's comments:
#   // compare: counts       also require equal vertex/facet counts (single primitives)
#   // tol: 1e-4            a looser relative tolerance (say why in the model)
# Exit codes of the two programs must agree; when both fail, the "Current top level object"
# line must agree. Exit 77 (ctest SKIP) when openscad is not installed.
# usage: run_model.sh SCADFORM STL_COMPARE MODEL.scad WORKDIR
set -u
scadform=$1 compare=$2 model=$3 work=$4
command -v openscad >/dev/null 2>&1 || { echo "openscad not on PATH: skipped"; exit 77; }
name=$(basename "$model" .scad)
mkdir -p "$work"
ours="$work/$name.scadform.stl" theirs="$work/$name.openscad.stl"
rm -f "$ours" "$theirs"
start=$(date +%s.%N)
"$scadform" "$model" -o "$ours" 2>"$work/$name.scadform.err"
rc_ours=$?
mid=$(date +%s.%N)
openscad -o "$theirs" "$model" 2>"$work/$name.openscad.err"
rc_theirs=$?
end=$(date +%s.%N)
echo "times: scadform $(echo "$mid - $start" | bc) s, openscad $(echo "$end - $mid" | bc) s"
if [ "$rc_ours" != "$rc_theirs" ]; then
  echo "exit codes differ: scadform $rc_ours, openscad $rc_theirs"
  cat "$work/$name.scadform.err"
  exit 1
fi
if [ "$rc_ours" != 0 ]; then
  a=$(grep "^Current top level object" "$work/$name.scadform.err")
  b=$(grep "^Current top level object" "$work/$name.openscad.err")
  [ "$a" = "$b" ] || { echo "messages differ: '$a' vs '$b'"; exit 1; }
  [ ! -e "$ours" ] || { echo "scadform left an output file after failing"; exit 1; }
  echo "both failed alike: $a"
  exit 0
fi
args=""
grep -q "^// compare: counts" "$model" && args="--counts"
tol=$(sed -n 's|^// tol: *\([0-9.e-]*\).*|\1|p' "$model" | head -1)
[ -n "$tol" ] && args="$args --tol $tol"
"$compare" "$ours" "$theirs" $args
