#!/bin/sh
# The render command's geometry outputs: binary STL size rule, OFF/OBJ counts, -o - to stdout,
# --summary JSON (parsed by python3), and no file left behind on failure.
# usage: cli_formats.sh SCADFORM WORKDIR
set -eu
scadform=$1 work=$2
mkdir -p "$work"
printf 'cube([1, 2, 3]);\n' > "$work/box.scad"
fail() { echo "FAIL: $*"; exit 1; }
"$scadform" "$work/box.scad" -o "$work/box_bin.stl" --export-format binstl
size=$(wc -c < "$work/box_bin.stl")
[ "$size" = $((84 + 50 * 12)) ] || fail "binary STL size $size"
"$scadform" "$work/box.scad" -o "$work/box.off"
head -1 "$work/box.off" | grep -q '^OFF 8 12 0$' || fail "OFF header: $(head -1 "$work/box.off")"
"$scadform" "$work/box.scad" -o "$work/box.obj"
[ "$(grep -c '^v ' "$work/box.obj")" = 8 ] || fail "OBJ vertices"
[ "$(grep -c '^f ' "$work/box.obj")" = 12 ] || fail "OBJ faces"
"$scadform" "$work/box.scad" -o - --export-format asciistl > "$work/stdout.stl" 2>/dev/null
head -1 "$work/stdout.stl" | grep -q '^solid OpenSCAD_Model$' || fail "-o - did not write STL"
json=$("$scadform" "$work/box.scad" -o "$work/box.stl" --summary)
echo "$json"
if command -v python3 >/dev/null; then
  echo "$json" | python3 -c '
import json, sys
d = json.loads(sys.stdin.read())
assert d["vertices"] == 8 and d["facets"] == 12, d
assert abs(d["volume"] - 6) < 1e-12 and abs(d["area"] - 22) < 1e-12, d
assert d["bbox"]["max"] == [1, 2, 3], d
# Seconds per stage: exactly these four, each a number.
assert sorted(d["seconds"]) == ["evaluate", "export", "geometry", "parse"], d
for k in ("parse", "evaluate", "geometry", "export"):
    v = d["seconds"][k]
    assert isinstance(v, (int, float)) and not isinstance(v, bool) and v >= 0, d
' || fail "summary JSON"
fi
# import() paths resolve against the main file's folder, whatever the current directory
# and however the main file is named (relative path, options before it).
mkdir -p "$work/sub"
"$scadform" "$work/box.scad" -o "$work/sub/part.stl"
printf 'import("part.stl");\n' > "$work/sub/imp.scad"
(cd "$work" && "$scadform" -q -o "$work/imp.stl" sub/imp.scad) || fail "relative import from the main file's folder"
[ "$(grep -c 'facet normal' "$work/imp.stl")" = 12 ] || fail "relative import facets"
# A failing render leaves neither a partial nor a stale output, nor a temporary, behind.
printf 'cube(0);\n' > "$work/empty.scad"
echo "stale result of an earlier run" > "$work/empty.stl"
if "$scadform" "$work/empty.scad" -o "$work/empty.stl" 2>/dev/null; then fail "empty render exit 0"; fi
[ ! -e "$work/empty.stl" ] || fail "output left after failure"
ls "$work" | grep -q 'empty.stl.tmp' && fail "temporary left behind"
echo ok
