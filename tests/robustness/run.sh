#!/usr/bin/env bash
# Robustness: scadform must exit cleanly on any input: exit code 0, 1 or 2, never a signal
# (exit code > 128, a core) and never a hang (timeout per input, LANG_TIMEOUT seconds, default 60).
#
#   run.sh KIND SCADFORM CORPUS_DIR
#
# KIND picks the inputs, all generated at test time into a temporary folder:
#   corpus     every corpus file of tests/lang as it is
#   truncated  every corpus file cut at 3 points (a third, two thirds of its bytes, and all but
#              its last byte), in a copy of the corpus layout so include/use still resolve
#   malformed  unbalanced brackets, invalid UTF-8, NUL bytes, an empty file, a directory given as
#              the file, a missing file, odd command lines
#   deep       10,000-deep nesting of parens, brackets, blocks, calls and operators; deep and
#              endless recursion; huge ranges
set -uo pipefail
[ $# -eq 3 ] || { echo "usage: run.sh corpus|truncated|malformed|deep SCADFORM CORPUS_DIR" >&2; exit 2; }
kind=$1 corpus=$(cd "$3" && pwd -P)
case "$2" in /*) scadform=$2 ;; *) scadform=$(pwd -P)/$2 ;; esac
[ -x "$scadform" ] || { echo "scadform not built: $scadform" >&2; exit 1; }
limit=${LANG_TIMEOUT:-60}
ulimit -c 0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0

# check NAME ARGS...: runs scadform ARGS... inside $tmp/in and judges its exit code.
check() {
  local name=$1 rc=0 t0 t1
  shift
  t0=$EPOCHREALTIME
  { timeout -k 5 "$limit" "$scadform" "$@" >"$tmp/stdout" 2>"$tmp/stderr" </dev/null; } 2>/dev/null || rc=$?
  t1=$EPOCHREALTIME
  if [ "$rc" -le 2 ]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    local why="exit code $rc"
    [ "$rc" = 124 ] || [ "$rc" = 137 ] && why="timeout after ${limit}s (exit $rc)"
    [ "$rc" -gt 128 ] && [ "$rc" != 137 ] && why="killed by signal $((rc - 128))"
    printf 'FAIL %s: %s (%.1fs)\n' "$name" "$why" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')"
    head -n 5 "$tmp/stderr" | sed 's/^/    /'
  fi
}

# run_file FILE: scadform FILE -o out.echo, FILE relative to $tmp/in.
run_file() { check "$1" "$1" -o "$tmp/out/out.echo"; }

mkdir -p "$tmp/in" "$tmp/out"
cd "$tmp/in" || exit 2
# rep N TEXT: TEXT repeated N times.
rep() { local i out=""; for ((i = 0; i < $1; i++)); do out+=$2; done; printf '%s' "$out"; }

case "$kind" in
corpus)
  cp -R "$corpus/." "$tmp/in/"
  for f in "$tmp/in"/*.scad; do
    f=${f##*/}
    # the corpus's own args, as the golden runner passes them
    first=$(head -n 1 "$tmp/in/$f")
    args=()
    case "$first" in "// args:"*) read -r -a args <<<"${first#// args:}" ;; esac
    check "$f" "$f" -o "$tmp/out/out.echo" "${args[@]}"
  done
  ;;
truncated)
  mkdir -p "$tmp/in/t"
  ln -s "$corpus/lib" "$tmp/in/t/lib"
  for src in "$corpus"/*.scad; do
    b=${src##*/}
    b=${b%.scad}
    size=$(stat -c %s "$src")
    [ "$size" -gt 1 ] || continue
    for cut in $((size / 3)) $((size * 2 / 3)) $((size - 1)); do
      head -c "$cut" "$src" >"$tmp/in/t/$b.cut$cut.scad"
      run_file "t/$b.cut$cut.scad"
      rm -f "$tmp/in/t/$b.cut$cut.scad"
    done
  done
  ;;
