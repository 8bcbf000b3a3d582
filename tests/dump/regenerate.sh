#!/usr/bin/env bash
# Regenerates X.expected.csg, X.expected.stderr and X.expected.rc for every corpus file X.scad
# in this folder (or only for the files named on the command line) by running openscad 2021.01
# in a copy of the entry with data/ and lib/ (dump_run in common.sh):
#
#   cd COPY && openscad -o OUT.csg X.scad ARGS...
#
# Never edit an expected file by hand: rerun this.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd -P)
cd "$here"
. ./common.sh
command -v openscad >/dev/null || { echo "regenerate.sh: openscad is not on PATH" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if [ $# -gt 0 ]; then files=("$@"); else files=(*.scad); fi
n=0
for f in "${files[@]}"; do
  f=${f##*/}
  [ -f "$f" ] || { echo "regenerate.sh: no corpus file $f" >&2; exit 2; }
  dump_run openscad openscad "$f" "$tmp"
  base=${f%.scad}
  cp "$tmp/out.csg" "$base.expected.csg"
  cp "$tmp/out.stderr" "$base.expected.stderr"
  cp "$tmp/rc" "$base.expected.rc"
  n=$((n + 1))
done
echo "regenerated $n expected files with $(openscad --version 2>&1)"
