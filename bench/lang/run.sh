#!/usr/bin/env bash
# bench/lang: pure-language workloads (bench/lang/*.scad) through openscad and scadform side by
# side. Each program runs each workload 3 times (`openscad -o x.echo W.scad`,
# `scadform W.scad -o x.echo`); the best wall time counts. The two .echo outputs must be
# identical (else the row says DIFFERENT and the script exits 1). Prints a Markdown table.
#   bench/lang/run.sh BUILD_DIR
set -uo pipefail
build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd -P)
case "$build" in /*) ;; *) build=$(pwd -P)/$build ;; esac
scadform=$build/cli/scadform
runs=${BENCH_RUNS:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
have_openscad=1
command -v openscad >/dev/null || have_openscad=0
have_scadform=1
[ -x "$scadform" ] || have_scadform=0

# best PROGRAM KIND FILE OUT: "WALL CPU", the best wall-clock and the best CPU (user + system)
# seconds of $runs runs (bash's time keyword, no external timer); the last run's .echo in OUT.
best() {
  local prog=$1 kind=$2 file=$3 out=$4 i bw="" bc="" rc line
  local TIMEFORMAT='%R %U %S'
  for ((i = 0; i < runs; i++)); do
    rm -f "$out"
    if [ "$kind" = openscad ]; then
      { time "$prog" -o "$out" "$file" >/dev/null 2>&1 </dev/null; } 2>"$tmp/time"
    else
      { time "$prog" "$file" -o "$out" >/dev/null 2>&1 </dev/null; } 2>"$tmp/time"
    fi
    rc=$?
    [ $rc -eq 0 ] && [ -f "$out" ] || { echo "failed failed"; return; }
    read -r line <"$tmp/time"
    read -r bw bc <<<"$(awk -v t="$line" -v bw="$bw" -v bc="$bc" 'BEGIN {
      split(t, a, " "); w = a[1]; c = a[2] + a[3]
      if (bw == "" || w < bw) bw = w
      if (bc == "" || c < bc) bc = c
      printf "%.3f %.3f", bw, bc }')"
  done
  echo "$bw $bc"
}

echo "## bench/lang ($(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg))"
echo
echo "Best of $runs runs each: wall-clock seconds, and CPU (user + system) seconds, which a loaded machine disturbs less. ratio = openscad / scadform (above 1: scadform is faster)."
echo
echo "| workload | openscad s | scadform s | ratio | openscad CPU s | scadform CPU s | CPU ratio | outputs |"
echo "|---|---:|---:|---:|---:|---:|---:|---|"
cd "$here" || exit 2
status=0 tot_o=0 tot_s=0 tot_oc=0 tot_sc=0
div() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.2f", a / b; else printf "n/a" }'; }
add() { awk -v a="$1" -v b="$2" 'BEGIN { print a + b }'; }
for w in *.scad; do
  name=${w%.scad}
  o=n/a oc=n/a s=n/a sc=n/a ratio=n/a cratio=n/a same=n/a
  [ $have_openscad = 1 ] && read -r o oc <<<"$(best openscad openscad "$w" "$tmp/o.echo")"
  [ $have_scadform = 1 ] && read -r s sc <<<"$(best "$scadform" scadform "$w" "$tmp/s.echo")"
  if [ $have_openscad = 1 ] && [ $have_scadform = 1 ]; then
    if [ "$s" != failed ] && [ "$o" != failed ] && cmp -s "$tmp/o.echo" "$tmp/s.echo"; then
      same=identical
    else
      same=DIFFERENT
      status=1
    fi
  fi
  case "$o$s" in *n/a* | *failed*) ;; *)
    ratio=$(div "$o" "$s")
    cratio=$(div "$oc" "$sc")
    case "$name" in 0_*) ;; *) # baselines (0_*) stay out of the total
      tot_o=$(add "$tot_o" "$o") tot_s=$(add "$tot_s" "$s")
      tot_oc=$(add "$tot_oc" "$oc") tot_sc=$(add "$tot_sc" "$sc") ;;
    esac ;;
  esac
  echo "| $name | $o | $s | $ratio | $oc | $sc | $cratio | $same |"
done
if [ "$tot_s" != 0 ]; then
  printf '| **total** (without baselines) | %.3f | %.3f | %s | %.3f | %.3f | %s | |\n' "$tot_o" "$tot_s" "$(div "$tot_o" "$tot_s")" \
    "$tot_oc" "$tot_sc" "$(div "$tot_oc" "$tot_sc")"
fi
if [ $have_scadform = 0 ]; then echo; echo "scadform not built at $scadform: only openscad timed."; fi
if [ $have_openscad = 0 ]; then echo; echo "openscad not on PATH: only scadform timed."; fi
exit $status
