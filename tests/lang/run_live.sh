#!/usr/bin/env bash
# Live conformance: regenerates every corpus file's output with the openscad on PATH into a
# temporary folder and compares it with the committed expected files (a stale expected file
# cannot hide a difference), then compares scadform's output with that live output.
# Exits 77 (ctest SKIP_RETURN_CODE) when openscad is not on PATH.
#   run_live.sh SCADFORM [JOBS]
set -uo pipefail
[ $# -ge 1 ] || { echo "usage: run_live.sh SCADFORM [JOBS]" >&2; exit 2; }
command -v openscad >/dev/null || { echo "openscad not on PATH: skipping"; exit 77; }
here=$(cd "$(dirname "$0")" && pwd -P)
cd "$here" || exit 2
. ./common.sh

# One corpus file: both programs, each into its own folder; writes a verdict line to
# $tmp/verdict/<file>.
one() {
  local f=$1 tmp=$2 scadform=$3 d base
  . ./common.sh
  base=${f%.scad}
  d="$tmp/work/$base"
  mkdir -p "$d/o" "$d/s"
  lang_run openscad openscad "$f" "$d/o"
  local stale="" diff=""
  if ! cmp -s "$d/o/out.echo" "$base.expected.echo" || ! cmp -s "$d/o/rc" "$base.expected.rc"; then
    stale=1
  fi
  if [ -x "$scadform" ]; then
    lang_run "$scadform" scadform "$f" "$d/s"
    if ! cmp -s "$d/o/out.echo" "$d/s/out.echo" || ! cmp -s "$d/o/rc" "$d/s/rc"; then diff=1; fi
  else
    diff=1
  fi
  printf '%s %s\n' "${stale:+STALE}" "${diff:+DIFF}" >"$tmp/verdict/$base"
}
stale() {
  local base=${1%.scad} o=$2/work/${1%.scad}/o
  echo "=== STALE expected file for $1: openscad now prints (--- committed, +++ live)"
  diff -u --label committed --label live "$base.expected.echo" "$o/out.echo" | head -n 20
  echo "committed rc $(cat "$base.expected.rc"), live rc $(cat "$o/rc")"
}
differs() {
  local w=$2/work/${1%.scad}
  echo "=== $1: scadform differs from live openscad (--- openscad, +++ scadform)"
  diff -u --label openscad --label scadform "$w/o/out.echo" "$w/s/out.echo" 2>/dev/null |
    head -n 12
  echo "openscad rc $(cat "$w/o/rc"), scadform rc $(cat "$w/s/rc" 2>/dev/null)"
}
corpus_live one stale differs "${2:-2}" "$1" "$here"
