#!/bin/bash
# Meshfree benchmark: prints problem size, ranks, and core-microseconds per material point for the neighbour
# search and the LME shape functions with gradients, with mean support size and Newton iterations.
#  1. the LME kernel and the search alone (drivers/hotm_bench_lme: perturbed lattice, 105,456 points, serial), with
#     the kernel hotm uses (AVX2 + FMA if the CPU has it) and with the baseline (x86-64 SSE2) kernel;
#  2. the whole meshfree step of hotm (bench/meshfree_bench.xml: Gmsh block, ~110,000 points, rotation + stretch)
#     on 1 and 2 MPI ranks, with the automatically chosen kernel (HOTM_LME_KERNEL=baseline|avx2 overrides it).
# The 1-minute load average is printed before each run: the figures mean little on a busy machine.
# usage: bench/run_meshfree_bench.sh [build dir]   (default build)
set -euo pipefail  # a failing hotm inside a pipeline (hotm ... | grep) must fail the script
HERE=$(cd "$(dirname "$0")" && pwd)
BUILD=$(cd "${1:-$HERE/../build}" && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
load() { echo "   (load average: $(cut -d' ' -f1-3 /proc/loadavg))"; }
echo "== 1. LME kernel and neighbour search (serial), automatic kernel choice"
load
"$BUILD/drivers/hotm_bench_lme"
echo "== 1b. LME kernel, baseline kernel"
load
"$BUILD/drivers/hotm_bench_lme" --kernel baseline | grep -E "LME kernel|start|moved"
XOPT=""
if [ -n "${HOTM_LME_KERNEL:-}" ]; then XOPT="-x HOTM_LME_KERNEL"; fi
for np in 1 2; do
  echo "== 2. hotm meshfree step, $np rank(s), LME kernel ${HOTM_LME_KERNEL:-auto}"
  load
  (cd "$WORK" && mpirun --oversubscribe -np $np $XOPT "$BUILD/drivers/hotm" --run-directory "run_np$np" "$HERE/meshfree_bench.xml" \
     | grep -E "mesh:|distribution:|cost per material point|LME at the last step|meshfree:|neighbour search|LME shape")
done
