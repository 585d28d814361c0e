#include "io/Hotm_RunDirectory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include <filesystem>
#include <fstream>

namespace hotm {

namespace fs = std::filesystem;

namespace {

const char* kMarker = ".hotm_run";

fs::path stagingOf(const fs::path& p) { return p.parent_path() / ("." + p.filename().string() + ".hotm_new"); }

// a == b or a is a parent of b (both normalised).
bool containsPath(const fs::path& a, const fs::path& b) {
  auto ia = a.begin(), ib = b.begin();
  for (; ia != a.end(); ++ia, ++ib)
    if (ib == b.end() || *ia != *ib) return false;
  return true;
}

// Whether another process holds the lock of a run directory's marker (a running HOTM).
bool lockedByAnother(const fs::path& marker) {
  const int fd = ::open(marker.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool locked = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // releases the lock if we got it
  return locked;
}

Error outputError(const fs::path& p, const std::string& problem, const std::string& allowed = std::string()) {
  return Error(ExitCode::Output, formatFileError("output", p.string(), problem, allowed));
}

const char* kBusy = "another HOTM run is writing into it (its lock on " ;

}  // namespace

std::string normaliseRunDirectory(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(path), ec).lexically_normal();
  while (p.has_relative_path() && p.filename().empty()) p = p.parent_path();  // "out/" -> "out"
  if (!p.has_relative_path()) return p.string();                             // "/"
  // Resolve symlinks of the parent (two spellings of one directory must compare equal); the last component
  // itself is left as it is (a symlink there is refused by the check).
  fs::path parent = fs::weakly_canonical(p.parent_path(), ec);
  if (ec) parent = p.parent_path();
  return (parent / p.filename()).string();
}

void checkRunDirectory(const std::string& path, bool overwrite, const InputContext& ctx, const std::string& inputPath) {
  const std::string param = "Run Directory";
  if (path.empty()) throw InputError(ctx, param, "is empty", "a directory path", ExitCode::Output);
  std::error_code ec;
  const fs::path p = normaliseRunDirectory(path);
  const fs::path cwd = fs::weakly_canonical(fs::current_path(ec), ec);
  const std::string named = path == p.string() ? "'" + path + "'" : "'" + path + "' (" + p.string() + ")";
  if (containsPath(p, cwd))
    throw InputError(ctx, param,
                     "the run directory " + named + " is, or contains, the directory hotm runs in (" + cwd.string() +
                         "): replacing it would delete the files there",
                     "a new directory below or beside the current directory, e.g. 'hotm_run'", ExitCode::Output);
  if (!inputPath.empty()) {
    const fs::path in = fs::weakly_canonical(fs::absolute(inputPath, ec), ec);
    if (!ec && containsPath(p, in))
      throw InputError(ctx, param,
                       "the run directory " + named + " contains the input file (" + in.string() +
                           "): replacing it would delete the input",
                       "a directory that does not hold the input file, e.g. 'hotm_run' beside it", ExitCode::Output);
  }
  if (fs::is_symlink(p, ec))
    throw InputError(ctx, param, "'" + p.string() + "' is a symbolic link",
                     "the path of a directory itself, not of a link to one", ExitCode::Output);
  if (fs::exists(p, ec)) {
    if (!fs::is_directory(p, ec))
      throw InputError(ctx, param, "'" + p.string() + "' exists and is not a directory",
                       "a new directory path, or a previous HOTM run directory with \"Overwrite\" = true",
                       ExitCode::Output);
    if (!overwrite)
      throw InputError(ctx, param, "the run directory '" + p.string() + "' already exists",
                       "a new directory, or set <Parameter name=\"Overwrite\" type=\"bool\" value=\"true\"/> in "
                       "\"Output\" to replace a previous HOTM run",
                       ExitCode::Output);
    if (!fs::exists(p / kMarker, ec))
      throw InputError(ctx, param, "'" + p.string() + "' exists but was not made by HOTM (no " + kMarker +
                                       " marker): refusing to delete it even with \"Overwrite\" = true",
                       "a new directory, or a previous HOTM run directory", ExitCode::Output);
    if (lockedByAnother(p / kMarker))
      throw InputError(ctx, param, "'" + p.string() + "': " + kBusy + kMarker + " is held)",
                       "a different Run Directory, or wait until that run has ended", ExitCode::Output);
  }
  const fs::path s = stagingOf(p);
  if (fs::exists(s / kMarker, ec) && lockedByAnother(s / kMarker))
    throw InputError(ctx, param, "'" + p.string() + "': another HOTM run is starting in it (" + s.string() + " is locked)",
                     "a different Run Directory, or wait until that run has ended", ExitCode::Output);
  if (!fs::is_symlink(s, ec) && fs::exists(s, ec) && !fs::exists(s / kMarker, ec))
    throw InputError(ctx, param, "'" + s.string() + "', where HOTM writes a new run before it replaces '" + p.filename().string() +
                                     "', exists and was not made by HOTM",
                     "remove or rename '" + s.string() + "'", ExitCode::Output);
  // The nearest existing ancestor must be a writable directory.
  fs::path a = p.parent_path();
  while (!a.empty() && !fs::exists(a, ec)) a = a.parent_path();
  if (a.empty()) a = "/";
  if (!fs::is_directory(a, ec))
    throw InputError(ctx, param, "cannot create '" + p.string() + "': '" + a.string() + "' is not a directory",
                     "a path whose parent is a writable directory", ExitCode::Output);
  // access() says yes to root everywhere, and some file systems refuse writes whatever the mode bits say: try it,
  // with a scratch directory that is removed at once.
  std::string probe = (a / ".hotm_probe_XXXXXX").string();
  if (::mkdtemp(&probe[0]) == nullptr)
    throw InputError(ctx, param, "cannot create '" + p.string() + "': directory '" + a.string() + "' is not writable",
                     "a path inside a directory you can write to", ExitCode::Output);
  ::rmdir(probe.c_str());
}

void checkOutputName(const std::string& name, const InputContext& ctx) {
  const std::string allowed =
      "a plain name of letters, digits, '_', '-' and '.' (not starting with '.', at most 64 characters) that is "
      "not 'run', 'input', 'time_history', 'melt_pool_track' or 'checkpoint...' (files HOTM writes itself)";
  auto fail = [&](const std::string& problem) {
    throw InputError(InputContext{ctx.file, std::vector<std::string>(ctx.path.begin(), ctx.path.end() - 1)},
                     ctx.path.back(), problem, allowed);
  };
  if (name.empty()) fail("the output writer's name is empty; it becomes the name of its files");
  if (name.size() > 64) fail("the output writer's name has " + std::to_string(name.size()) + " characters; it becomes the name of its files");
  for (unsigned char ch : name)
    if (!(std::isalnum(ch) || ch == '_' || ch == '-' || ch == '.'))
      fail(std::string("the output writer's name has the character '") + (ch < 32 || ch > 126 ? std::string("?") : std::string(1, char(ch))) +
           "'; it becomes the name of its files in the run directory");
  if (name[0] == '.') fail("the output writer's name starts with '.'; it becomes the name of its files in the run directory");
  std::string lower;
  for (unsigned char ch : name) lower += static_cast<char>(std::tolower(ch));
  for (const char* r : {"run", "input", "time_history", "melt_pool_track"})
    if (lower == r) fail("the output writer's name '" + name + "' is that of a file HOTM writes itself (" + name + ".*)");
  if (lower.rfind("checkpoint", 0) == 0)
    fail("the output writer's name '" + name + "' is that of HOTM's checkpoint files");
}

std::string RunDirectory::stage(const std::string& path, bool overwrite) {
  std::error_code ec;
  const fs::path p = normaliseRunDirectory(path), s = stagingOf(p);
  final_ = p.string();
  overwrite_ = overwrite;
  if (fs::is_symlink(s, ec) || fs::exists(s, ec)) {
    // Left by a run that was killed (a run that ended removed it): ours to remove once nobody holds its lock.
    if (lockedByAnother(s / kMarker))
      throw outputError(p, "another HOTM run is starting in it (" + s.string() + " is locked)",
                        "a different Run Directory, or wait until that run has ended");
    if (!fs::is_symlink(s, ec) && !fs::exists(s / kMarker, ec))
      throw outputError(s, "exists and was not made by HOTM: refusing to remove it", "remove or rename it");
    fs::remove_all(s, ec);
    if (ec) throw outputError(s, "cannot remove what a killed run left: " + ec.message());
  }
  if (fs::exists(p, ec)) {
    if (!overwrite || !fs::exists(p / kMarker, ec))
      throw outputError(p, "the run directory appeared after the input was checked (another run with the same Run Directory?)");
    // Held until the swap: no other run may start into (or end in) the previous run meanwhile.
    oldLockFd_ = ::open((p / kMarker).c_str(), O_RDONLY | O_CLOEXEC);
    if (oldLockFd_ < 0 || ::flock(oldLockFd_, LOCK_EX | LOCK_NB) != 0)
      throw outputError(p, std::string(kBusy) + kMarker + " is held)", "a different Run Directory, or wait until that run has ended");
  }
  fs::create_directories(p.parent_path(), ec);
  const bool made = !ec && fs::create_directory(s, ec);
  if (ec || !made)
    throw outputError(s, ec ? "cannot create the new run directory: " + ec.message()
                            : std::string("appeared meanwhile (another run with the same Run Directory?)"));
  staging_ = s.string();
  lockFd_ = ::open((s / kMarker).c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (lockFd_ < 0 || ::flock(lockFd_, LOCK_EX | LOCK_NB) != 0)
    throw outputError(s, "cannot create and lock the marker " + std::string(kMarker));
  const std::string text = "This directory was written by HOTM (process " + std::to_string(::getpid()) +
                           "); \"Overwrite\" = true may replace it. A running HOTM holds a lock on this file.\n";
  if (::write(lockFd_, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
    throw outputError(s, "cannot write in the new run directory");
  return staging_;
}

std::string RunDirectory::adopt(const std::string& path) {
  std::error_code ec;
  const fs::path p = normaliseRunDirectory(path);
  if (!fs::is_directory(p, ec) || !fs::exists(p / kMarker, ec))
    throw outputError(p, "is not a HOTM run directory (no " + std::string(kMarker) + " marker)", "the directory of an earlier HOTM run");
  lockFd_ = ::open((p / kMarker).c_str(), O_RDWR | O_CLOEXEC);
  if (lockFd_ < 0 || ::flock(lockFd_, LOCK_EX | LOCK_NB) != 0)
    throw outputError(p, std::string(kBusy) + kMarker + " is held)", "wait until that run has ended");
  final_ = p.string();
  committed_ = true;  // nothing to swap; staging_ stays empty, so the destructor only releases the lock
  return final_;
}

void RunDirectory::commit() {
  if (committed_ || staging_.empty()) return;
  const fs::path p = final_, s = staging_;
  std::error_code ec;
  if (fs::exists(p, ec)) {
    // Exchange the two atomically: at every moment the run directory holds one whole run.
    if (::renameat2(AT_FDCWD, s.c_str(), AT_FDCWD, p.c_str(), RENAME_EXCHANGE) != 0) {
      if (errno != EINVAL && errno != ENOSYS)
        throw outputError(p, std::string("cannot swap in the new run: ") + std::strerror(errno));
      // A file system without the exchange: previous run aside, new run in, previous run removed.
      const fs::path old = p.parent_path() / ("." + p.filename().string() + ".hotm_old");
      fs::remove_all(old, ec);
      fs::rename(p, old, ec);
      if (ec) throw outputError(p, "cannot move the previous run aside: " + ec.message());
      fs::rename(s, p, ec);
      if (ec) {
        std::error_code ec2;
        fs::rename(old, p, ec2);
        throw outputError(p, "cannot move the new run in: " + ec.message());
      }
      fs::remove_all(old, ec);
    } else {
      fs::remove_all(s, ec);  // now the previous run
    }
    if (oldLockFd_ >= 0) ::close(oldLockFd_);
    oldLockFd_ = -1;
  } else if (::renameat2(AT_FDCWD, s.c_str(), AT_FDCWD, p.c_str(), RENAME_NOREPLACE) != 0) {
    if ((errno == EINVAL || errno == ENOSYS) && !fs::exists(p, ec)) {
      fs::rename(s, p, ec);
      if (ec) throw outputError(p, "cannot move the new run in: " + ec.message());
    } else {
      throw outputError(p, std::string("cannot move the new run in: ") + std::strerror(errno));
    }
  }
  committed_ = true;
  // The writers keep the path they opened with: make it lead to the run until the run ends.
  fs::create_directory_symlink(p.filename(), s, ec);
  if (ec) throw outputError(s, "cannot link the new run directory: " + ec.message());
}

RunDirectory::~RunDirectory() {
  std::error_code ec;
  if (!staging_.empty()) {
    if (!committed_) fs::remove_all(staging_, ec);  // ours: the previous run stays as it was
    else if (fs::is_symlink(staging_, ec)) fs::remove(staging_, ec);
  }
  if (lockFd_ >= 0) ::close(lockFd_);
  if (oldLockFd_ >= 0) ::close(oldLockFd_);
}

}  // namespace hotm
