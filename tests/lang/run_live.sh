#!/usr/bin/env bash
# Live conformance: regenerates every corpus file's output with the openscad on PATH into a
# temporary folder and compares it with the committed expected files (a stale expected file
# cannot hide a difference), then compares scadform's output with that live output.
# Exits 77 (ctest SKIP_RETURN_CODE) when openscad is not on PATH.
#   run_live.sh SCADFORM [JOBS]
set -uo pipefail
[ $# -ge 1 ] || { echo "usage: run_live.sh SCADFORM [JOBS]" >&2; exit 2; }
scadform=$1
jobs=${2:-2}
command -v openscad >/dev/null || { echo "openscad not on PATH: skipping"; exit 77; }
here=$(cd "$(dirname "$0")" && pwd -P)
cd "$here" || exit 2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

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
export -f one
mkdir -p "$tmp/verdict" "$tmp/work"
printf '%s\0' *.scad | xargs -0 -P "$jobs" -I{} bash -c 'one "$1" "$2" "$3"' _ {} "$tmp" "$scadform"

total=0 stale=0 differ=0
for f in *.scad; do
  base=${f%.scad}
  total=$((total + 1))
  v=$(cat "$tmp/verdict/$base" 2>/dev/null || echo "STALE DIFF")
  case "$v" in *STALE*)
    stale=$((stale + 1))
    echo "=== STALE expected file for $f: openscad now prints (--- committed, +++ live)"
    diff -u --label committed --label live "$base.expected.echo" "$tmp/work/$base/o/out.echo" | head -n 20
    echo "committed rc $(cat "$base.expected.rc"), live rc $(cat "$tmp/work/$base/o/rc")" ;;
  esac
  case "$v" in *DIFF*)
    differ=$((differ + 1))
    echo "=== $f: scadform differs from live openscad (--- openscad, +++ scadform)"
    diff -u --label openscad --label scadform "$tmp/work/$base/o/out.echo" \
      "$tmp/work/$base/s/out.echo" 2>/dev/null | head -n 12
    echo "openscad rc $(cat "$tmp/work/$base/o/rc"), scadform rc $(cat "$tmp/work/$base/s/rc" 2>/dev/null)" ;;
  esac
done
echo "live: $total corpus files; $stale stale expected files; $((total - differ)) scadform outputs match live openscad, $differ differ"
[ $stale -eq 0 ] && [ $differ -eq 0 ]
