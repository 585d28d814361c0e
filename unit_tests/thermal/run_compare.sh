#!/bin/sh
# usage: run_compare.sh <input in this directory> <run dir it names> <"Matrix-Free Gradients" value> <launcher and
# hotm...>: runs the input as it is and a copy with that "Matrix-Free Gradients" (its "Thermal Solver" list must be
# empty), then checks that the two time histories agree (compare_histories.py) and that the copy conserves energy.
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
INPUT=$1; RUN=$2; GRADIENTS=$3
shift 3
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
sed -e "s#<ParameterList name=\"Thermal Solver\"/>#<ParameterList name=\"Thermal Solver\"><ParameterList name=\"Linear Solver\"><Parameter name=\"Matrix-Free Gradients\" type=\"string\" value=\"$GRADIENTS\"/></ParameterList></ParameterList>#" \
    -e "s#value=\"$RUN\"#value=\"${RUN}_b\"#" "$HERE/$INPUT" > variant.xml
grep -q "Matrix-Free Gradients" variant.xml && grep -q "${RUN}_b" variant.xml ||
  { echo "run_compare.sh: could not make the variant of $INPUT (empty Thermal Solver list, run directory $RUN)"; exit 1; }
"$@" --quiet "$HERE/$INPUT"
"$@" --quiet variant.xml
python3 "$HERE/check_energy.py" "${RUN}_b" 1e-6
python3 "$HERE/compare_histories.py" "$RUN" "${RUN}_b" 1e-6
