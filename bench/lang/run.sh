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

# best PROGRAM KIND FILE OUT: best wall time in seconds of $runs runs; the last run's .echo in OUT.
best() {
  local prog=$1 kind=$2 file=$3 out=$4 i t0 t1 b="" rc
  for ((i = 0; i < runs; i++)); do
    rm -f "$out"
    t0=$EPOCHREALTIME
    if [ "$kind" = openscad ]; then
      "$prog" -o "$out" "$file" >/dev/null 2>&1 </dev/null
    else
      "$prog" "$file" -o "$out" >/dev/null 2>&1 </dev/null
    fi
    rc=$?
    t1=$EPOCHREALTIME
    [ $rc -eq 0 ] || { echo "failed"; return; }
    b=$(awk -v a="$t0" -v c="$t1" -v b="$b" 'BEGIN { t = c - a; if (b == "" || t < b) b = t; printf "%.3f", b }')
  done
  echo "$b"
}

echo "## bench/lang ($(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg))"
echo
echo "Best of $runs wall-clock runs each. ratio = openscad time / scadform time (above 1: scadform is faster)."
echo
echo "| workload | openscad s | scadform s | ratio | outputs |"
echo "|---|---:|---:|---:|---|"
cd "$here" || exit 2
status=0 tot_o=0 tot_s=0
for w in *.scad; do
  name=${w%.scad}
  o=n/a s=n/a ratio=n/a same=n/a
  [ $have_openscad = 1 ] && o=$(best openscad openscad "$w" "$tmp/o.echo")
  [ $have_scadform = 1 ] && s=$(best "$scadform" scadform "$w" "$tmp/s.echo")
  if [ $have_openscad = 1 ] && [ $have_scadform = 1 ]; then
    if [ "$s" != failed ] && [ "$o" != failed ] && cmp -s "$tmp/o.echo" "$tmp/s.echo"; then
      same=identical
    else
      same=DIFFERENT
      status=1
    fi
  fi
  case "$o$s" in *n/a* | *failed*) ;; *)
    ratio=$(awk -v a="$o" -v b="$s" 'BEGIN { printf "%.2f", (b > 0 ? a / b : 0) }')
    tot_o=$(awk -v a="$tot_o" -v b="$o" 'BEGIN { print a + b }')
    tot_s=$(awk -v a="$tot_s" -v b="$s" 'BEGIN { print a + b }') ;;
  esac
  echo "| $name | $o | $s | $ratio | $same |"
done
if [ "$tot_s" != 0 ]; then
  echo "| **total** | $(printf '%.3f' "$tot_o") | $(printf '%.3f' "$tot_s") | $(awk -v a="$tot_o" -v b="$tot_s" 'BEGIN { printf "%.2f", a / b }') | |"
fi
if [ $have_scadform = 0 ]; then echo; echo "scadform not built at $scadform: only openscad timed."; fi
if [ $have_openscad = 0 ]; then echo; echo "openscad not on PATH: only scadform timed."; fi
exit $status
