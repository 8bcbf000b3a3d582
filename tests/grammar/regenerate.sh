#!/bin/sh
# Regenerates every expected file under tests/grammar/data with openscad 2021.01.
# Usage: tests/grammar/regenerate.sh   (from anywhere; needs `openscad` on PATH)
set -e
cd "$(dirname "$0")/data"
openscad -o expressions.expected.echo expressions.scad >/dev/null 2>&1
openscad -o strings.expected.echo strings.scad >/dev/null 2>&1
openscad -o locations.expected.echo locations.scad >/dev/null 2>&1
cd errors
for f in *.scad; do
  n=${f%.scad}
  set --
  if [ -f "$n.defines" ]; then
    while IFS= read -r d; do set -- "$@" -D "$d"; done < "$n.defines"
  fi
  # A parse error exits 1; the .echo file still holds the messages.
  openscad -o "$n.expected.echo" "$@" "$f" >/dev/null 2>&1 || true
done
