#!/bin/bash
# Thermal-step benchmark (docs/thermal.md, "Benchmark"): the cost per node of one implicit thermal step at
# gamma 1.8, from bench/thermal_bench.xml (a Gmsh box, flux on the top, two steps of 2 us).
#  1. The large case (>= 200,000 nodes) on 1 and 2 MPI ranks, for the assembled Jacobian (Ifpack2 symmetric
#     Gauss-Seidel) and the matrix-free one (Jacobi, the default) with its gradients compressed (32-bit fixed
#     point, the default) and in double, without the integration correction, and the default (matrix-free,
#     compressed, "Variationally Consistent"): nodes, material points, mean support size,
#     matrix entries per row, per step the pattern / assembly / solve / residual time per node (core-us = rank 0
#     wall time x ranks / nodes), the time in the matrix-free products, Newton and Krylov iterations, the final
#     relative Newton residual, and the peak resident memory of each rank.
#  2. A refinement series (three smaller meshes, 1 rank): Krylov iterations per Newton iteration for every
#     preconditioner the solver offers (and the matrix-free one with the integration correction, whose own CG
#     iteration count is printed too), to show how the iteration count grows as h shrinks at fixed dt.
# usage: bench/run_thermal_bench.sh [np]    (np = 1 or 2: only that rank count in part 1; default both)
# Environment: BUILD (build directory, default build), H (element size of part 1, default 1.95e-6 m: ~211,000
# nodes), SERIES (element sizes of part 2, default "8e-6 5.66e-6 4e-6"), MATERIAL ("constant", the default, or
# "temperature-dependent"), PARTS ("1 2"), CONFIGS and SERIES_CONFIGS (part 1's and part 2's lists, see below),
# STEPS (2) time steps of 2 us, MOTION=v moves the nodes at v m/s along x and STRETCH deforms them (see below),
# KEEP=1 keeps the run directories, REPEAT=n runs part 1 n times (interleaved) and adds the minimum, median and
# maximum of each configuration's last step over the runs (this VM's speed varies by up to 2x between runs).
# Part 1 takes about 30 minutes on 2 cores and up to ~9 GB of memory (assembled, 1 rank); part 2 about 10.
set -euo pipefail  # a failing hotm inside a pipeline (hotm ... | grep) must fail the script
HERE=$(cd "$(dirname "$0")" && pwd)
BUILD=$(cd "${BUILD:-$HERE/../build}" && pwd)
H=${H:-1.95e-6}
SERIES=${SERIES:-"8e-6 5.66e-6 4e-6"}
MATERIAL=${MATERIAL:-constant}
PARTS=${PARTS:-"1 2"}
RANKS=${1:-"1 2"}
REPEAT=${REPEAT:-1}
STEPS=${STEPS:-2}
FINAL_TIME=$(python3 -c "print(f'{2e-6 * $STEPS:g}')")
# MOTION=v (m/s): the nodes move at v along x, so every step makes the connectivity, the correction and the copy
# of the gradients again (a run whose nodes move); use with STEPS=3 or more. A translation leaves the shape
# functions as they were (the correction's CG, warm-started, then has nothing to do); STRETCH="G11,...,G33" (1/s,
# row-major, the "Prescribed Motion" "Stretch Rate") deforms the box as well, so that the supports, the shape
# functions and the correction change from step to step, as they do when mechanics moves the nodes.
MOTION_XML=""
if [ -n "${MOTION:-}${STRETCH:-}" ]; then
  MOTION_XML="<ParameterList name=\"Prescribed Motion\"><Parameter name=\"Velocity\" type=\"Array(double)\" value=\"{${MOTION:-0}, 0, 0}\"/>"
  if [ -n "${STRETCH:-}" ]; then
    MOTION_XML="$MOTION_XML<Parameter name=\"Stretch Rate\" type=\"Array(double)\" value=\"{$STRETCH}\"/>"
  fi
  MOTION_XML="$MOTION_XML</ParameterList>"
fi
# Part 1's configurations, operator:preconditioner:gradients:correction ('_' for ' ' in the correction).
# Part 2's, operator:preconditioner[:correction].
SERIES_CONFIGS=${SERIES_CONFIGS:-"Assembled:RELAXATION Assembled:CHEBYSHEV Assembled:DIAGONAL Assembled:RILUK Assembled:ILUT Assembled:SCHWARZ Matrix-Free:DIAGONAL Matrix-Free:DIAGONAL:Variationally_Consistent"}
CONFIGS=${CONFIGS:-"Assembled:RELAXATION:Compressed:None Matrix-Free:DIAGONAL:Compressed:None Matrix-Free:DIAGONAL:Double:None Matrix-Free:DIAGONAL:Compressed:Variationally_Consistent"}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export HOTM_THERMAL_REPORT=1  # the solver prints one line per step (sizes, phase times) on stderr
WORK=$(mktemp -d)
if [ "${KEEP:-0}" = 1 ]; then trap 'echo "runs kept in $WORK"' EXIT; else trap 'rm -rf "$WORK"' EXIT; fi
TIME=""
if [ -x /usr/bin/time ]; then TIME="/usr/bin/time -v"; fi

