#pragma once
// Rank 0's console output, mirrored into <run directory>/run.log once the directory exists (lines printed
// before that are kept and written first).
#include <fstream>
#include <string>
#include <vector>

namespace hotm {

class RunLog {
 public:
  explicit RunLog(bool active) : active_(active) {}
  void line(const std::string& s);
  void fileOnly(const std::string& s);  // into run.log only (if attached)
  void attach(const std::string& path, bool append = false);  // start mirroring into the file
  void setQuiet(bool q) { quiet_ = q; }

 private:
  bool active_, quiet_ = false;
  std::vector<std::string> pending_;
  std::ofstream file_;
};

// CSV of global quantities, one row per recorded step (rank 0 writes).
class TimeHistory {
 public:
  void open(const std::string& path, const std::vector<std::string>& columns);
  void row(const std::vector<double>& values);
  // Restart: the file's length now, and continuing a file cut back to such a length (header kept).
  long long position();
  void reopen(const std::string& path, long long position);

 private:
  std::ofstream out_;
};

}  // namespace hotm
