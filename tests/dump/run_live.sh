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

# One entry: openscad into $tmp/o/<base>, scadform into $tmp/s/<base>; the verdict (STALE,
# DIFF) into $tmp/verdict/<base>, the diffs into $tmp/log/<base>.
one() {
  local f=$1 tmp=$2 scadform=$3 here=$4 base=${1%.scad} v=""
  . "$here/common.sh"
  mkdir -p "$tmp/o/$base" "$tmp/s/$base" "$tmp/log"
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
stale() {
  echo "=== STALE expected files for $1 (--- openscad = committed, +++ live)"
  head -n 20 "$2/log/${1%.scad}.stale"
}
differs() {
  echo "=== $1: scadform differs from live openscad"
  head -n 14 "$2/log/${1%.scad}.diff"
}
cd "$here" || exit 2
corpus_live one stale differs "${2:-2}" "$scadform" "$here"
