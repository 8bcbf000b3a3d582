#!/usr/bin/env bash
# Golden test of one corpus file: runs scadform on it from inside tests/lang with the file's
# args (common.sh), normalizes the .echo it writes as regenerate.sh does, and compares it byte
# for byte with X.expected.echo, and the exit code with X.expected.rc. Prints a diff on mismatch.
#   run_golden.sh SCADFORM X.scad
set -uo pipefail
[ $# -eq 2 ] || { echo "usage: run_golden.sh SCADFORM FILE.scad" >&2; exit 2; }
scadform=$1
here=$(cd "$(dirname "$0")" && pwd -P)
cd "$here" || exit 2
. ./common.sh
f=${2##*/}
base=${f%.scad}
[ -f "$base.expected.echo" ] && [ -f "$base.expected.rc" ] ||
  { echo "no expected files for $f (run regenerate.sh)" >&2; exit 1; }
[ -x "$scadform" ] || { echo "scadform not built: $scadform" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
lang_run "$scadform" scadform "$f" "$tmp"
status=0
if ! cmp -s "$base.expected.echo" "$tmp/out.echo"; then
  echo "=== $f: .echo differs from openscad's (--- expected, +++ scadform)"
  diff -u --label expected --label scadform "$base.expected.echo" "$tmp/out.echo" | head -n 60
  status=1
fi
want=$(cat "$base.expected.rc")
got=$(cat "$tmp/rc")
if [ "$want" != "$got" ]; then
  echo "=== $f: exit code $got, openscad exits $want"
  status=1
fi
if [ $status -ne 0 ] && [ -s "$tmp/stderr" ]; then
  echo "--- scadform stderr (first lines):"
  head -n 15 "$tmp/stderr"
fi
exit $status
