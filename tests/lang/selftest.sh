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
got=$(printf 'ECHO: 1\n\n  \n\t\n' | lang_normalize /x | od -c)
expect "trailing blank lines dropped" "$got" "$(printf 'ECHO: 1\n' | od -c)"
got=$(printf 'a\n\nb\n\n' | lang_normalize /x | od -c)
expect "inner blank lines kept" "$got" "$(printf 'a\n\nb\n' | od -c)"
got=$(printf 'ECHO: 1   \n' | lang_normalize /x | od -c)
expect "trailing spaces on a line kept" "$got" "$(printf 'ECHO: 1   \n' | od -c)"
got=$(printf 'in file /abs/dir/lib/a.scad, /abs/dir/b /abs/dirx\n' | lang_normalize /abs/dir)
expect "absolute paths removed" "$got" "in file lib/a.scad, b /abs/dirx"
got=$(printf 'no newline at end' | lang_normalize /x | od -c)
expect "missing final newline added" "$got" "$(printf 'no newline at end\n' | od -c)"
got=$(printf '' | lang_normalize /x | wc -c)
expect "empty stays empty" "$got" "0"
got=$(printf '\n\n' | lang_normalize /x | wc -c)
expect "only blank lines become empty" "$got" "0"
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
