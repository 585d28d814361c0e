#pragma once
// Errors a user can act on. Each names the file, the list path, the parameter, the problem and what is allowed,
// and carries the documented exit code of the driver (docs/input_reference.md, "Exit codes").
#include <stdexcept>
#include <sstream>
#include <string>
#include <vector>

namespace hotm {

// A number as messages print it: up to 10 significant digits, no trailing zeros.
inline std::string numberText(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

enum class ExitCode : int {
  Success = 0,
  Usage = 1,       // bad command line
  Input = 2,       // XML not readable or not valid: syntax, unknown/missing/wrong-typed/out-of-range parameter, unknown Type
  Mesh = 3,        // mesh file missing or corrupt, degenerate or inverted tetrahedra, geometry generation failed
  Plugin = 4,      // plugin library missing, not loadable, or registers nothing
  Output = 5,      // run directory exists (and Overwrite is false) or is not writable; HDF5 write failure
  Unstable = 6,    // run stopped: NaN, inverted volume, runaway temperature (last good output is kept)
  Interrupted = 7,  // run stopped by SIGTERM/SIGINT after a snapshot and a checkpoint (continue with --restart)
  Internal = 10    // a bug in HOTM: please report
};

// Where in the input a problem is: file and the path of nested lists, e.g. "HOTM -> Materials -> Ti64".
struct InputContext {
  std::string file;
  std::vector<std::string> path;
  InputContext child(const std::string& name) const {
    InputContext c = *this;
    c.path.push_back(name);
    return c;
  }
  std::string pathString() const;
  // Directory of the input file ("." if none): the base of relative file names in the input.
  std::string inputDirectory() const;
  // name resolved against inputDirectory() unless it is absolute.
  std::string resolve(const std::string& name) const;
};

class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

// Builds the standard message:
//   <kind> error in '<file>'
//     list:      HOTM -> Materials -> Ti64
//     parameter: Density
//     problem:   ...
//     allowed:   ...
class InputError : public Error {
 public:
  InputError(const InputContext& ctx, const std::string& parameter, const std::string& problem,
             const std::string& allowed, ExitCode code = ExitCode::Input);
};

// Message for errors tied to a file but not to a parameter (mesh files, plugin libraries, output directories).
std::string formatFileError(const std::string& kind, const std::string& file, const std::string& problem,
                            const std::string& hint = "");

}  // namespace hotm
