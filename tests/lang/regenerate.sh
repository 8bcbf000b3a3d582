#!/usr/bin/env bash
# Regenerates X.expected.echo and X.expected.rc for every corpus file X.scad in this folder
# (or only for the files named on the command line) by running openscad 2021.01:
#
#   cd tests/lang && OPENSCADPATH=$PWD/libpath openscad -o TMP/X.echo X.scad ARGS...
#
# ARGS come from the file's first line "// args: ..." (see common.sh), the output is normalized
# by lang_normalize (absolute paths removed, trailing whitespace-only lines dropped), and the
# exit code is written to X.expected.rc. Never edit an expected file by hand: rerun this.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd -P)
cd "$here"
. ./common.sh
corpus_regenerate lang_run "echo rc" "$@"
