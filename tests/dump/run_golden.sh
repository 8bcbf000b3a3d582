#!/usr/bin/env bash
# Golden test of one corpus entry: runs scadform on it (dump_run in common.sh) and compares the
# .csg byte for byte with X.expected.csg, the normalized stderr with X.expected.stderr and the
# exit code with X.expected.rc. Prints a diff on mismatch.
#   run_golden.sh SCADFORM X.scad [CORPUS_DIR]   (CORPUS_DIR: default this folder)
set -uo pipefail
[ $# -ge 2 ] || { echo "usage: run_golden.sh SCADFORM FILE.scad [CORPUS_DIR]" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd -P)
. "$here/common.sh"
scadform=$(dump_program "$1")
corpus=$(cd "${3:-$here}" && pwd -P)
f=${2##*/}
base=${f%.scad}
for e in csg stderr rc; do
  [ -f "$corpus/$base.expected.$e" ] ||
    { echo "no $base.expected.$e (run regenerate.sh)" >&2; exit 1; }
done
[ -x "$scadform" ] || { echo "scadform not built: $scadform" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
dump_run "$scadform" scadform "$f" "$tmp" "$corpus"
dump_compare "$corpus/$base" "$tmp" scadform
