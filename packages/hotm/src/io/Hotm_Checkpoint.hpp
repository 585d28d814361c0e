#pragma once
// Checkpoints: one HDF5 file per checkpoint, <run directory>/checkpoints/checkpoint_<step>.h5, with everything a
// run needs to continue (docs/restart.md). The file knows nothing of HOTM's physics: it holds
//   - global values (the clock, the step control, integrals, counters, the writers' positions), registered by
//     name in a RestartState by whoever owns them;
//   - entity sets (owned nodes, material points, surface nodes): per entity a global id and named columns of
//     `components` doubles, filled from the registries (NodalFields, PointFields) by the caller.
// Written collectively (each rank its hyperslab at an MPI_Exscan offset, as the field writer does) into a
// temporary file that is renamed when complete, so that a run killed at any moment leaves only whole
// checkpoints; the oldest beyond `keep` are removed. Read by global id, so a checkpoint restarts on any number
// of ranks.
#include <mpi.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/Hotm_Types.hpp"

namespace hotm {

// Global (rank-independent) state, registered by name. Every rank holds the same values (rank 0's are written).
class RestartState {
 public:
  void addDouble(const std::string& name, double* v);
  void addCount(const std::string& name, long long* v);
  void addDoubles(const std::string& name, std::vector<double>* v);  // length may change on load
  void addCounts(const std::string& name, std::vector<long long>* v);
  // Text state (a writer's index of what it wrote): saved and restored through callbacks.
  void addText(const std::string& name, std::function<std::string()> save, std::function<void(const std::string&)> load);

  struct Entry {
    std::string name;
    double* d = nullptr;
    long long* c = nullptr;
    std::vector<double>* dv = nullptr;
    std::vector<long long>* cv = nullptr;
    std::function<std::string()> saveText;
    std::function<void(const std::string&)> loadText;
  };
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  void check(const std::string& name) const;
  std::vector<Entry> entries_;
};

// One column of an entity set: `components` doubles per local entity.
struct CheckpointColumn {
  std::string name;
  int components = 1;
  std::function<void(std::vector<double>&)> save;        // fills count * components values
  std::function<void(const std::vector<double>&)> load;  // gets them back, in the local order
};

struct CheckpointSet {
  std::string name;  // "nodes", "material_points", "surface_nodes"
  std::size_t count = 0;
  const GO* globalIds = nullptr;
  std::vector<CheckpointColumn> columns;
};

// Attributes that identify the run: what a restart must not change (mesh fingerprint, counts) and what it reports.
struct CheckpointInfo {
  long long step = 0;
  double time = 0;
  int ranks = 1;
  std::string version, input;             // HOTM version; the input text the run used
  std::uint64_t meshFingerprint = 0;      // rank-count independent hash of the reference mesh
  long long nodes = 0, points = 0;        // global counts
};

// Collective. Writes <dir>/checkpoint_<step>.h5 atomically and keeps the newest `keep` checkpoints. Returns the
// path and the bytes written.
std::string writeCheckpoint(const std::string& dir, MPI_Comm comm, const CheckpointInfo& info, const RestartState& state,
                            const std::vector<CheckpointSet>& sets, int keep, std::uintmax_t* bytes = nullptr);

// The newest complete checkpoint in dir ("" if none). Any rank may call it.
std::string latestCheckpoint(const std::string& dir);

// Reads only the identifying attributes (any rank, independently).
CheckpointInfo readCheckpointInfo(const std::string& path);

// Collective. Restores the registered state and the sets' columns: every registered name must be in the file
// (else an Error naming it); every local entity's global id must be in the file's set.
void readCheckpoint(const std::string& path, MPI_Comm comm, const RestartState& state,
                    const std::vector<CheckpointSet>& sets);

// Order-independent 64-bit hash helpers for fingerprints (summed modulo 2^64 over entities).
std::uint64_t hashEntity(GO gid, const double* values, int n);

}  // namespace hotm
