#!/usr/bin/env bash
# Live conformance: reruns openscad on every corpus entry into a temporary folder, checks that
# the committed expected files are what it prints now (a stale expected file cannot hide a
# difference), then compares scadform's output with that live output (dump_compare).
# Exits 77 (ctest SKIP_RETURN_CODE) when openscad is not on PATH.
#   run_live.sh SCADFORM [JOBS]
set -uo pipefail
[ $# -ge 1 ] || { echo "usage: run_live.sh SCADFORM [JOBS]" >&2; exit 2; }
command -v openscad >/dev/null || { echo "openscad not on PATH: skipping"; exit 77; }
here=$(cd "$(dirname "$0")" && pwd -P)
. "$here/common.sh"
scadform=$(dump_program "$1")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# One entry: openscad into $tmp/o/<base>, scadform into $tmp/s/<base>; the verdict (STALE,
# DIFF) into $tmp/verdict/<base>, the diffs into $tmp/log/<base>.
one() {
  local f=$1 tmp=$2 scadform=$3 here=$4 base=${1%.scad} v=""
  . "$here/common.sh"
  mkdir -p "$tmp/o/$base" "$tmp/s/$base"
  dump_run openscad openscad "$f" "$tmp/o/$base" "$here"
  for e in csg stderr; do cp "$tmp/o/$base/out.$e" "$tmp/o/$base/live.expected.$e"; done
  cp "$tmp/o/$base/rc" "$tmp/o/$base/live.expected.rc"
  dump_compare "$here/$base" "$tmp/o/$base" live >"$tmp/log/$base.stale" || v="STALE"
  if [ -x "$scadform" ]; then
    dump_run "$scadform" scadform "$f" "$tmp/s/$base" "$here"
    dump_compare "$tmp/o/$base/live" "$tmp/s/$base" scadform >"$tmp/log/$base.diff" || v="$v DIFF"
  else
    v="$v DIFF"
  fi
  echo "$v" >"$tmp/verdict/$base"
}
export -f one
mkdir -p "$tmp/verdict" "$tmp/log"
cd "$here" || exit 2
printf '%s\0' *.scad |
  xargs -0 -P "${2:-2}" -I{} bash -c 'one "$1" "$2" "$3" "$4"' _ {} "$tmp" "$scadform" "$here"

total=0 stale=0 differ=0
for f in *.scad; do
  base=${f%.scad}
  total=$((total + 1))
  v=$(cat "$tmp/verdict/$base" 2>/dev/null || echo "STALE DIFF")
  case "$v" in *STALE*)
    stale=$((stale + 1))
    echo "=== STALE expected files for $f (--- openscad = committed, +++ live)"
    head -n 20 "$tmp/log/$base.stale" ;;
  esac
  case "$v" in *DIFF*)
    differ=$((differ + 1))
    echo "=== $f: scadform differs from live openscad"
    head -n 14 "$tmp/log/$base.diff" ;;
  esac
done
echo "live: $total corpus files; $stale stale expected files; $((total - differ)) scadform outputs match live openscad, $differ differ"
[ $stale -eq 0 ] && [ $differ -eq 0 ]
