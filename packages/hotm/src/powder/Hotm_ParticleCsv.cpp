#include "powder/Hotm_ParticleCsv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace hotm::powder {

const char* const kParticleCsvColumns[11] = {"id", "sphere", "x_m", "y_m", "z_m", "radius_m", "inner_radius_m",
                                             "qw", "qx", "qy", "qz"};

namespace {

std::string joinedHeader() {
  std::string h;
  for (int c = 0; c < 11; ++c) h += (c ? "," : "") + std::string(kParticleCsvColumns[c]);
  return h;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::string placed(long line, int column, const std::string& name, const std::string& problem) {
  std::string w;
  if (line > 0) w = "line " + std::to_string(line);
  if (column > 0) w += ", column " + std::to_string(column) + " (" + name + ")";
  return w.empty() ? problem : w + ": " + problem;
}

}  // namespace

ParticleCsvError::ParticleCsvError(const std::string& f, long l, int c, const std::string& name, const std::string& p,
                                   const std::string& a)
    : Error(ExitCode::Input, formatFileError("particles file", f, placed(l, c, name, p), a)),
      file(f), columnName(name), problem(p), allowed(a), line(l), column(c) {}

std::string ParticleCsvError::where() const { return placed(line, column, columnName, problem); }

ParticleBed readParticleCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParticleCsvError(path, 0, 0, "", "cannot be opened (it does not exist or is not readable)",
                                  "a particle CSV file (" + joinedHeader() + ")");
  ParticleBed bed;
  std::set<std::int64_t> seen;
  std::string raw;
  long lineNo = 0;
  bool header = false;
  while (std::getline(in, raw)) {
    ++lineNo;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(trim(cell));
    if (!line.empty() && line.back() == ',') cells.push_back("");
    if (!header) {
      std::string got;
      for (std::size_t c = 0; c < cells.size(); ++c) got += (c ? "," : "") + cells[c];
      if (got != joinedHeader())
        throw ParticleCsvError(path, lineNo, 0, "", "the header is '" + got + "'", "the header line " + joinedHeader());
      header = true;
      continue;
    }
    if (cells.size() != 11)
      throw ParticleCsvError(path, lineNo, 0, "", "the row has " + std::to_string(cells.size()) + " values",
                             "11 comma-separated values: " + joinedHeader());
    auto fail = [&](int c, const std::string& problem, const std::string& allowed) {
      throw ParticleCsvError(path, lineNo, c + 1, kParticleCsvColumns[c], problem, allowed);
    };
    auto integer = [&](int c) {
      const std::string& t = cells[c];
      char* end = nullptr;
      errno = 0;
      const long long v = std::strtoll(t.c_str(), &end, 10);
      if (t.empty() || *end != '\0' || errno == ERANGE) fail(c, "'" + t + "' is not an integer", "an integer");
      return static_cast<std::int64_t>(v);
    };
    auto number = [&](int c, const std::string& unit) {
      const std::string& t = cells[c];
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (t.empty() || *end != '\0') fail(c, "'" + t + "' is not a number", "a decimal number in " + unit + ", e.g. 1.5e-05");
      if (!std::isfinite(v)) fail(c, "'" + t + "' is not finite", "a finite number in " + unit);
      return v;
    };
    const std::int64_t id = integer(0);
    const std::int64_t sphere = integer(1);
    Sphere s;
    for (int k = 0; k < 3; ++k) s.center[k] = number(2 + k, "m");
    s.radius = number(5, "m");
    s.innerRadius = number(6, "m");
    std::array<double, 4> q;
    for (int k = 0; k < 4; ++k) q[k] = number(7 + k, "-");
    if (!(s.radius > 0)) fail(5, "radius " + cells[5] + " m is not positive", "a radius > 0 (m)");
    if (!(s.innerRadius >= 0) || !(s.innerRadius < s.radius))
      fail(6, "inner radius " + cells[6] + " m is not in [0, radius = " + cells[5] + " m)",
           "0 for a solid sphere, 0 < inner radius < radius for a hollow one (m)");
    const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (std::abs(qn - 1.0) > 1e-6)
      fail(7, "the quaternion (" + cells[7] + ", " + cells[8] + ", " + cells[9] + ", " + cells[10] + ") has norm " +
                  std::to_string(qn), "a unit quaternion (qw, qx, qy, qz), norm 1 within 1e-6");
    const bool continues = !bed.particles.empty() && bed.particles.back().id == id;
    if (continues) {
      Particle& p = bed.particles.back();
      if (sphere != std::int64_t(p.spheres.size()))
        fail(1, "sphere " + std::to_string(sphere) + " of particle " + std::to_string(id) + " follows sphere " +
                    std::to_string(p.spheres.size() - 1), "the spheres of a particle numbered 0, 1, 2, ... on consecutive rows");
      for (int k = 0; k < 4; ++k)
        if (q[k] != p.orientation[k])
          fail(7 + k, "the orientation differs from that on the particle's sphere 0",
               "the same quaternion on every sphere of a particle");
      p.spheres.push_back(s);
    } else {
      if (seen.count(id))
        fail(0, "particle id " + std::to_string(id) + " appears again after other particles",
             "each particle's rows consecutive, each id once");
      if (sphere != 0)
        fail(1, "particle " + std::to_string(id) + " starts with sphere " + std::to_string(sphere),
             "the spheres of a particle numbered 0, 1, 2, ... on consecutive rows");
      seen.insert(id);
      Particle p;
      p.id = id;
      p.spheres.push_back(s);
      p.orientation = q;
      bed.particles.push_back(std::move(p));
    }
  }
  if (!header) throw ParticleCsvError(path, 0, 0, "", "the file has no header line", "the header line " + joinedHeader());
  if (bed.particles.empty())
    throw ParticleCsvError(path, 0, 0, "", "the file holds no particles", "at least one row after the header");
  for (Particle& p : bed.particles) {  // the file does not say what made a clump: Clump, Hollow or Sphere
    bool hollow = false;
    for (const Sphere& sp : p.spheres) hollow = hollow || sp.innerRadius > 0;
    p.kind = p.spheres.size() > 1 ? ParticleKind::Clump : hollow ? ParticleKind::Hollow : ParticleKind::Sphere;
  }
  return bed;
}

}  // namespace hotm::powder
