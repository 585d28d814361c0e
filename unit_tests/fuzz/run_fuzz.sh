#!/bin/bash
# Fuzzes each harness for a fixed budget, then merges what it found into the committed corpus
# (unit_tests/fuzz/corpus/<harness>, minimised by libFuzzer's -merge). Usage:
#   unit_tests/fuzz/run_fuzz.sh BUILD_DIR [SECONDS_PER_HARNESS] [HARNESS...]
# Crashes are written to BUILD_DIR/fuzz_artifacts/<harness>/ (crash-*, leak-*, timeout-*); the script's exit
# status is non-zero if any harness found one. Every figure it prints (executions, coverage, features) is the
# last libFuzzer status line. The budget is seconds of wall time per harness, or -runs=N executions per harness
# (the issue's 1,000,000: `nice -n 19 unit_tests/fuzz/run_fuzz.sh build-san -runs=1000000`); the wall and CPU
# time each harness took are printed. FUZZ_TIMEOUT (seconds of wall time, default 10) is how long one input may
# take before libFuzzer calls it a hang; at nice 19 on a loaded machine raise it, or starvation reads as a hang.
set -u -o pipefail
build=$1
budget=${2:-60}
case $budget in
  -runs=*) limit=$budget ;;
  *) limit=-max_total_time=$budget ;;
esac
shift $(( $# > 1 ? 2 : 1 ))
here=$(cd "$(dirname "$0")" && pwd)
harnesses=${*:-xml_input gmsh_reader particle_csv scan_path}
status=0
for h in $harnesses; do
  exe=$build/unit_tests/fuzz/fuzz_$h
  corpus=$here/corpus/$h
  work=$build/fuzz_work/$h
  art=$build/fuzz_artifacts/$h
  mkdir -p "$work" "$art"
  case $h in
    gmsh_reader) maxlen=40000 ;;
    xml_input) maxlen=16384 ;;
    *) maxlen=4096 ;;
  esac
  # Fuzz into a scratch corpus seeded from the committed one; one process, no forks (the machine is shared).
  start=$(date +%s.%N)
  /usr/bin/time -f "%U %S" -o "$build/fuzz_$h.cpu" \
    "$exe" "$work" "$corpus" "$limit" -max_len=$maxlen -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 \
      -artifact_prefix="$art/" -print_final_stats=1 > "$build/fuzz_$h.log" 2>&1
  rc=$?
  wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
  echo "== $h (exit $rc, $limit: $(printf '%.0f' "$wall") s wall, $(awk '{printf "%.0f", $1 + $2}' "$build/fuzz_$h.cpu") s CPU)"
  grep -E '^#[0-9]+[[:space:]]+INITED' "$build/fuzz_$h.log" | head -1   # the seeds' coverage
  grep -E '^#[0-9]+[[:space:]]+(INITED|DONE|pulse|NEW|REDUCE)' "$build/fuzz_$h.log" | tail -1
  grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)' "$build/fuzz_$h.log"
  ls "$art" | sed 's/^/   artifact: /'
  if [ $rc -ne 0 ] || [ -n "$(ls "$art")" ]; then status=1; fi
  # Keep what is new: merge the scratch corpus into the committed one (only inputs that add coverage).
  "$exe" -merge=1 "$corpus" "$work" -max_len=$maxlen > "$build/fuzz_${h}_merge.log" 2>&1
  grep -E 'MERGE-OUTER: [0-9]+ new files' "$build/fuzz_${h}_merge.log"
done
exit $status
