#!/bin/sh
# Runs scadform on a malformed-input model and checks the expectations written in it:
#   // expect-exit: N          the exit code
#   // expect-stderr: TEXT     a line of stderr containing TEXT (repeatable)
# and that no output file is left behind when the exit code is non-zero.
# usage: run_malformed.sh SCADFORM MODEL.scad WORKDIR
set -u
scadform=$1 model=$2 work=$3
name=$(basename "$model" .scad)
mkdir -p "$work"
out="$work/$name.stl"
rm -f "$out"
timeout 60 "$scadform" "$model" -o "$out" 2>"$work/$name.err"
rc=$?
cat "$work/$name.err"
want=$(sed -n 's|^// expect-exit: *\([0-9]*\).*|\1|p' "$model")
[ "$rc" = "$want" ] || { echo "exit code $rc, expected $want"; exit 1; }
grep '^// expect-stderr: ' "$model" | sed 's|^// expect-stderr: ||' | while IFS= read -r text; do
  grep -qF -- "$text" "$work/$name.err" || { echo "missing on stderr: $text"; exit 1; }
done || exit 1
if [ "$rc" != 0 ] && [ -e "$out" ]; then echo "output file left behind"; exit 1; fi
ls "$work" | grep -q "$name.stl.tmp" && { echo "temporary file left behind"; exit 1; }
echo "ok"
