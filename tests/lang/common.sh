# Shared helpers of the tests/lang scripts (sourced, not run).
#
# lang_args FILE      sets the array LANG_ARGS from FILE's first line when it reads
#                     "// args: WORD WORD ..." (split on whitespace, no quoting: a -D value
#                     cannot contain spaces); empty otherwise.
# lang_normalize DIR  filter stdin -> stdout as OpenSCAD's own test driver does before comparing:
#                     every occurrence of the absolute path "DIR/" is removed (so a message that
#                     names a file absolutely reads the same on every machine), then the trailing
#                     lines that hold only whitespace are dropped. Every other byte is kept.
# Also sources tests/lib/corpus.sh (corpus_regenerate, corpus_live).

. "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)/../lib/corpus.sh"

lang_args() {
  LANG_ARGS=()
  local first=""
  IFS= read -r first <"$1" || true
  case "$first" in
    "// args:"*) read -r -a LANG_ARGS <<<"${first#// args:}" ;;
  esac
}

lang_normalize() {
  LC_ALL=C awk -v dir="$1/" '
    {
      line = $0
      if (dir != "/") {
        out = ""
        while ((p = index(line, dir)) > 0) {
          out = out substr(line, 1, p - 1)
          line = substr(line, p + length(dir))
        }
        line = out line
      }
      lines[NR] = line
      if (line ~ /[^ \t\r\f\v]/) last = NR
    }
    END { for (i = 1; i <= last; i++) print lines[i] }'
}

# lang_run PROGRAM KIND FILE OUTDIR: run PROGRAM (openscad or scadform, KIND says which
# (OPENSCADPATH is set to this folder's libpath/ for both programs)
# argument order) on FILE (a name relative to the current directory, which must be tests/lang
# or a copy of it) with FILE's args; leaves OUTDIR/out.echo (normalized; empty when the program
# wrote none) and OUTDIR/rc (the exit code; 124 on timeout).
lang_run() {
  local prog=$1 kind=$2 file=$3 out=$4 rc=0
  # include/use search the including file's folder, then OPENSCADPATH: the corpus's own.
  export OPENSCADPATH="$(pwd -P)/libpath"
  lang_args "$file"
  rm -f "$out/raw.echo"
  if [ "$kind" = openscad ]; then
    timeout "${LANG_TIMEOUT:-60}" "$prog" -o "$out/raw.echo" "$file" "${LANG_ARGS[@]}" \
      >"$out/stdout" 2>"$out/stderr" </dev/null || rc=$?
  else
    timeout "${LANG_TIMEOUT:-60}" "$prog" "$file" -o "$out/raw.echo" "${LANG_ARGS[@]}" \
      >"$out/stdout" 2>"$out/stderr" </dev/null || rc=$?
  fi
  if [ -f "$out/raw.echo" ]; then
    lang_normalize "$(pwd -P)" <"$out/raw.echo" >"$out/out.echo"
  else
    : >"$out/out.echo"
  fi
  echo "$rc" >"$out/rc"
}
