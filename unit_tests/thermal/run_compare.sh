#!/bin/sh
# usage: run_compare.sh <input a> <run dir a> <input b> <run dir b> <launcher and hotm...>: runs both inputs (in this
# directory) and checks that their time histories agree (compare_histories.py) and that b conserves energy.
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
A=$1; RA=$2; B=$3; RB=$4
shift 4
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
"$@" --quiet "$HERE/$A"
"$@" --quiet "$HERE/$B"
python3 "$HERE/check_energy.py" "$RB" 1e-6
python3 "$HERE/compare_histories.py" "$RA" "$RB" 1e-6
