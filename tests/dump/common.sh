# Shared helpers of the tests/dump scripts (sourced, not run). Reuses lang_args and
# lang_normalize from tests/lang/common.sh (same "// args:" first line, same stderr
# normalization).
#
# dump_run PROGRAM KIND FILE OUTDIR [CORPUS]
#   Runs PROGRAM (KIND openscad: `PROGRAM -o OUT FILE ARGS`; KIND scadform:
#   `PROGRAM FILE -o OUT ARGS`) on the corpus entry FILE of the folder CORPUS (default: this
#   folder) inside a fresh copy OUTDIR/src of that entry with the corpus's data/ and lib/
#   folders, whose data files get the fixed modification time DUMP_MTIME: import() and
#   surface() dump the file's mtime as `timestamp`, which a checkout does not preserve.
#   Leaves OUTDIR/out.csg (the .csg exactly as written, not normalized; empty when the program
#   wrote none), OUTDIR/out.stderr (stderr after lang_normalize, which removes the absolute
#   path of the copy's folder, so a message that names a file absolutely reads the same on
#   every run) and OUTDIR/rc (the exit code; 124 on timeout).

dump_here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)
. "$dump_here/../lang/common.sh"

DUMP_MTIME=1600000000

# dump_program PATH: PATH made absolute when it names a file by a relative path (the programs
# run inside the copy's folder); a bare command name is left to PATH.
dump_program() {
  case "$1" in
    /*) printf '%s\n' "$1" ;;
    */*) printf '%s/%s\n' "$(cd "$(dirname "$1")" && pwd -P)" "$(basename "$1")" ;;
    *) printf '%s\n' "$1" ;;
  esac
}

dump_run() {
  local prog=$1 kind=$2 file=${3##*/} out=$4 corpus=${5:-$dump_here} rc=0 d
  d="$out/src"
  rm -rf "$d" "$out/raw.csg"
  mkdir -p "$d"
  cp "$corpus/$file" "$d/"
  for sub in data lib; do
    [ -d "$corpus/$sub" ] && cp -R "$corpus/$sub" "$d/"
  done
  [ -d "$d/data" ] && find "$d/data" -type f -exec touch -d "@$DUMP_MTIME" {} +
  lang_args "$d/$file"
  if [ "$kind" = openscad ]; then
    (cd "$d" && exec timeout "${DUMP_TIMEOUT:-60}" "$prog" -o "$out/raw.csg" "$file" \
      "${LANG_ARGS[@]}" >"$out/stdout" 2>"$out/raw.stderr" </dev/null) || rc=$?
  else
    (cd "$d" && exec timeout "${DUMP_TIMEOUT:-60}" "$prog" "$file" -o "$out/raw.csg" \
      "${LANG_ARGS[@]}" >"$out/stdout" 2>"$out/raw.stderr" </dev/null) || rc=$?
  fi
  if [ -f "$out/raw.csg" ]; then mv "$out/raw.csg" "$out/out.csg"; else : >"$out/out.csg"; fi
  lang_normalize "$(cd "$d" && pwd -P)" <"$out/raw.stderr" >"$out/out.stderr"
  echo "$rc" >"$out/rc"
}

# dump_compare EXPECTED_PREFIX OUTDIR LABEL: compares OUTDIR's out.csg, out.stderr and rc with
# EXPECTED_PREFIX.expected.{csg,stderr,rc}; prints a diff per mismatch; returns 1 on any.
dump_compare() {
  local want=$1 out=$2 label=$3 status=0
  if ! cmp -s "$want.expected.csg" "$out/out.csg"; then
    echo "=== $label: .csg differs (--- openscad, +++ $label)"
    diff -u --label openscad --label "$label" "$want.expected.csg" "$out/out.csg" | head -n 40
    cmp "$want.expected.csg" "$out/out.csg" 2>&1 | head -n 1
    status=1
  fi
  if ! cmp -s "$want.expected.stderr" "$out/out.stderr"; then
    echo "=== $label: stderr differs (--- openscad, +++ $label)"
    diff -u --label openscad --label "$label" "$want.expected.stderr" "$out/out.stderr" |
      head -n 30
    status=1
  fi
  if [ "$(cat "$want.expected.rc")" != "$(cat "$out/rc")" ]; then
    echo "=== $label: exit code $(cat "$out/rc"), openscad exits $(cat "$want.expected.rc")"
    status=1
  fi
  return $status
}
