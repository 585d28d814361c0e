#!/bin/bash
# Powder-bed benchmark (issue 18): 1,000 particles of 15-45 um (Gaussian 30 +- 5 um) inserted into a periodic
# 300 x 300 x 600 um box, poured under gravity, settled and compacted by DEM (Hertz, E = 1e8 Pa, e = 0.5) until
# the packing density up to the bed top reaches 0.55; then the same bed poured and settled to rest. Prints the core-seconds of the whole hotm-powder run
# (user + sys), the DEM's own core-seconds, particle-steps per core-second and contact checks per core-second.
# Target: at most 15 core-seconds (LIGGGHTS 3.8 pours and settles such a bed in about 18 core-seconds here).
# The 1-minute load average is printed: CPU time on a busy machine is inflated too (shared caches and cores).
# usage: bench/run_powder_bench.sh [build dir]   (default build)
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
BUILD=$(cd "${1:-$HERE/../build}" && pwd)
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cat > "$WORK/bench.xml" <<'XML'
<ParameterList name="HOTM Powder">
  <ParameterList name="Generator">
    <Parameter name="Number of Particles" type="int" value="1000"/>
    <Parameter name="Seed" type="int" value="1"/>
    <Parameter name="Box Lower" type="Array(double)" value="{0, 0, 0}"/>
    <Parameter name="Box Upper" type="Array(double)" value="{3.0e-4, 3.0e-4, 6.0e-4}"/>
    <Parameter name="Sides" type="string" value="Periodic"/>
    <Parameter name="Material Density" type="double" value="4430"/>
    <ParameterList name="Size Distribution">
      <Parameter name="Type" type="string" value="Truncated Gaussian"/>
      <Parameter name="Mean Diameter" type="double" value="3.0e-5"/>
      <Parameter name="Standard Deviation" type="double" value="5.0e-6"/>
      <Parameter name="Minimum Diameter" type="double" value="1.5e-5"/>
      <Parameter name="Maximum Diameter" type="double" value="4.5e-5"/>
    </ParameterList>
    <ParameterList name="Compaction">
      <Parameter name="Contact Model" type="string" value="Hertz"/>
      <Parameter name="Young's Modulus" type="double" value="1e8"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
      <Parameter name="Restitution" type="double" value="0.5"/>
      <Parameter name="Target Packing Density" type="double" value="0.55"/>
      <Parameter name="Layer Thickness" type="double" value="0"/>
      <Parameter name="Progress Interval" type="int" value="0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Run Directory" type="string" value="bed"/>
  </ParameterList>
</ParameterList>
XML
run() {  # $1: label, $2: target packing density (0: run to rest)
  sed "s|<Parameter name=\"Target Packing Density\" type=\"double\" value=\"0.55\"/>|<Parameter name=\"Target Packing Density\" type=\"double\" value=\"$2\"/>|" \
    "$WORK/bench.xml" > "$WORK/bench_$2.xml"
  echo "== powder bed: 1,000 particles, 15-45 um, $1 (hotm-powder, serial)"
  echo "   (load average: $(cut -d' ' -f1-3 /proc/loadavg))"
  (cd "$WORK" && /usr/bin/time -f "%U %S %e %M" -o time.txt "$BUILD/drivers/hotm-powder" --quiet --run-directory "bed_$2" "bench_$2.xml")
  read -r user sys wall rss < "$WORK/time.txt"
  stats="$WORK/bed_$2/statistics.txt"
  grep -E "^particles|packing density up to|largest overlap|^insertion|^DEM|^warning" "$stats" | sed 's/^/   /'
  python3 - "$stats" "$user" "$sys" "$wall" "$rss" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
user, sys_, wall, rss = float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5])
m = re.search(r"^DEM: .* after (\d+) steps .*?; ([0-9.]+) core-s, ([0-9.e+]+) particle-steps per core-s, ([0-9.e+]+) contact checks per core-s", text, re.M)
steps, dem_cpu, pps, cps = int(m.group(1)), float(m.group(2)), float(m.group(3)), float(m.group(4))
total = user + sys_
print(f"   whole run: {total:.2f} core-s (user {user:.2f} + sys {sys_:.2f}), wall {wall:.1f} s, peak memory {rss / 1024:.0f} MB")
print(f"   DEM: {steps} steps, {dem_cpu:.2f} core-s, {pps:.3e} particle-steps per core-s, {cps:.3e} contact checks per core-s")
print(f"   target <= 15 core-s: {'met' if total <= 15 else 'NOT met'} ({total:.2f})")
PY
}
run "poured and compacted until the packing density up to the bed top is 0.55" 0.55
run "poured and settled to rest (rms speed < 1 mm/s, every particle touching)" 0
