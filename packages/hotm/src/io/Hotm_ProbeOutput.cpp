// Output Type "Probes": the temperature field sampled at points fixed in space (a list of points and/or a
// uniformly sampled line), written by rank 0 to <name>.csv, one row per probe and output time. Values come from
// the LME interpolant (analysis/Hotm_Probes), not from the nearest node: nodal values are LME coefficients. Probes
// on a surface are clamped onto the body; the simulation rejects probes outside every body before any output.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "core/Hotm_Limits.hpp"
#include "boundary/Hotm_ScanPath.hpp"
#include "io/Hotm_Output.hpp"

namespace hotm {
namespace {

class ProbeOutput : public Output {
 public:
  static ParameterSchema schema() {
    ParameterSchema s("Field values at probe points fixed in space, in <name>.csv (columns step, time_s, probe, "
                      "x_m, y_m, z_m, temperature_K). A probe inside a body gets the LME field there; one on its "
                      "surface, or up to 0.25 h outside it (h: the local point spacing; a curved surface is meshed by "
                      "facets inside it), is clamped onto the body and gets the surface value; a probe farther "
                      "outside every body is an input error.");
    s.addInt("Step Interval", 0, "Write every this many steps (0: not by steps). The initial and final states are "
             "always written.").atLeast(0);
    s.addDouble("Time Interval", 0.0, "Write whenever simulated time has advanced by this much since the last "
                "output (0: not by time).", "s").nonNegative();
    s.addDoubleArray("Points", "Probe points {x0, y0, z0, x1, y1, z1, ...}.", "m");
    exactlyThreeEntries(s.addDoubleArray("Line Start", "First point {x, y, z} of a line of probes.", "m"));
    exactlyThreeEntries(s.addDoubleArray("Line End", "Last point {x, y, z} of the line of probes.", "m"));
    s.addInt("Line Points", "Number of probes on the line, uniformly spaced, ends included.").atLeast(2);
    return s;
  }

  explicit ProbeOutput(const Teuchos::ParameterList& p)
      : stepInterval_(p.get<int>("Step Interval")), timeInterval_(p.get<double>("Time Interval")) {
    if (p.isParameter("Points")) {
      points_ = p.get<Teuchos::Array<double>>("Points").toVector();
      if (points_.empty() || points_.size() % 3 != 0)
        throw std::invalid_argument("'Points' has " + std::to_string(points_.size()) +
                                    " entries: give 3 per probe {x, y, z}, at least one probe");
    }
    const bool a = p.isParameter("Line Start"), b = p.isParameter("Line End"), c = p.isParameter("Line Points");
    if ((a || b || c) && !(a && b && c))
      throw std::invalid_argument("a line of probes needs all of 'Line Start', 'Line End' and 'Line Points'");
    if (a) {
      const Vec3 s = vec3Parameter(p, "Line Start"), e = vec3Parameter(p, "Line End");
      const int n = p.get<int>("Line Points");
      // Each probe is an LME evaluation per output and a CSV column: 1e6 is beyond any useful line.
      const std::string tooMany = allocationProblem("Line Points", n, 1e6, 3 * sizeof(double) + 64, "probes");
      if (!tooMany.empty())
        throw ParameterError("Line Points", tooMany.substr(tooMany.find("= ") + 2),
                             "an int in [2, 1000000] whose probes fit in the available memory");
      for (int k = 0; k < n; ++k)
        for (int j = 0; j < 3; ++j) points_.push_back(s[j] + (e[j] - s[j]) * double(k) / double(n - 1));
    }
    if (points_.empty()) throw std::invalid_argument("no probes: give 'Points' or a line ('Line Start', 'Line End', 'Line Points')");
    for (double v : points_)
      if (!std::isfinite(v)) throw std::invalid_argument("a probe coordinate is not a finite number");
  }

  int stepInterval() const override { return stepInterval_; }
  double timeInterval() const override { return timeInterval_; }
  std::vector<double> probePoints() const override { return points_; }

  void open(const std::string& runDirectory, const std::string& name, MPI_Comm comm) override {
    MPI_Comm_rank(comm, &rank_);
    file_ = name + ".csv";
    path_ = runDirectory + "/" + file_;
    std::string err;
    if (rank_ == 0) {
      out_.open(path_);
      out_ << "step,time_s,probe,x_m,y_m,z_m,temperature_K\n";
      if (!out_.flush()) err = "output error: cannot write " + path_;
    }
    int bad = err.empty() ? 0 : 1, any = 0;
    MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, comm);
    if (any) throw Error(ExitCode::Output, err.empty() ? "output error: cannot write " + path_ + " (on rank 0)" : err);
  }

  void write(const Snapshot& s) override {
    if (rank_ != 0) return;
    for (const auto& set : s.sets) {
      if (set.name != "probes") continue;
      const double* T = nullptr;
      for (const auto& f : set.fields)
        if (f.name == "temperature") T = f.data;
      std::ostringstream os;
      os << std::setprecision(17);
      for (std::size_t k = 0; k < set.count; ++k)
        os << s.step << ',' << s.time << ',' << k << ',' << set.position[3 * k] << ',' << set.position[3 * k + 1] << ','
           << set.position[3 * k + 2] << ',' << (T ? T[k] : std::nan("")) << '\n';
      out_ << os.str();
      // Flushed at every output: a run that stops keeps its probes up to the last good output.
      if (!out_.flush()) throw Error(ExitCode::Output, "output error: cannot write " + path_);
    }
  }

  void close() override {
    if (out_.is_open()) out_.close();
  }

  // The CSV's length in bytes (rank 0): a restart cuts the file there and appends.
  std::string restartState() const override {
    return rank_ == 0 && out_.is_open() ? std::to_string(static_cast<long long>(out_.tellp())) : "0";
  }

  void reopen(const std::string& runDirectory, const std::string& name, MPI_Comm comm, const std::string& state) override {
    MPI_Comm_rank(comm, &rank_);
    file_ = name + ".csv";
    path_ = runDirectory + "/" + file_;
    std::string err;
    if (rank_ == 0) {
      std::error_code ec;
      std::filesystem::resize_file(path_, std::stoull(state.empty() ? "0" : state), ec);
      if (ec) err = "output error: cannot continue " + path_ + ": " + ec.message();
      out_.open(path_, std::ios::app);
      if (!out_) err = "output error: cannot write " + path_;
    }
    int bad = err.empty() ? 0 : 1, any = 0;
    MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, comm);
    if (any) throw Error(ExitCode::Output, err.empty() ? "output error: cannot write " + path_ + " (on rank 0)" : err);
  }
  std::vector<std::string> files() const override { return {file_}; }

 private:
  int stepInterval_;
  double timeInterval_;
  std::vector<double> points_;
  int rank_ = 0;
  std::string file_, path_;
  mutable std::ofstream out_;  // mutable: restartState() asks it for its position
};

}  // namespace

HOTM_REGISTER(Output, ProbeOutput, "Probes")

}  // namespace hotm
