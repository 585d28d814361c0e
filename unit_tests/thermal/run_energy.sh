#!/bin/sh
# usage: run_energy.sh <input.xml in this directory> <run directory it names> <launcher and hotm...>: runs the
# input and checks the energy balance of its time history.
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
INPUT=$1
RUN=$2
shift 2
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
"$@" --quiet "$HERE/$INPUT"
python3 "$HERE/check_energy.py" "$RUN" 1e-6
