#pragma once
// Time per named phase of a run (setup, geometry, partition, step, output...), for the summary. Wall-clock time,
// or with the environment variable HOTM_PHASE_CLOCK=cpu the calling thread's CPU time (benchmarks on a machine
// shared with other jobs, where wall time counts their share too).
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <string>
#include <vector>

namespace hotm {

class PhaseTimer {
 public:
  // Seconds on the phase clock (wall or thread CPU time, see above).
  static double now() {
    static const bool cpu = [] {
      const char* e = std::getenv("HOTM_PHASE_CLOCK");
      return e != nullptr && std::strcmp(e, "cpu") == 0;
    }();
    timespec ts;
    clock_gettime(cpu ? CLOCK_THREAD_CPUTIME_ID : CLOCK_MONOTONIC, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
  static const char* clockName() {
    const char* e = std::getenv("HOTM_PHASE_CLOCK");
    return e != nullptr && std::strcmp(e, "cpu") == 0 ? "thread CPU time" : "wall time";
  }
  class Scope {
   public:
    Scope(PhaseTimer& t, const std::string& name) : t_(t), name_(name), start_(now()) {}
    ~Scope() { t_.add(name_, now() - start_); }

   private:
    PhaseTimer& t_;
    std::string name_;
    double start_;
  };
  void add(const std::string& name, double seconds) {
    if (!totals_.count(name)) order_.push_back(name);
    totals_[name] += seconds;
  }
  const std::vector<std::string>& names() const { return order_; }
  double total(const std::string& name) const { return totals_.count(name) ? totals_.at(name) : 0.0; }

 private:
  std::map<std::string, double> totals_;
  std::vector<std::string> order_;
};

}  // namespace hotm
