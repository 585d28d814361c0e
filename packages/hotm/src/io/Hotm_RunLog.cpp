#include "io/Hotm_RunLog.hpp"

#include <filesystem>
#include <iostream>

#include "core/Hotm_Error.hpp"

namespace hotm {

void RunLog::line(const std::string& s) {
  if (!active_) return;
  if (!quiet_) std::cout << s << std::endl;
  if (file_.is_open()) {
    file_ << s << '\n' << std::flush;
    // Rank 0 only writes the log: a throw here would leave the other ranks waiting. Warn once and go on.
    if (!file_) {
      std::cerr << "hotm: warning: cannot append to run.log (is the disk full?); the console output goes on" << std::endl;
      file_.close();
      active_ = quiet_ ? false : active_;
    }
  } else {
    pending_.push_back(s);
  }
}

void RunLog::fileOnly(const std::string& s) {
  if (active_ && file_.is_open()) file_ << s << '\n' << std::flush;
}

void RunLog::attach(const std::string& path, bool append) {
  if (!active_) return;
  file_.open(path, append ? std::ios::app : std::ios::out);
  if (!file_) throw Error(ExitCode::Output, formatFileError("output", path, "cannot write the run log"));
  for (const auto& s : pending_) file_ << s << '\n';
  file_ << std::flush;
  pending_.clear();
}

void TimeHistory::open(const std::string& path, const std::vector<std::string>& columns) {
  out_.open(path);
  if (!out_) throw Error(ExitCode::Output, formatFileError("output", path, "cannot write the time history"));
  for (std::size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i];
  out_ << '\n';
  out_.precision(15);
}

void TimeHistory::row(const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) out_ << (i ? "," : "") << values[i];
  out_ << '\n' << std::flush;
  if (!out_) throw Error(ExitCode::Output, "output error: cannot append to time_history.csv (is the disk full?)");
}

long long TimeHistory::position() { return out_.is_open() ? static_cast<long long>(out_.tellp()) : 0; }

void TimeHistory::reopen(const std::string& path, long long position) {
  std::error_code ec;
  std::filesystem::resize_file(path, static_cast<std::uintmax_t>(position), ec);
  if (ec) throw Error(ExitCode::Output, formatFileError("output", path, "cannot continue the time history: " + ec.message()));
  out_.open(path, std::ios::app);
  if (!out_) throw Error(ExitCode::Output, formatFileError("output", path, "cannot write the time history"));
  out_.precision(15);
}

}  // namespace hotm
