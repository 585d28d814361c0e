#include "core/Hotm_Signals.hpp"

#include <csignal>

namespace hotm {

namespace {

volatile std::sig_atomic_t gStop = 0;        // the stopping signal's number, 0 if none
volatile std::sig_atomic_t gCheckpoint = 0;  // SIGUSR1 seen
bool gInstalled = false;
struct sigaction gOld[4];
// SIGUSR2 stops like SIGTERM: Open MPI's mpirun forwards it to the ranks at once (SIGTERM and SIGINT it delivers
// only after odls_base_sigkill_timeout, then kills; docs/restart.md).
const int kSignals[4] = {SIGTERM, SIGINT, SIGUSR1, SIGUSR2};

extern "C" void onSignal(int sig) {
  if (sig == SIGUSR1) {
    gCheckpoint = 1;
    return;
  }
  if (gStop != 0) {
    // Asked twice: the user wants out now.
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  gStop = sig;
}

}  // namespace

void installSignalHandlers() {
  if (gInstalled) return;
  gStop = 0;
  gCheckpoint = 0;
  for (int k = 0; k < 4; ++k) {
    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;  // MPI's and the file system's calls go on after the handler
    sigaction(kSignals[k], &sa, &gOld[k]);
  }
  gInstalled = true;
}

void restoreSignalHandlers() {
  if (!gInstalled) return;
  for (int k = 0; k < 4; ++k) sigaction(kSignals[k], &gOld[k], nullptr);
  gInstalled = false;
}

SignalRequest pollSignals(MPI_Comm comm, bool wallDue, int* signal, bool* checkpointWanted) {
  int local[3] = {static_cast<int>(gStop), static_cast<int>(gCheckpoint), wallDue ? 1 : 0}, global[3] = {0, 0, 0};
  gCheckpoint = 0;
  MPI_Allreduce(local, global, 3, MPI_INT, MPI_MAX, comm);
  if (signal) *signal = global[0];
  if (checkpointWanted) *checkpointWanted = global[1] != 0 || global[2] != 0;
  if (global[0] != 0) return SignalRequest::Stop;
  return global[1] || global[2] ? SignalRequest::Checkpoint : SignalRequest::None;
}

const char* signalName(int sig) {
  switch (sig) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGUSR1: return "SIGUSR1";
    case SIGUSR2: return "SIGUSR2";
    default: return "a signal";
  }
}

}  // namespace hotm
