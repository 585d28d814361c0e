#!/bin/bash
# Smoke test of the benchmarks (ctest bench_smoke): runs bench/run_meshfree_bench.sh as it is,
# bench/run_thermal_bench.sh and bench/run_mechanics_bench.sh on small meshes (every configuration, parts 1 and 2, 1 and 2 ranks), then checks that
# each printed every table it documents and that every run converged. It keeps the scripts working as the
# inputs and the solver change; the figures themselves are not checked (timings are not tests).
# usage: bench/run_bench_smoke.sh [build dir]   (default build)
set -euo pipefail  # a failing hotm inside a pipeline (hotm ... | grep) must fail the script
HERE=$(cd "$(dirname "$0")" && pwd)
BUILD=$(cd "${1:-$HERE/../build}" && pwd)
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
bash "$HERE/run_meshfree_bench.sh" "$BUILD" > "$OUT/meshfree.txt" 2>&1 || { cat "$OUT/meshfree.txt"; exit 1; }
BUILD="$BUILD" H=1e-5 SERIES="1.6e-5 1.13e-5 8e-6" bash "$HERE/run_thermal_bench.sh" > "$OUT/thermal.txt" 2>&1 ||
  { cat "$OUT/thermal.txt"; exit 1; }
python3 - "$OUT/meshfree.txt" "$OUT/thermal.txt" <<'EOF'
import re, sys
meshfree, thermal = open(sys.argv[1]).read(), open(sys.argv[2]).read()
errors = []
def need(cond, what):
    if not cond:
        errors.append(what)
# Meshfree: every LME evaluation converged, the two searches agree, both hotm runs printed their cost line.
for got, total in re.findall(r"converged (\d+)/(\d+)", meshfree):
    need(got == total, f"meshfree: LME converged {got}/{total}")
need(len(re.findall(r"converged \d+/\d+", meshfree)) == 8, "meshfree: 8 LME kernel lines")
need("identical lists: yes" in meshfree, "meshfree: the cell grid and the kd-tree lists differ")
need(len(re.findall(r"meshfree: \d+ ghost-layer rebuilds; \d+ support enlargements; 0 LME evaluations not converged",
                    meshfree)) == 2, "meshfree: the summary of the 1- and 2-rank hotm runs")
need(len(re.findall(r"cost per material point \(core-us", meshfree)) == 2, "meshfree: the cost lines of both runs")
# Thermal part 1: 4 configurations x 2 rank counts, 2 steps each, Newton converged to its tolerance.
blocks = re.findall(r"^-- (\d) rank\(s\), ([^:]+):.*?\n(.*?)(?=^--|^==)", thermal, re.S | re.M)
need(len(blocks) == 8, f"thermal: {len(blocks)} configuration blocks in part 1, expected 8")
for ranks, name, body in blocks:
    rows = [l.split("|") for l in body.splitlines() if re.match(r"\s+\d+ \|", l)]
    need(len(rows) == 2, f"thermal: {name} on {ranks} rank(s): {len(rows)} step rows")
    for r in rows:
        newton, krylov, residual = int(r[7]), int(r[8]), float(r[9])
        need(newton >= 1 and krylov >= 1 and residual <= 1e-8,
             f"thermal: {name} on {ranks} rank(s): Newton {newton}, Krylov {krylov}, residual {residual}")
# Thermal part 2: the refinement series, every preconditioner at every size.
series = thermal.split("== 2. refinement series", 1)
need(len(series) == 2, "thermal: no refinement series")
if len(series) == 2:
    rows = [l for l in series[1].splitlines()
            if re.match(r"\s+(Assembled|Matrix-Free) ", l) and "correction's CG" not in l]
    need(len(rows) == 8, f"thermal: {len(rows)} preconditioner rows in the series, expected 8")
    for l in rows:
        need(len(re.findall(r"\d+\.\d+ us", l)) == 3, f"thermal: series row without 3 sizes: {l.strip()}")
    cg = [l for l in series[1].splitlines() if "correction's CG" in l]
    need(len(cg) == 1 and all(len(re.findall(r"\d+ iterations at \d+ nodes", l)) == 3 for l in cg),
         "thermal: the correction's CG iteration counts at the 3 sizes")
if errors:
    print("bench smoke test FAILED:\n  " + "\n  ".join(errors))
    print("---- meshfree\n" + meshfree + "\n---- thermal\n" + thermal)
    sys.exit(1)
print("bench smoke test passed: the meshfree benchmark (8 kernel lines, 2 hotm runs) and the thermal benchmark "
      "(4 configurations x 2 rank counts in part 1, 8 preconditioners x 3 sizes in part 2) ran and converged")
EOF
# The mechanics benchmark on a coarse copy of its input (the same stages, ~8,000 points): both rank counts ran,
# and every stage, the memory and the efficiency were printed.
sed 's|<Parameter name="Element Size" type="double" value="2.2e-6"/>|<Parameter name="Element Size" type="double" value="5e-6"/>|' \
  "$HERE/mechanics_bench.xml" > "$OUT/mechanics_small.xml"
bash "$HERE/run_mechanics_bench.sh" "$BUILD" "$OUT/mechanics_small.xml" > "$OUT/mechanics.txt" 2>&1 ||
  { cat "$OUT/mechanics.txt"; exit 1; }
for pattern in "^-- 1 rank(s): [0-9]* material points, 20 steps; peak memory" "^-- 2 rank(s): [0-9]* material points, 20 steps" \
               "gradient correction .* core-us per material point per step" "stress update .* core-us" \
               "^-- 2-rank parallel efficiency"; do
  [ "$(grep -c -- "$pattern" "$OUT/mechanics.txt")" -ge 1 ] || { echo "mechanics bench: no line '$pattern'"; cat "$OUT/mechanics.txt"; exit 1; }
done
echo "bench smoke test passed: the mechanics benchmark (1 and 2 ranks, every stage) ran"
