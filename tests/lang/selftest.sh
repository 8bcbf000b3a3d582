#!/usr/bin/env bash
# Self-test of the corpus tooling in common.sh: lang_normalize and lang_args.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd -P)
. "$here/common.sh"
fail=0 pass=0
expect() { # expect NAME GOT WANT
  if [ "$2" == "$3" ]; then pass=$((pass + 1)); else
    fail=$((fail + 1))
    printf 'FAIL %s\n  got:  %q\n  want: %q\n' "$1" "$2" "$3"
  fi
}
# normalized NAME INPUT WANT: lang_normalize of `printf INPUT` is, byte for byte, `printf WANT`.
normalized() {
  expect "$1" "$(printf "$2" | lang_normalize /x | od -c)" "$(printf "$3" | od -c)"
}
normalized "trailing blank lines dropped" 'ECHO: 1\n\n  \n\t\n' 'ECHO: 1\n'
normalized "inner blank lines kept" 'a\n\nb\n\n' 'a\n\nb\n'
normalized "trailing spaces on a line kept" 'ECHO: 1   \n' 'ECHO: 1   \n'
normalized "missing final newline added" 'no newline at end' 'no newline at end\n'
normalized "empty stays empty" '' ''
normalized "only blank lines become empty" '\n\n' ''
got=$(printf 'in file /abs/dir/lib/a.scad, /abs/dir/b /abs/dirx\n' | lang_normalize /abs/dir)
expect "absolute paths removed" "$got" "in file lib/a.scad, b /abs/dirx"
got=$(printf 'a\0b\n' | lang_normalize /x | wc -c)
expect "a line with a NUL survives" "$((got >= 3))" "1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '// args: -D x=3  -D s="a"\necho(x);\n' >"$tmp/a.scad"
lang_args "$tmp/a.scad"
expect "args split on whitespace" "${#LANG_ARGS[@]}:${LANG_ARGS[*]}" '4:-D x=3 -D s="a"'
printf '// args: -D *\n' >"$tmp/b.scad"
cd "$tmp" || exit 1
lang_args b.scad
expect "args are not globbed" "${LANG_ARGS[1]}" "*"
cd "$here" || exit 1
printf 'echo(1); // args: -D x=1\n' >"$tmp/c.scad"
lang_args "$tmp/c.scad"
expect "args only on the first line's start" "${#LANG_ARGS[@]}" "0"
: >"$tmp/d.scad"
lang_args "$tmp/d.scad"
expect "empty file has no args" "${#LANG_ARGS[@]}" "0"
echo "selftest: $pass passed, $fail failed"
[ $fail -eq 0 ]
