#pragma once
// Field writers: the named sublists of "Output" (Type "XDMF", ...). The run loop hands them snapshots of the
// owned nodes and owned material points of each rank; writers are collective over the communicator.
#include <mpi.h>

#include <string>
#include <vector>

#include "core/Hotm_Registry.hpp"

namespace hotm {

struct FieldView {
  std::string name;
  int components = 1;          // 1 (scalar), 3 (vector) or 9 (tensor, row-major)
  const double* data = nullptr;  // components values per owned entry
};

struct PointSetView {
  std::string name;                       // "nodes" or "material_points"
  std::size_t count = 0;                  // owned entries on this rank
  const long long* globalIds = nullptr;   // global id of each owned entry
  const double* position = nullptr;       // 3 per entry (m)
  std::vector<FieldView> fields;
};

struct Snapshot {
  long long step = 0;
  double time = 0;  // s
  std::vector<PointSetView> sets;
};

class Output {
 public:
  virtual ~Output() = default;
  // Step and time intervals read from the writer's own sublist; 0 disables the criterion.
  virtual int stepInterval() const = 0;
  virtual double timeInterval() const = 0;
  // runDirectory exists and is writable; name is the writer's sublist name (used as the file stem).
  virtual void open(const std::string& runDirectory, const std::string& name, MPI_Comm comm) = 0;
  virtual void write(const Snapshot& s) = 0;
  virtual void close() = 0;
  // Files written so far, relative to the run directory (for the summary).
  virtual std::vector<std::string> files() const = 0;
  // Points (3 per point, m, fixed in space) at which the writer wants the fields sampled: the run loop then adds
  // a set "probes" (all entries on rank 0) with the LME-interpolated fields to the writer's snapshots.
  virtual std::vector<double> probePoints() const { return {}; }
  // Restart (io/Hotm_Checkpoint): what the writer has written so far, as text kept in each checkpoint (rank 0's
  // is kept); reopen() continues into the same files after a restart from that state, dropping whatever was
  // written after it. A writer without restart support refuses the restart.
  virtual std::string restartState() const { return ""; }
  virtual void reopen(const std::string& runDirectory, const std::string& name, MPI_Comm comm, const std::string& state);
};

template <>
Registry<Output>& Registry<Output>::instance();

}  // namespace hotm
