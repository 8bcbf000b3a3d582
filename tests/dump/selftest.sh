#!/usr/bin/env bash
# Self-test of the comparison in run_golden.sh/common.sh: in a temporary corpus with one entry,
# a fake program that writes exactly the expected .csg, stderr and exit code passes, and every
# single change (one byte of the .csg, a missing final newline, no .csg at all, one byte of
# stderr, the exit code) fails. Also checks that data files get the fixed mtime.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd -P)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
corpus="$tmp/corpus"
mkdir -p "$corpus/data"
printf 'cube();\n' >"$corpus/x.scad"
printf '1 2\n' >"$corpus/data/h.dat"
printf 'cube(size = [1, 1, 1], center = false);\n\n' >"$corpus/x.expected.csg"
printf 'WARNING: w in file x.scad, line 1\n' >"$corpus/x.expected.stderr"
echo 0 >"$corpus/x.expected.rc"

# fake MODE: a stand-in for scadform (`fake FILE -o OUT`) that writes the expected output,
# changed as MODE says; it also records the mtime of data/h.dat it sees.
fake="$tmp/fake.sh"
cat >"$fake" <<'FAKE'
#!/usr/bin/env bash
mode=$(cat "$FAKE_MODE_FILE")
out=$3
stat -c %Y data/h.dat >"$FAKE_MTIME_FILE"
case "$mode" in
  same) printf 'cube(size = [1, 1, 1], center = false);\n\n' >"$out" ;;
  byte) printf 'cube(size = [1, 1, 2], center = false);\n\n' >"$out" ;;
  nonl) printf 'cube(size = [1, 1, 1], center = false);\n' >"$out" ;;
  none) ;;
  *) printf 'cube(size = [1, 1, 1], center = false);\n\n' >"$out" ;;
esac
case "$mode" in
  stderr) echo "WARNING: W in file x.scad, line 1" >&2 ;;
  abspath) echo "WARNING: w in file $PWD/x.scad, line 1" >&2 ;;
  *) echo "WARNING: w in file x.scad, line 1" >&2 ;;
esac
[ "$mode" = rc ] && exit 1
exit 0
FAKE
chmod +x "$fake"
export FAKE_MODE_FILE="$tmp/mode" FAKE_MTIME_FILE="$tmp/mtime"
pass=0 fail=0
check() { # check MODE WANT_STATUS
  echo "$1" >"$tmp/mode"
  "$here/run_golden.sh" "$fake" x.scad "$corpus" >"$tmp/log" 2>&1
  local got=$?
  if [ $got -eq "$2" ]; then pass=$((pass + 1)); else
    fail=$((fail + 1))
    echo "FAIL mode $1: run_golden.sh exited $got, want $2"
    cat "$tmp/log"
  fi
}
check same 0
check abspath 0
check byte 1
check nonl 1
check none 1
check stderr 1
check rc 1
. "$here/common.sh"
if [ "$(cat "$tmp/mtime")" = "$DUMP_MTIME" ]; then pass=$((pass + 1)); else
  fail=$((fail + 1))
  echo "FAIL data files have mtime $(cat "$tmp/mtime"), want $DUMP_MTIME"
fi
echo "selftest: $pass passed, $fail failed"
[ $fail -eq 0 ]