# run <name> <ranks> <element size> <operator> <preconditioner> [<matrix-free gradients> [<integration correction>,
# '_' for ' ', default None: the symmetric Jacobian (CG)]]: writes
# $WORK/<name>.{xml,log,err}
run() {
  sed -e "s/@ELEMENT_SIZE@/$3/" -e "s/@MATERIAL@/$MATERIAL/" -e "s/@OPERATOR@/$4/" -e "s/@PRECONDITIONER@/$5/" \
      -e "s/@GRADIENTS@/${6:-Compressed}/" -e "s/@CORRECTION@/$(echo "${7:-None}" | tr _ ' ')/" -e "s/@RUN_DIRECTORY@/$1/" \
      -e "s|@FINAL_TIME@|$FINAL_TIME|" -e "s|@MOTION@|$MOTION_XML|" "$HERE/thermal_bench.xml" > "$WORK/$1.xml"
  cut -d' ' -f1-3 /proc/loadavg > "$WORK/$1.load"
  (cd "$WORK" && mpirun --oversubscribe -np "$2" $TIME "$BUILD/drivers/hotm" "$1.xml" > "$1.log" 2> "$1.err") ||
    { echo "run $1 failed:"; tail -5 "$WORK/$1.err"; return 1; }
  cut -d' ' -f1-3 /proc/loadavg >> "$WORK/$1.load"
  [ "${KEEP:-0}" = 1 ] || rm -rf "$WORK/$1"  # the fields (initial and final state only)
}