malformed)
  # add NAME TEXT: the input m-NAME.scad, TEXT with printf %b escapes
  add() { printf "%b" "$2" >"m-$1.scad"; }
  add empty ''
  add newline '\n'
  add only_semicolons ';;;;'
  add unbalanced_open_paren 'echo(((1);\n'
  add unbalanced_close_paren 'echo(1)));\n'
  add unbalanced_open_bracket 'x = [[[1, 2];\necho(x);\n'
  add unbalanced_close_bracket 'x = [1]]];\n'
  add unbalanced_open_brace 'module m() { { {\necho(1);\n'
  add unbalanced_close_brace '}}} echo(1);\n'
  add mismatched 'echo([1, 2)];\nx = (1 + [2);\n'
  add lone_quote 'echo(");\n'
  add lone_backslash_string 'echo("\\");\n'
  add unterminated_comment '/* never closed\necho(1);\n'
  add comment_end_only '*/ echo(1);\n'
  add bad_chars 'echo(1 @ 2 ` 3 ~ 4);\n'
  add keywords_only 'module function if else for let assert echo each true false undef\n'
  add operators_only '+ - * / % ^ ! < > == != <= >= && || ? :\n'
  add half_range 'echo([0:]);echo([:1]);echo([::]);\n'
  add stray_dot 'echo(.);echo(1..2);echo(.x);\n'
  add include_nothing 'include <>\nuse <>\n'
  add include_self 'include <m-include_self.scad>\necho(1);\n'
  add use_dir 'use <.>\ninclude <..>\necho(1);\n'
  add include_unclosed 'include <lib/x.scad\necho(1);\n'
  add invalid_utf8_code 'x = 1;\n\xff\xfe\xfd echo(x);\n'
  add invalid_utf8_string 'echo("\xc3\x28 \xa0\xa1 \xe2\x28\xa1 \xf0\x28\x8c\xbc");\necho(len("\xff"), ord("\xc0\xaf"));\n'
  add invalid_utf8_comment '// \xff\xfe\n/* \xc0\xaf */ echo("after");\n'
  add overlong_utf8 'echo("\xc0\x80", "\xe0\x80\xaf", "\xf8\x88\x80\x80\x80");\n'
  add surrogate_utf8 'echo("\xed\xa0\x80", ord("\xed\xb2\x80"));\n'
  add bom '\xef\xbb\xbfecho("after a BOM");\n'
  add nul_start '\x00echo(1);\n'
  add nul_middle 'echo(1);\x00echo(2);\n'
  add nul_in_string 'echo("a\x00b");\n'
  add nul_in_ident 'ab\x00cd = 1;\n'
  add escape_nul 'echo("\\x00", "\\u0000", "\\U000000", chr(0), str(chr(0)));\n'
  add control_chars 'echo(1);\x01\x02\x03\x1b[31m\x7f\n'
  add cr_only 'echo(1);\recho(2);\r'
  add huge_number 'echo(1e999999999999, 0.000000000000000000000000000000000000000000000000001e-99999);\n'
  add long_ident "$(rep 5000 abcdefghij) = 1;\necho($(rep 5000 abcdefghij));\n"
  add long_string "echo(\"$(rep 20000 xxxxxxxxxx)\");\n"
  add many_args "echo($(rep 20000 '1,') 1);\n"
  add many_statements "$(rep 20000 'x = 1; ')echo(x);\n"
  add bad_escapes 'echo("\\x", "\\xZZ", "\\u", "\\uZZZZ", "\\U", "\\UFFFFFFFF", "\\U110000", "\\u{41}");\n'
  add chr_edges 'echo(chr(-1), chr(1e100), chr(0/0), chr(1/0), chr(55296), chr([1e10]));\n'
  add wrong_types 'echo(len(1/0), concat(0/0), search(1/0, 0/0), lookup(0/0, [[0/0, 0/0]]), norm([0/0]), cross([0/0,0,0], [1/0,0,0]));\n'
  add str_huge_index 'echo("abc"[1e300], [1,2][-1e300], "abc"[0/0], [1][1/0]);\n'
  add rands_huge 'echo(len(rands(0, 1, 1e12)), rands(0, 1, -1e12), rands(0, 1, 0/0), rands(0/0, 1/0, 2));\n'
  add module_no_body 'module m()\n'
  add function_no_expr 'function f() =\n'
  add else_alone 'else echo(1);\n'
  add modifiers_alone '! # % *\n'
  add children_top 'children(); children(0); echo($children);\n'
  add parent_module_top 'echo(parent_module(0), parent_module(1e9), parent_module(-1e9), parent_module("x"));\n'
  add assign_special 'undef = 1;\n'
  add range_parts 'echo([1:2:3:4]);\n'
  add dollar_only 'echo($);\n$ = 1;\n'
  for f in m*.scad; do run_file "$f"; done
  mkdir -p "dir.scad" "name with spaces"
  printf 'echo("spaces");\n' >"name with spaces/a b.scad"
  run_file "dir.scad"
  run_file "no_such_file.scad"
  run_file "name with spaces/a b.scad"
  run_file "."
  printf 'echo(1);\n' >ok.scad
  check "cli: no arguments"
  check "cli: -o without value" ok.scad -o
  check "cli: no -o" ok.scad
  check "cli: unknown option" ok.scad --no-such-option -o "$tmp/out/x.echo"
  check "cli: -D without value" ok.scad -o "$tmp/out/x.echo" -D
  check "cli: -D without =" ok.scad -o "$tmp/out/x.echo" -D novalue
  check "cli: -D bad expression" ok.scad -o "$tmp/out/x.echo" -D 'x=(('
  check "cli: -D invalid utf8" ok.scad -o "$tmp/out/x.echo" -D "$(printf 'x="\xff"')"
  check "cli: output in missing folder" ok.scad -o "$tmp/out/missing/dir/x.echo"
  check "cli: output is a folder" ok.scad -o "$tmp/out"
  check "cli: unknown extension" ok.scad -o "$tmp/out/x.unknownext"
  check "cli: two input files" ok.scad ok.scad -o "$tmp/out/x.echo"
  check "cli: empty file name" "" -o "$tmp/out/x.echo"
  ;;
