#!/bin/bash
# usage: run_stopped.sh <input in this directory> <run directory it names> <output times> <pattern>... -- <launcher
# and hotm...>: the run must stop with exit 6 and exactly one "hotm:" message on stderr matching every pattern
# (grep basic regular expressions), run.log must have that message, and fields.xmf must list the given number of
# output times (the states written before the stop).
set -uo pipefail  # not -e: the run's exit code is checked below
HERE=$(cd "$(dirname "$0")" && pwd)
INPUT=$1; RUN=$2; TIMES=$3
shift 3
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
: > "$WORK/patterns"
while [ $# -gt 0 ] && [ "$1" != "--" ]; do printf '%s\n' "$1" >> "$WORK/patterns"; shift; done
[ $# -gt 1 ] || { echo "usage: run_stopped.sh <input> <run dir> <output times> <pattern>... -- <launcher and hotm...>"; exit 2; }
shift
cd "$WORK"
"$@" "$HERE/$INPUT" > out.txt 2> err.txt
rc=$?
fail() { echo "FAIL: $*"; echo "--- stdout"; cat out.txt; echo "--- stderr"; cat err.txt; exit 1; }
[ $rc -eq 6 ] || fail "exit code $rc, expected 6"
while IFS= read -r p; do
  grep -q -- "$p" err.txt || fail "the message does not match '$p'"
done < patterns
[ "$(grep -c '^hotm:' err.txt)" -eq 1 ] || fail "not exactly one error message"
msg=$(grep '^hotm:' err.txt | sed 's/^hotm: //')
grep -qF -- "$msg" "$RUN/run.log" || fail "run.log lacks the error"
n=$(grep -c "<Time Value=" "$RUN/fields.xmf")
[ "$n" -eq "$TIMES" ] || fail "fields.xmf has $n output times, expected $TIMES"
echo "$INPUT stopped as expected: 1 passed, 0 failed"