# summary <mode> <ranks> <names...>: the tables (mode "big" or "series")
summary() {
  python3 - "$WORK" "$@" <<'EOF'
import re, sys
work, mode, ranks, names = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
def parse(name):
    log, err = open(f"{work}/{name}.log").read(), open(f"{work}/{name}.err").read()
    m = re.search(r"mesh: (\d+) nodes, (\d+) material points", log)
    r = {"nodes": int(m.group(1)), "points": int(m.group(2)), "steps": []}
    for line in err.splitlines():
        if line.startswith("hotm thermal report:"):
            f = line.split()[3:]
            r["steps"].append({f[i]: float(f[i + 1]) for i in range(0, len(f), 2)})
    r["rss"] = [int(x) / 1048576 for x in re.findall(r"Maximum resident set size \(kbytes\): (\d+)", err)]
    r["load"] = " -> ".join(open(f"{work}/{name}.load").read().split("\n")[:2])
    r["np"] = int(re.search(r"on (\d+) MPI rank", log).group(1))
    return r
if mode == "big":
    for name in names:
        r = parse(name)
        s0 = r["steps"][0]
        us = lambda sec: 1e6 * sec * r["np"] / r["nodes"]
        op, pc, grad = name.split("_")[1:4]
        corr = ", correction 'Variationally Consistent' (the default)" if "Variationally" in name else ", no correction"
        entries = f"{s0['entries'] / s0['rows']:.1f} entries per row" if s0["entries"] else "no matrix"
        print(f"-- {r['np']} rank(s), {op}, {pc}{', gradients ' + grad if op == 'Matrix-Free' else ''}{corr}: {r['nodes']} nodes, {r['points']} material points, "
              f"{s0['support_entries'] / r['points']:.1f} support nodes per point, {entries}; "
              f"load average {r['load']}")
        print("   step | pattern | assembly |  solve |  p+a+s | residual | products | Newton | Krylov | Newton residual | "
              "core-us per node; p+a+s from the CPU time of rank 0; the correction's CG iterations in the step (-: none)")
        for i, s in enumerate(r["steps"]):
            tot = us(s["pattern_s"] + s["assembly_s"] + s["solve_s"])
            cpu = us(s["pattern_cpu"] + s["assembly_cpu"] + s["solve_cpu"])
            print(f"   {i + 1:4d} | {us(s['pattern_s']):7.2f} | {us(s['assembly_s']):8.2f} | {us(s['solve_s']):6.2f} | "
                  f"{tot:6.2f} | {us(s['residual_s']):8.2f} | {us(s.get('apply_s', 0)):8.2f} | {int(s['newton']):6d} | "
                  f"{int(s['krylov']):6d} | {s.get('relative_residual', 0):15.2e} | {cpu:.2f} | "
                  f"{int(s['correction_iterations']) if s.get('correction_iterations', -1) >= 0 else '-'}")
        if len(r["steps"]) > 2:  # moving nodes: the steps after the first remake the connectivity alike
            later = r["steps"][1:]
            mean = lambda key: sum(us(s[key]) for s in later) / len(later)
            print(f"   steps 2-{len(r['steps'])}, mean: pattern {mean('pattern_s'):.2f} | assembly {mean('assembly_s'):.2f} | "
                  f"solve {mean('solve_s'):.2f} (products {mean('apply_s'):.2f}) | p+a+s "
                  f"{mean('pattern_s') + mean('assembly_s') + mean('solve_s'):.2f} | residual {mean('residual_s'):.2f}")
        if s0.get("correction_iterations", -1) >= 0:
            print(f"   integration correction (in step 1's pattern time): {int(s0['correction_iterations'])} CG iterations, "
                  f"relative residual {s0['correction_residual']:.1e}, {int(s0.get('correction_aggregates', 0))} coarse "
                  f"aggregates built in {s0.get('correction_coarse_s', 0):.2f} s")
        if s0.get("operator_copy_bytes"):
            print(f"   compressed gradients (rank 0): {s0['operator_copy_bytes'] / 1024 ** 3:.2f} GiB")
        if r["rss"]:
            print(f"   peak resident memory per rank: {', '.join(f'{x:.2f}' for x in r['rss'])} GiB "
                  f"({1024 ** 3 * sum(r['rss']) / r['nodes'] / 1024:.1f} KiB per node in all)")
    groups = {}
    for name in names:
        r = parse(name)
        s1 = r["steps"][-1]
        us = lambda sec: 1e6 * sec * r["np"] / r["nodes"]
        groups.setdefault(name.rsplit("_r", 1)[0], []).append(
            (us(s1["pattern_s"] + s1["assembly_s"] + s1["solve_s"]), us(s1.get("apply_s", 0))))
    if max(len(v) for v in groups.values()) > 1:
        print("-- the last step over the repetitions, core-us per node: p+a+s (products) minimum / median / maximum, all runs")
        for key, v in groups.items():
            t = sorted(v)
            mid = t[len(t) // 2] if len(t) % 2 else tuple((a + b) / 2 for a, b in zip(t[len(t) // 2 - 1], t[len(t) // 2]))
            print(f"   {key[4:]:60s} {t[0][0]:6.2f} ({t[0][1]:5.2f}) / {mid[0]:6.2f} ({mid[1]:5.2f}) / {t[-1][0]:6.2f} ({t[-1][1]:5.2f}); "
                  + ", ".join(f"{a:.1f}" for a, _ in v))
else:  # series: names are <prefix>_<h index>_<operator>_<preconditioner>
    rows, sizes, corr = {}, {}, {}
    for name in names:
        _, k, op, pc = name.split("_")[:4]
        if name.endswith("_VC"): pc += " + VC correction"
        r = parse(name)
        sizes[int(k)] = r["nodes"]
        its = [s["krylov"] / max(1, s["newton"]) for s in r["steps"]]
        solve = sum(s["solve_s"] for s in r["steps"]) / max(1, sum(s["newton"] for s in r["steps"]))
        rows.setdefault(f"{op} {pc}", {})[int(k)] = (its, 1e6 * solve / r["nodes"])
        ci = r["steps"][0].get("correction_iterations", -1)
        if ci >= 0: corr.setdefault(f"{op} {pc}", {})[int(k)] = int(ci)
    ks = sorted(sizes)
    print("   Krylov iterations per Newton iteration (steps 1, 2) and solve core-us per node per Newton iteration")
    print("   " + "preconditioner".ljust(46) + "".join(f"| {sizes[k]:>7d} nodes        " for k in ks))
    for key, v in rows.items():
        print("   " + key.ljust(46) + "".join(f"| {v[k][0][0]:5.1f} {v[k][0][-1]:5.1f} {v[k][1]:7.2f} us " if k in v else "| -" for k in ks))
    for key, c in corr.items():
        print(f"   {key}: the correction's CG (once per connectivity, tolerance 1e-4, two-level): " +
              ", ".join(f"{c[k]} iterations at {sizes[k]} nodes" for k in ks if k in c))
EOF
}

echo "== thermal step benchmark: material '$MATERIAL', gamma 1.8, dt 2 us, build $BUILD"
echo "   (core-us per node = wall time of rank 0 x ranks / nodes; the machine's load average before -> after each run)"
case " $PARTS " in *" 1 "*)
  echo "== 1. large case, element size $H"
  names=""
  rep=0
  while [ "$rep" -lt "$REPEAT" ]; do  # the repetitions interleaved: a slow spell of the machine hits all alike
    rep=$((rep + 1))
    for np in $RANKS; do
      for cfg in $CONFIGS; do
        cfg=$(echo "$cfg" | tr : ' ')
        set -- $cfg
        name="big_$1_$2_$3_$4_np${np}_r$rep"
        run "$name" "$np" "$H" "$1" "$2" "$3" "$4"
        names="$names $name"
      done
    done
  done
  summary big 0 $names
esac
case " $PARTS " in *" 2 "*)
  echo "== 2. refinement series, 1 rank, element sizes $SERIES"
  names=""
  k=0
  for h in $SERIES; do
    k=$((k + 1))
    for cfg in $SERIES_CONFIGS; do
      set -- $(echo "$cfg" | tr : ' ')
      suffix=""
      case "${3:-}" in Variationally*) suffix=_VC ;; esac
      name="ser_${k}_$1_$2$suffix"
      run "$name" 1 "$h" "$1" "$2" Compressed "${3:-None}"
      names="$names $name"
    done
  done
  summary series 1 $names
esac
