#!/bin/bash
# A broken MPI launcher for the driver's self-test: it drops "-np N" (and everything before it) and runs the
# command once, on one rank. hotm-verify must notice from run.log that the run did not have the ranks it asked for.
set -euo pipefail
if [ "${1:-}" = "--version" ]; then echo "ignore_np.sh: a launcher that ignores -np"; exit 0; fi
while [ $# -gt 0 ] && [ "$1" != "-np" ]; do shift; done
[ $# -ge 2 ] || { echo "ignore_np.sh: no -np N in the command" >&2; exit 2; }
shift 2
exec "$@"
