#!/bin/sh
# xml_inputs/examples/powder_bed_meshed.xml: --check, then its five thermal steps; the run log must show one body
# per particle plus the substrate, the mesher's report lines, and the heat balance the thermal summary prints.
# Usage: run_powder_bed_example.sh <hotm> <example.xml>
set -e
hotm="$1"; input="$2"
work=$(mktemp -d /tmp/hotm_powder_bed_example.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$hotm" --check "$input" > check.out
grep -q "is valid; nothing written" check.out
[ ! -e powder_bed_meshed ] || { echo "--check wrote a run directory"; exit 1; }
"$hotm" --run-directory "$work/run" "$input" > run.out
log="$work/run/run.log"
cat "$log" | grep -E "mesh:|geometry 'Powder'|thermal:"
grep -q "mesh: [0-9]* nodes, [0-9]* material points, 6 bodies, 2 regions" "$log" || { echo "not 6 bodies (5 particles + substrate)"; exit 1; }
grep -q "Powder Bed: 5 particles (1 clumps, 1 hollow)" "$log" || { echo "no Powder Bed report line"; exit 1; }
grep -q "radius ratio 3 r_in/R_circ: worst" "$log" || { echo "no quality line"; exit 1; }
grep -q "thermal: Backward Euler, 5 steps" "$log" || { echo "not 5 thermal steps"; exit 1; }
echo "powder bed example: checked and run"
