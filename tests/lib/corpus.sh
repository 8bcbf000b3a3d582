# Helpers shared by the conformance corpus scripts of tests/lang and tests/dump (sourced through
# tests/lang/common.sh, not run). A corpus is a folder of X.scad entries with committed
# X.expected.* files; RUN below is the folder's runner (lang_run or dump_run):
#   RUN PROGRAM KIND FILE OUTDIR   leaves OUTDIR/out.EXT for each output and OUTDIR/rc.
#
# corpus_regenerate RUN "EXT..." [FILE...]
#   In the current folder, runs openscad (RUN openscad openscad) on each FILE (default: every
#   *.scad) and copies its OUTDIR/out.EXT to X.expected.EXT for each EXT (rc: OUTDIR/rc to
#   X.expected.rc). Exits 2 when openscad is not on PATH or a FILE is not a corpus entry.
#
# corpus_live ONE STALE DIFF JOBS SCADFORM HERE
#   The live test of the corpus in the current folder: runs the function ONE on every *.scad,
#   JOBS at a time, as `ONE FILE TMP SCADFORM HERE` in a fresh bash (ONE is exported; TMP is a
#   temporary folder holding TMP/verdict/); ONE writes its verdict, a line holding STALE (the
#   committed expected files are not what openscad prints now) and/or DIFF (scadform differs
#   from that live output), to TMP/verdict/X. Then, per entry in order, calls `STALE FILE TMP`
#   or `DIFF FILE TMP` to print the details of each finding (an entry without a verdict counts
#   as both), prints the totals and returns 1 when anything was stale or differed.

corpus_regenerate() {
  local run=$1 exts=$2 f base e n=0 files
  shift 2
  command -v openscad >/dev/null || { echo "regenerate.sh: openscad is not on PATH" >&2; exit 2; }
  corpus_tmp=$(mktemp -d)
  trap 'rm -rf "$corpus_tmp"' EXIT
  if [ $# -gt 0 ]; then files=("$@"); else files=(*.scad); fi
  for f in "${files[@]}"; do
    f=${f##*/}
    [ -f "$f" ] || { echo "regenerate.sh: no corpus file $f" >&2; exit 2; }
    "$run" openscad openscad "$f" "$corpus_tmp"
    base=${f%.scad}
    for e in $exts; do
      if [ "$e" = rc ]; then
        cp "$corpus_tmp/rc" "$base.expected.rc"
      else
        cp "$corpus_tmp/out.$e" "$base.expected.$e"
      fi
    done
    n=$((n + 1))
  done
  echo "regenerated $n expected files with $(openscad --version 2>&1)"
}

corpus_live() {
  local one=$1 report_stale=$2 report_diff=$3 jobs=$4 scadform=$5 here=$6 f base v
  local total=0 stale=0 differ=0
  corpus_tmp=$(mktemp -d)
  trap 'rm -rf "$corpus_tmp"' EXIT
  mkdir -p "$corpus_tmp/verdict"
  export -f "$one"
  printf '%s\0' *.scad |
    xargs -0 -P "$jobs" -I{} bash -c "$one"' "$1" "$2" "$3" "$4"' _ {} "$corpus_tmp" "$scadform" \
      "$here"
  for f in *.scad; do
    base=${f%.scad}
    total=$((total + 1))
    v=$(cat "$corpus_tmp/verdict/$base" 2>/dev/null || echo "STALE DIFF")
    case "$v" in *STALE*)
      stale=$((stale + 1))
      "$report_stale" "$f" "$corpus_tmp" ;;
    esac
    case "$v" in *DIFF*)
      differ=$((differ + 1))
      "$report_diff" "$f" "$corpus_tmp" ;;
    esac
  done
  echo "live: $total corpus files; $stale stale expected files; $((total - differ)) scadform outputs match live openscad, $differ differ"
  [ $stale -eq 0 ] && [ $differ -eq 0 ]
}
