#!/usr/bin/env bash
# The OpenSCAD-compatible command line: exit codes and .echo files against openscad (when it is
# on PATH), and what scadform guarantees itself (no partial or temporary files, `-o -`,
# several outputs, nothing on stderr for .echo export, bad options rejected with 2).
#   eval_cli_test.sh SCADFORM
set -u
scadform=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
fail=0
check() {  # check DESCRIPTION CONDITION...
  local what=$1
  shift
  if "$@"; then echo "ok   $what"; else echo "FAIL $what"; fail=1; fi
}

printf 'x = 1;\necho(x, y = 2);\nassert(x < 0, "neg");\necho("never");\n' >assert.scad
printf 'x = ;\n' >syntax.scad
printf 'function f(n) = f(n + 1) + 1;\necho(f(0));\n' >recursion.scad
printf 'echo("ok");\ncube(1);\n' >plain.scad

# Exit code and .echo content as openscad's, for each case.
if command -v openscad >/dev/null; then
  for f in assert syntax recursion plain missing; do
    openscad -o "$f.want.echo" "$f.scad" >/dev/null 2>&1
    want=$?
    "$scadform" "$f.scad" -o "$f.got.echo" >/dev/null 2>"$f.stderr"
    got=$?
    check "$f: exit code $got, openscad $want" [ "$got" = "$want" ]
    check "$f: .echo equals openscad's" cmp -s "$f.want.echo" "$f.got.echo"
    check "$f: nothing on stderr with .echo export" [ ! -s "$f.stderr" ]
  done
else
  echo "openscad not on PATH: skipping the comparisons"
fi

"$scadform" plain.scad -o - >stdout.txt 2>/dev/null
check "-o - writes the echo text to stdout" grep -qx 'ECHO: "ok"' stdout.txt

"$scadform" plain.scad -o one.echo -o two.echo
check "two -o outputs are both written" cmp -s one.echo two.echo
check "and hold the echo" grep -qx 'ECHO: "ok"' one.echo

"$scadform" plain.scad -o plain.csg 2>csg.stderr
check ".csg export writes the node dump" grep -q '^cube(size = \[1, 1, 1\], center = false);' plain.csg
check ".csg export prints ECHO on stderr" grep -qx 'ECHO: "ok"' csg.stderr

"$scadform" --no-such-option plain.scad -o bad.echo >/dev/null 2>&1
check "unknown option exits 2" [ $? = 2 ]
check "and writes no output" [ ! -e bad.echo ]

"$scadform" plain.scad >/dev/null 2>&1
check "missing -o exits 2" [ $? = 2 ]

mkdir ro && chmod 555 ro
if [ ! -w ro ]; then
  "$scadform" plain.scad -o ro/x.echo >/dev/null 2>&1
  check "unwritable output exits non-zero" [ $? != 0 ]
fi
"$scadform" plain.scad -o nodir/x.echo >/dev/null 2>&1
check "output into a missing folder exits non-zero" [ $? != 0 ]
check "no temporary files are left behind" [ -z "$(find . -name '*.tmp*')" ]

exit $fail
