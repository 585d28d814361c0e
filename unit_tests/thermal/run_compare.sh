#!/bin/sh
# usage: run_compare.sh <input in this directory> <run dir it names> <variant> <launcher and hotm...>: runs two
# versions of the input (its "Thermal Solver" list must be empty), then checks that their time histories agree
# (compare_histories.py) and that the second conserves energy. The copies are run from a scratch directory, so the
# input must not name files relative to itself. Variants:
#   Assembled  both with "Integration Correction" "None" (the discretization the assembled Jacobian has), the
#              matrix-free operator (Jacobi, GMRES with the k'(T) term) against "Operator" "Assembled" (Ifpack2
#              symmetric Gauss-Seidel, CG): the same residual, so the same temperatures to the Newton tolerance;
#   NodeSets   node_sets.xml's loads selected by a box and projected areas, and by the node sets of the same
#              faces.
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
INPUT=$1; RUN=$2; VARIANT=$3
shift 3
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
case "$VARIANT" in
  Assembled)
    A='<ParameterList name="Thermal Solver"><Parameter name="Integration Correction" type="string" value="None"/></ParameterList>'
    B='<ParameterList name="Thermal Solver"><Parameter name="Integration Correction" type="string" value="None"/><ParameterList name="Linear Solver"><Parameter name="Operator" type="string" value="Assembled"/></ParameterList></ParameterList>' ;;
  NodeSets)
    A='<ParameterList name="Thermal Solver"/>'
    B=$A
    cat > extra.sed <<'SED'
s#<Parameter name="Box Upper" type="Array(double)" value="{1, 1, 1e-9}"/>#<Parameter name="Node Set" type="string" value="Bottom"/>#
s#<Parameter name="Normal Direction" type="Array(double)" value="{0, 0, 1}"/><Parameter name="Projected Area" type="bool" value="true"/>#<Parameter name="Node Set" type="string" value="physical_31"/>#
s#<Parameter name="Normal Direction" type="Array(double)" value="{0, 0, 2}"/><Parameter name="Projected Area" type="bool" value="true"/>#<Parameter name="Node Set" type="string" value="Lid"/>#
SED
    ;;
  *) echo "run_compare.sh: unknown variant '$VARIANT' (Assembled or NodeSets)"; exit 2 ;;
esac
MESH_DIR=$(cd "$HERE/../data/mesh" && pwd)
sed -e "s#<ParameterList name=\"Thermal Solver\"/>#$A#" -e "s#@MESH_DIR@#$MESH_DIR#" "$HERE/$INPUT" > a.xml
sed -e "s#<ParameterList name=\"Thermal Solver\"/>#$B#" -e "s#value=\"$RUN\"#value=\"${RUN}_b\"#" -e "s#@MESH_DIR@#$MESH_DIR#" "$HERE/$INPUT" > b.xml
if [ -f extra.sed ]; then
  sed -i -f extra.sed b.xml
  ! grep -q 'name="Box \|Projected' b.xml || { echo "run_compare.sh: a box or projected area is left in the node-set variant"; exit 1; }
fi
grep -q "${RUN}_b" b.xml && ! cmp -s a.xml b.xml && grep -qF "$A" a.xml ||
  { echo "run_compare.sh: could not make the variants of $INPUT (empty Thermal Solver list, run directory $RUN)"; exit 1; }
"$@" --quiet a.xml
"$@" --quiet b.xml
python3 "$HERE/check_energy.py" "${RUN}_b" 1e-6
python3 "$HERE/compare_histories.py" "$RUN" "${RUN}_b" 1e-6
