#!/bin/sh
# Mechanics benchmark: the full explicit OTM step (node update, point update, reconnection: neighbour search +
# LME, corrected gradients, stresses, forces) on bench/mechanics_bench.xml (a deforming liquid block, ~110,000
# material points, 20 steps) on 1 and 2 MPI ranks. Prints the problem size, the core-microseconds per material
# point per step of each stage (rank 0's time x ranks), the peak memory per material point and the 2-rank
# parallel efficiency. Stages are timed in thread CPU time (HOTM_PHASE_CLOCK=cpu, core/Hotm_PhaseTimer), which
# a machine shared with other jobs inflates far less than wall time; HOTM_PHASE_CLOCK=wall before the script
# times them in wall time instead. The 1-minute load average is printed before each run. Stage figures are per
# step and include the set-up's connectivity (step + 1 builds, one cold correction solve); "step" is the time
# loop alone.  usage: bench/run_mechanics_bench.sh [build dir] [input]
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
BUILD=$(cd "${1:-$HERE/../build}" && pwd)
INPUT=${2:-$HERE/mechanics_bench.xml}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export HOTM_PHASE_CLOCK=${HOTM_PHASE_CLOCK:-cpu}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
for np in 1 2; do
  echo "== mechanics step, $np rank(s)   (load average: $(cut -d' ' -f1-3 /proc/loadavg))"
  (cd "$WORK" && mpirun --oversubscribe -x HOTM_PHASE_CLOCK -np $np /usr/bin/time -f "peak_rss_kb %M" "$BUILD/drivers/hotm" \
     --run-directory "run_np$np" "$INPUT" > "log_np$np.txt" 2> "err_np$np.txt") || { cat "$WORK/err_np$np.txt"; exit 1; }
done
/usr/bin/python3 - "$WORK" <<'PY'
import re, sys, os
work = sys.argv[1]
res = {}
for np in (1, 2):
    log = open(os.path.join(work, f"log_np{np}.txt")).read()
    err = open(os.path.join(work, f"err_np{np}.txt")).read()
    pts = int(re.search(r"mesh: (\d+) nodes, (\d+) material points", log).group(2))
    steps = int(re.search(r"summary: (\d+) steps", log).group(1))
    phases = dict((m.group(1).strip(), float(m.group(2))) for m in re.finditer(r"^ {2,4}(\S[^:]*): ([0-9.]+) s$", log, re.M))
    rss = [int(x) for x in re.findall(r"peak_rss_kb (\d+)", err)]
    res[np] = (pts, steps, phases, rss)
    clock = re.search(r"time per phase \(rank 0, ([^)]*)\)", log)
    print(f"-- {np} rank(s): {pts} material points, {steps} steps; peak memory {sum(rss)/1024:.0f} MiB in all, "
          f"{1024*sum(rss)/pts:.0f} bytes per material point; stages in {clock.group(1) if clock else 'wall time'}")
    for line in re.findall(r"^ *(gradient correction: \d+ connectivities.*)$", log, re.M):
        print("   " + line)
    us = 1e6 * np / pts / steps
    stages = ["kinematic update", "ghost layer", "neighbour search + LME", "of which neighbour search",
              "of which LME shape functions", "surface geometry", "gradient correction", "momentum",
              "stress update", "forces", "step"]
    for s in stages:
        if s in phases:
            # The two "of which" figures come from the connectivity's own timer, always wall time.
            note = " (wall time)" if s.startswith("of which") and clock and clock.group(1) != "wall time" else ""
            print(f"   {s:32s} {us * phases[s]:8.3f} core-us per material point per step{note}")
t1 = res[1][2]["step"]; t2 = res[2][2]["step"]
print(f"-- 2-rank parallel efficiency (step phase): {t1 / (2 * t2):.3f}  (1 rank {t1:.2f} s, 2 ranks {t2:.2f} s)")
PY
