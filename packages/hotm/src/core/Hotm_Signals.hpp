#pragma once
// SIGTERM, SIGINT and SIGUSR1 during a run. The handler only sets a flag; the run loop polls the flags once per
// step on all ranks together (one reduction), so that every rank finishes the same step and then acts:
//   SIGTERM, SIGINT, SIGUSR2: write a snapshot and a checkpoint, log "interrupted at step N ...", exit with
//                    ExitCode::Interrupted (a second SIGINT/SIGTERM while that is under way kills at once);
//   SIGUSR1:         write a checkpoint and go on.
// Open MPI's mpirun forwards SIGUSR1 and SIGUSR2 to the ranks at once; SIGTERM and SIGINT it passes on only after
// odls_base_sigkill_timeout seconds and kills the ranks as long again later (docs/restart.md). A signal sent to
// one rank only is seen by all at the next poll.
#include <mpi.h>

namespace hotm {

enum class SignalRequest { None = 0, Checkpoint = 1, Stop = 2 };

// Installs the handlers (idempotent). The previous dispositions come back with restoreSignalHandlers().
void installSignalHandlers();
void restoreSignalHandlers();

// Collective: what any rank was asked since the last poll (Stop wins over Checkpoint); `signal` gets the number
// of the stopping signal. wallDue: this rank's wish for a checkpoint (wall-time interval), combined too.
SignalRequest pollSignals(MPI_Comm comm, bool wallDue, int* signal, bool* checkpointWanted);

// "SIGTERM", "SIGINT", ...
const char* signalName(int sig);

}  // namespace hotm
