#!/bin/sh
# bench/csg/slowest.sh [BUILD_DIR] [N]: the N (default 5) slowest tests/geometry models,
# rendered by scadform and openscad 2021.01 side by side.
#
# Pass 1 renders every tests/geometry/*.scad once with each program and ranks the models by
# the larger of the two CPU times (user + system: less disturbed by a shared machine than wall
# time); pass 2 times the top N best-of-3 (wall seconds, GNU time)
# and prints a Markdown table with the ratio openscad/scadform (> 1: scadform is faster);
# with RESULTS=1 the table also goes into bench/csg/RESULTS.md between its slowest:begin/end
# marker lines.
# A model both programs refuse (malformed input) still counts: its time is the time to fail.
set -u
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
count=${2:-5}
scadform=$build/cli/scadform
models=$here/../../tests/geometry
[ -x "$scadform" ] || { echo "no scadform at $scadform (pass the build dir)"; exit 2; }
command -v openscad >/dev/null || { echo "openscad not on PATH"; exit 2; }
[ -x /usr/bin/time ] || { echo "GNU time missing (Debian package 'time')"; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

wall() { # wall CMD... -> elapsed seconds (the command's output is discarded)
  /usr/bin/time -f "%e" -o "$tmp/t" "$@" >/dev/null 2>&1
  tail -1 "$tmp/t"
}
cpu() { # cpu CMD... -> user + system seconds
  /usr/bin/time -f "%U %S" -o "$tmp/t" "$@" >/dev/null 2>&1
  tail -1 "$tmp/t" | awk '{ print $1 + $2 }'
}
best3() { # best3 CMD... -> the smallest of three wall times
  a=$(wall "$@")
  b=$(wall "$@")
  c=$(wall "$@")
  printf '%s\n%s\n%s\n' "$a" "$b" "$c" | sort -n | head -1
}

# Pass 1: rank.
for m in "$models"/*.scad; do
  name=$(basename "$m" .scad)
  so=$(cpu "$scadform" "$m" -o "$tmp/$name.ours.stl")
  st=$(cpu openscad -o "$tmp/$name.theirs.stl" "$m")
  echo "$so $st $name" | awk '{ m = $1 > $2 ? $1 : $2; print m, $3 }'
done | sort -rn | head -"$count" | awk '{ print $2 }' >"$tmp/top"

# Pass 2: time the slowest side by side.
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
{
  echo "| model | scadform s (best of 3) | openscad s (best of 3) | ratio (openscad/scadform) |"
  echo "|---|---:|---:|---:|"
  while read -r name; do
    m=$models/$name.scad
    so=$(best3 "$scadform" "$m" -o "$tmp/$name.ours.stl")
    st=$(best3 openscad -o "$tmp/$name.theirs.stl" "$m")
    ratio=$(awk -v a="$st" -v b="$so" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "-" }')
    printf "| %s | %.2f | %.2f | %s |\n" "$name" "$so" "$st" "$ratio"
  done <"$tmp/top"
  echo
  echo "$(date -u +%Y-%m-%d), load average before: $load_before, after: $(cut -d' ' -f1-3 /proc/loadavg)."
} >"$tmp/table.md"
cat "$tmp/table.md"
results=$here/RESULTS.md
if [ "${RESULTS:-0}" = 1 ] && grep -q '^<!-- slowest:begin -->$' "$results"; then
  awk -v gen="$tmp/table.md" '
    /^<!-- slowest:begin -->$/ { print; while ((getline line < gen) > 0) print line; skip = 1; next }
    /^<!-- slowest:end -->$/ { skip = 0 }
    !skip { print }' "$results" >"$tmp/results.md" && cp "$tmp/results.md" "$results"
fi