deep)
  N=10000
  # add NAME TEXT: the input d-NAME.scad, TEXT as it is and a newline
  add() { printf "%s\n" "$2" >"d-$1.scad"; }
  add parens "echo($(rep $N '(')1$(rep $N ')'));"
  add brackets "echo($(rep $N '[')1$(rep $N ']'));"
  add blocks "$(rep $N '{')echo(1);$(rep $N '}')"
  add calls "function f(x) = x; echo($(rep $N 'f(')1$(rep $N ')'));"
  add unknown_calls "echo($(rep $N 'g(')1$(rep $N ')'));"
  add unary_minus "echo($(rep $N '-')1);"
  add not_chain "echo($(rep $N '!')true);"
  add plus_chain "echo(1$(rep $N ' + 1'));"
  add power_chain "echo(1$(rep $N ' ^ 1'));"
  add ternary_chain "echo($(rep $N 'true ? ')1$(rep $N ' : 0'));"
  add ternary_else_chain "echo($(rep $N 'false ? 0 : ')1);"
  add index_chain "v = [1]; echo(v$(rep $N '[0]'));"
  add member_chain "v = [1]; echo(v$(rep $N '.x'));"
  add let_chain "echo($(rep $N 'let (a = 1) ')a);"
  add echo_expr_chain "x = $(rep 2000 'echo(1) ')1;"
  add assert_chain "echo($(rep $N 'assert(true) ')1);"
  add lc_for_chain "echo([$(rep $N 'for (i = [0]) ')i]);"
  add lc_if_chain "echo([$(rep $N 'if (true) ')1]);"
  add lc_each_chain "echo([$(rep $N 'each ')[1]]);"
  add if_stmt_chain "$(rep $N 'if (true) ')echo(1);"
  add for_stmt_chain "$(rep $N 'for (i = [0]) ')echo(i);"
  add module_chain "$(rep $N 'translate([0, 0, 0]) ')echo(1);"
  add user_module_chain "module m() children(); $(rep $N 'm() ')echo(1);"
  add modifier_chain "$(rep $N '#')echo(1);"
  add fnlit_chain "f = $(rep $N 'function(x) ')1; echo(f);"
  add fnlit_call_chain "echo((function(x) x)$(rep $N '(1)'));"
  add comment_chain "$(rep $N '/* c */ ')echo(1);"
  add nested_vector_value "function nest(n) = n == 0 ? [] : [nest(n - 1)]; v = nest(5000); echo(len(v)); echo(v == v);"
  add deep_str "function nest(n) = n == 0 ? [] : [nest(n - 1)]; echo(len(str(nest(3000))));"
  add recursion_function "function f(n) = f(n + 1) + 1; echo(f(0));"
  add recursion_function_deep "function f(n) = n == 0 ? 0 : 1 + f(n - 1); echo(f(1000000));"
  add recursion_tail "function f(n) = n == 0 ? 0 : f(n - 1); echo(f(1000000)); function g(n) = g(n + 1); echo(g(0));"
  add recursion_module "module m(n) m(n + 1); m(0);"
  add recursion_module_children "module m() m() children(); m() echo(1);"
  add recursion_children "module m() children(); module r() m() r(); r();"
  add recursion_mutual "function a(n) = b(n) + 1; function b(n) = a(n) + 1; echo(a(0));"
  add recursion_literal "f = function(n) f(n + 1) + 1; echo(f(0));"
  add recursion_literal_self "f = function(g, n) g(g, n + 1) + 1; echo(f(f, 0));"
  add recursion_in_lc "function f(n) = [for (i = [0:1]) f(n + 1)]; echo(f(0));"
  add recursion_in_default "function f(n = f()) = n; echo(f());"
  add recursion_variable "x = x + 1; echo(x);"
  add recursion_dollar "function f() = let (\$d = \$d + 1) f(); echo(f());"
  add recursion_include "include <d-recursion_include.scad>"
  add recursion_use "use <d-recursion_use.scad>"
  add huge_range_echo "echo([0:1e300]); echo([-1e300:1e300]); echo([0:1e-300:1]);"
  add huge_range_for "for (i = [0:1e300]) echo(i); for (i = [0:1e-300:1]) echo(i);"
  add huge_range_lc "echo(len([for (i = [0:1e12]) i])); echo(len([for (i = [0:5e6]) i]));"
  add huge_range_intersection_for "intersection_for (i = [0:1e10]) echo(i);"
  add c_style_endless "x = [for (i = 0; true; i = i + 1) i]; echo(len(x));"
  add each_huge_range "echo(len([each [0:1e9]]));"
  add huge_vector "v = [for (i = [0:999999]) i]; echo(len(v), len(concat(v, v)), v * v);"
  add huge_string "function s(n) = n == 0 ? \"x\" : let (t = s(n - 1)) str(t, t); echo(len(s(20)));"
  add search_huge "v = [for (i = [0:99999]) i % 7]; echo(len(search(3, v, 0)));"
  add children_huge "module m() children([0:1e9]); m() echo(1);"
  add long_line "echo($(rep 100000 '1+')1);"
  for f in d*.scad; do run_file "$f"; done
  ;;
*)
  echo "unknown kind $kind" >&2
  exit 2
  ;;
esac
echo "robustness $kind: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
