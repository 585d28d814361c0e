#!/bin/sh
# usage: run_plugin_test.sh <installed hotm> <plugin .so> <input.xml> <mechanics input.xml> <scratch dir>
# The installed hotm lists the plugin's Types (from the input's Plugins list), runs a thermal input with the
# example material and heat fluxes and a mechanics input with the example traction, and checks what they record.
set -eu
HOTM=$1; LIB=$2; XML=$3; MECH=$4; WORK=$5
rm -rf "$WORK"; mkdir -p "$WORK"
cp "$XML" "$WORK/input.xml"
cp "$MECH" "$WORK/mechanics.xml"
cp "$LIB" "$WORK/"
cd "$WORK"
"$HOTM" --list-types "Heat Flux" input.xml > types.txt
grep -q 'Type "Linear Ramp Flux"' types.txt || { echo "plugin Type not listed"; cat types.txt; exit 1; }
grep -q 'Type "Ring Laser"' types.txt || { echo "plugin Type not listed"; cat types.txt; exit 1; }
grep -q '"Initial Flux"' types.txt || { echo "plugin parameters not listed"; exit 1; }
"$HOTM" input.xml > out.txt 2>&1 || { cat out.txt; exit 1; }
for t in "Heat Flux: Linear Ramp Flux" "Heat Flux: Ring Laser" "Material: Linear Conductivity" "Traction: Ramped Pressure"; do
  grep -q "$t" out.txt || { echo "plugin Type '$t' not reported as loaded"; cat out.txt; exit 1; }
done
test -f plugin_run/fields.xmf || { echo "no output written"; exit 1; }
# The ramp's heat over the run, averaged over each step: the integral of q(t) = 1e6 + 1e12 t W/m^2 on the 1e-4 m
# cube's 6e-8 m^2 surface over [0, 1e-6] s: 6e-8 m^2 * (1e6 W/m^2 * 1e-6 s + 0.5e12 W/(m^2 s) * 1e-12 s^2) = 9e-8 J.
# The ring deposits heat on the top face.
awk -F, 'NR==1 { for (i = 1; i <= NF; ++i) { if ($i == "heat_integral_J:Ramp") c = i; if ($i == "heat_integral_J:Ring") r = i } }
         END { if (c == 0 || r == 0) { print "no heat columns"; exit 1 }
               if (($c - 9e-8)^2 > (1e-9 * 9e-8)^2) { print "ramp heat " $c " J, expected 9e-8"; exit 1 }
               if (!($r > 0)) { print "ring heat " $r " J, expected > 0"; exit 1 } }' plugin_run/time_history.csv
# The traction: at the end of the ramp the force on the top face (1e-8 m^2) is -2e5 Pa * 1e-8 m^2 = -2e-3 N in z,
# to the strain of the block (p / K ~ 1e-6: the face's area follows the deformation; 2.0e-6 measured): 1e-4.
"$HOTM" mechanics.xml > mech.txt 2>&1 || { cat mech.txt; exit 1; }
awk -F, 'NR==1 { for (i = 1; i <= NF; ++i) if ($i == "traction_force_z_N") c = i }
         END { if (c == 0 || ($c + 2e-3)^2 > (1e-4 * 2e-3)^2) { print "traction force " $c " N, expected -2e-3"; exit 1 } }' \
  plugin_mechanics_run/time_history.csv
# A wrong parameter of the plugin's Type is caught by the plugin's own schema.
sed 's/name="Initial Flux"/name="Initial Fluxx"/' input.xml > bad.xml
sed -i 's/plugin_run/plugin_run_bad/' bad.xml
if "$HOTM" bad.xml > bad.txt 2>&1; then echo "bad plugin parameter accepted"; exit 1; fi
grep -q "unknown parameter" bad.txt || { echo "unexpected message"; cat bad.txt; exit 1; }
test ! -e plugin_run_bad || { echo "run directory created despite the error"; exit 1; }
echo "plugin test passed"
