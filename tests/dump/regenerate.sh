#!/usr/bin/env bash
# Regenerates X.expected.csg, X.expected.stderr and X.expected.rc for every corpus file X.scad
# in this folder (or only for the files named on the command line) by running openscad 2021.01
# in a copy of the entry with data/ and lib/ (dump_run in common.sh):
#
#   cd COPY && openscad -o OUT.csg X.scad ARGS...
#
# Never edit an expected file by hand: rerun this.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd -P)
cd "$here"
. ./common.sh
corpus_regenerate dump_run "csg stderr rc" "$@"
