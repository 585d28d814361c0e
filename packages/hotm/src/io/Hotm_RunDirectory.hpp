#pragma once
// The run directory: every run writes into its own directory (fields, run.log, time_history.csv, a copy of
// the input). What a user can rely on (docs/exit_codes.md):
//  - the path is normalised first ("out/", "out/.", "./out" and a symlinked parent are one directory);
//  - a directory that is, or contains, the directory hotm runs in or the input file is refused;
//  - an existing directory is never reused unless the input says "Overwrite" = true, and even then only a
//    directory HOTM created (it holds the marker .hotm_run) is replaced, never a user's own files;
//  - a previous run is not touched until the new run has passed every check and written its first output into
//    a new directory beside it (<parent>/.<name>.hotm_new); then the two are swapped (atomically where the file
//    system can) and the previous run is removed. A run that fails earlier leaves the previous one as it was;
//  - the marker is locked (flock) for the whole run, so a second run into the same directory stops at once
//    (exit 5). The lock goes with the process, so a killed run leaves no stale lock.
#include <string>

#include "core/Hotm_Error.hpp"

namespace hotm {

// Absolute, lexically normal, no trailing separator, symlinks of the existing part resolved.
std::string normaliseRunDirectory(const std::string& path);

// Checks, on the calling rank, that `path` can be created (or replaced); throws InputError(ExitCode::Output)
// naming the Output list parameter otherwise. inputPath: the XML input (the run directory may not contain it).
// Creates nothing.
void checkRunDirectory(const std::string& path, bool overwrite, const InputContext& ctx,
                       const std::string& inputPath = std::string());

// A name that becomes a file name in the run directory (an output writer's sublist name): a plain name
// (letters, digits, '_', '-', '.', not starting with '.', at most 64 characters) whose files cannot be any
// HOTM writes itself (run.log, input.xml, time_history.csv, melt_pool_track.csv, checkpoints, the marker).
// Throws InputError(ExitCode::Input) with ctx (the writer's list) otherwise.
void checkOutputName(const std::string& name, const InputContext& ctx);

// The run directory during a run (rank 0 only). stage() locks and creates the new directory beside the target
// and returns the path the run writes through; that path stays valid after commit() (it becomes a symlink to
// the final directory until the run ends). commit() swaps the new directory in. Destroyed before commit(), it
// removes the new directory and leaves any previous run as it was.
class RunDirectory {
 public:
  RunDirectory() = default;
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;
  ~RunDirectory();

  std::string stage(const std::string& path, bool overwrite);  // throws Error(ExitCode::Output)
  // For a run that continues in an existing HOTM run directory (a restart): locks its marker (exit 5 if another
  // run holds it or the directory is not HOTM's) and returns its path; nothing is staged or swapped.
  std::string adopt(const std::string& path);
  void commit();                                               // throws Error(ExitCode::Output)
  bool committed() const { return committed_; }
  const std::string& finalPath() const { return final_; }
  const std::string& writePath() const { return staging_; }

 private:
  std::string final_, staging_;
  bool committed_ = false, overwrite_ = false;
  int lockFd_ = -1, oldLockFd_ = -1;
};

}  // namespace hotm
