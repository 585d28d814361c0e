#include "core/Hotm_Format.hpp"
#include "boundary/Hotm_ScanPath.hpp"
#include "core/Hotm_Limits.hpp"

#include <Teuchos_Array.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hotm {

ParamSpec& exactlyThreeEntries(ParamSpec& spec) {
  const std::string name = spec.name;
  spec.lengthAtLeast(3);
  spec.check = [name](const Teuchos::ParameterList& l) -> std::string {
    const auto n = l.get<Teuchos::Array<double>>(name).size();
    return n == 3 ? "" : "has " + std::to_string(n) + " entries, give exactly 3: {x, y, z}";
  };
  return spec;
}

Vec3 vec3Parameter(const Teuchos::ParameterList& p, const std::string& name) {
  const auto& a = p.get<Teuchos::Array<double>>(name);
  if (a.size() != 3) throw std::invalid_argument("'" + name + "' must have exactly 3 entries {x, y, z}");
  return {a[0], a[1], a[2]};
}

namespace {

std::string num(double v) { return formatNumber(v, 12); }

template <class T>
T required(const Teuchos::ParameterList& p, const std::string& name, const std::string& type) {
  if (!p.isParameter(name))
    throw std::invalid_argument("'" + name + "' is required when 'Path Type' is '" + type + "'");
  return p.get<T>(name);
}

}  // namespace

void ScanPath::addSchema(ParameterSchema& s) {
  s.addString("Path Type", "Polyline",
              "How the scan path is given: 'Polyline' (Path Points, Path Speeds, Path Laser On), 'Hatching' (the "
              "Hatch parameters), 'CSV File' (Path File) or 'Stationary' (one Path Points point, on for Dwell "
              "Time). Before Path Start Time and after the path's last segment the laser is off.")
      .oneOf({"Polyline", "Hatching", "CSV File", "Stationary"});
  s.addDouble("Dwell Time", "Stationary: how long the beam stays on at the point.", "s").positive();
  s.addDouble("Path Start Time", 0.0, "Time at which the beam leaves the first point of the path.", "s");

  s.addDoubleArray("Path Points", "Polyline: waypoints {x0, y0, z0, x1, y1, z1, ...}, at least 2, consecutive "
                   "points distinct. Stationary: the beam's point {x, y, z}.", "m");
  s.addDoubleArray("Path Speeds", "Polyline: beam speed along each segment, one per segment (number of points - 1).",
                   "m/s")
      .positive();
  s.addDoubleArray("Path Laser On", "Polyline: 1 if the laser is on along the segment, 0 if it is off (a jump), one "
                   "per segment. Absent: on along every segment.", "-")
      .atLeast(0)
      .atMost(1);

  exactlyThreeEntries(s.addDoubleArray("Hatch Start", "Hatching: first point of the first hatch {x, y, z}; all "
                                       "hatches lie in the plane z = const through it.", "m"));
  s.addDouble("Hatch Length", "Hatching: length of each hatch.", "m").positive();
  s.addDouble("Hatch Spacing", "Hatching: distance between neighbouring hatches; hatch k starts k * spacing to the "
              "left of the first (the hatch direction turned by +90 degrees about +z).", "m")
      .positive();
  s.addInt("Hatch Count", "Hatching: number of hatches.").atLeast(1);
  s.addDouble("Hatch Angle", 0.0, "Hatching: direction of the first hatch in the x-y plane, counter-clockwise from "
              "+x.", "deg");
  s.addDouble("Hatch Speed", "Hatching: beam speed along the hatches (laser on).", "m/s").positive();
  s.addDouble("Hatch Jump Speed", "Hatching: beam speed of the laser-off jumps from the end of one hatch to the "
              "start of the next.", "m/s")
      .positive();
  s.addBool("Hatch Bidirectional", true, "Hatching: true = every other hatch runs backwards (meander, the jump is "
            "one spacing long); false = every hatch runs in the Hatch Angle direction (the jump goes back diagonally).");

  s.addString("Path File", "CSV File: the scan path file, absolute or relative to the directory of the XML input file. One waypoint per row 'x,y,z,speed,laser_on' (m, m/s, 0 or 1); the speed and "
              "laser state of a row apply to the move from the previous waypoint to this one (as a G1 line in "
              "G-code), so the first row's are not used and may be empty. Blank lines, lines starting with '#' and "
              "a header line of column names are skipped.")
      .nonEmpty();
}

ScanPath::ScanPath(const Teuchos::ParameterList& p, const std::string& baseDirectory) {
  const std::string type = p.get<std::string>("Path Type");
  const double t0 = p.get<double>("Path Start Time");
  if (type == "Polyline") {
    const auto points = required<Teuchos::Array<double>>(p, "Path Points", type).toVector();
    const auto speeds = required<Teuchos::Array<double>>(p, "Path Speeds", type).toVector();
    std::vector<bool> on(points.size() / 3 > 0 ? points.size() / 3 - 1 : 0, true);
    if (p.isParameter("Path Laser On")) {  // its length is checked with the others by the waypoint constructor
      const std::vector<double> flags = p.get<Teuchos::Array<double>>("Path Laser On").toVector();
      on.assign(flags.size(), true);
      for (std::size_t k = 0; k < flags.size(); ++k) {
        if (flags[k] != 0 && flags[k] != 1)
          throw std::invalid_argument("'Path Laser On' entry " + std::to_string(k) + " is " + num(flags[k]) +
                                      ": use 0 (laser off) or 1 (laser on)");
        on[k] = flags[k] == 1;
      }
    }
    *this = ScanPath(points, speeds, on, t0);
  } else if (type == "Hatching") {
    Hatching h;
    required<Teuchos::Array<double>>(p, "Hatch Start", type);
    h.start = vec3Parameter(p, "Hatch Start");
    h.length = required<double>(p, "Hatch Length", type);
    h.spacing = required<double>(p, "Hatch Spacing", type);
    h.count = required<int>(p, "Hatch Count", type);
    // A layer of a PBF part has hundreds of hatches; 1e6 is a generous bound (each takes ~256 bytes of moves).
    const std::string tooMany = allocationProblem("Hatch Count", h.count, 1e6, 256, "hatches");
    if (!tooMany.empty())
      throw ParameterError("Hatch Count", tooMany.substr(tooMany.find("= ") + 2),
                           "an int in [1, 1000000] whose hatches fit in the available memory");
    h.angleDegrees = p.get<double>("Hatch Angle");
    h.speed = required<double>(p, "Hatch Speed", type);
    h.jumpSpeed = required<double>(p, "Hatch Jump Speed", type);
    h.bidirectional = p.get<bool>("Hatch Bidirectional");
    *this = hatching(h, t0);
  } else if (type == "Stationary") {
    const auto point = required<Teuchos::Array<double>>(p, "Path Points", type).toVector();
    if (point.size() != 3)
      throw std::invalid_argument("'Path Points' has " + std::to_string(point.size()) + " entries: a Stationary "
                                  "path takes exactly one point {x, y, z}");
    for (double x : point)
      if (!std::isfinite(x)) throw std::invalid_argument("'Path Points' has an entry that is not a finite number");
    if (!std::isfinite(t0)) throw std::invalid_argument("'Path Start Time' is not a finite number");
    Segment g;
    for (int c = 0; c < 3; ++c) g.start[c] = g.end[c] = point[c];
    g.speed = 0;  // the one segment of zero length and speed: beamAt() interpolates in time, so it stays put
    g.startTime = t0;
    g.endTime = t0 + required<double>(p, "Dwell Time", type);
    segments_ = {g};
  } else if (type == "CSV File") {
    const std::string name = required<std::string>(p, "Path File", type);
    *this = readCsv(name.empty() || name[0] == '/' ? name : baseDirectory + "/" + name, t0);
  } else {
    throw std::invalid_argument("'Path Type' '" + type + "' is not one of 'Polyline', 'Hatching', 'CSV File', 'Stationary'");
  }
}

ScanPath::ScanPath(const std::vector<double>& points, const std::vector<double>& speeds,
                   const std::vector<bool>& laserOn, double startTime) {
  if (points.size() % 3 != 0 || points.size() < 6)
    throw std::invalid_argument("'Path Points' has " + std::to_string(points.size()) + " entries: give 3 per point "
                                "{x, y, z} and at least 2 points");
  const std::size_t nSeg = points.size() / 3 - 1;
  if (speeds.size() != nSeg)
    throw std::invalid_argument("'Path Speeds' has " + std::to_string(speeds.size()) + " entries but 'Path Points' "
                                "defines " + std::to_string(nSeg) + " segments: give one speed per segment");
  if (laserOn.size() != nSeg)
    throw std::invalid_argument("'Path Laser On' has " + std::to_string(laserOn.size()) + " entries but 'Path "
                                "Points' defines " + std::to_string(nSeg) + " segments: give one 0/1 per segment");
  if (!std::isfinite(startTime)) throw std::invalid_argument("'Path Start Time' is not a finite number");
  for (double x : points)
    if (!std::isfinite(x)) throw std::invalid_argument("'Path Points' has an entry that is not a finite number");
  segments_.resize(nSeg);
  double t = startTime;
  for (std::size_t k = 0; k < nSeg; ++k) {
    Segment& g = segments_[k];
    if (!(speeds[k] > 0) || !std::isfinite(speeds[k]))
      throw std::invalid_argument("'Path Speeds' entry " + std::to_string(k) + " is " + num(speeds[k]) +
                                  ": every segment's speed must be > 0 (m/s)");
    double len2 = 0;
    for (int c = 0; c < 3; ++c) {
      g.start[c] = points[3 * k + c];
      g.end[c] = points[3 * k + 3 + c];
      len2 += (g.end[c] - g.start[c]) * (g.end[c] - g.start[c]);
    }
    if (!(len2 > 0))
      throw std::invalid_argument("'Path Points' points " + std::to_string(k) + " and " + std::to_string(k + 1) +
                                  " coincide: segment " + std::to_string(k) + " has zero length");
    g.speed = speeds[k];
    g.laserOn = laserOn[k];
    g.startTime = t;
    t += std::sqrt(len2) / speeds[k];
    // Found by fuzzing: a length or duration that overflows (points ~1e200 m, a speed ~1e-300 m/s) gave infinite
    // times, and beamAt() read past the segments.
    if (!std::isfinite(t))
      throw std::invalid_argument("'Path Points' segment " + std::to_string(k) + " takes a time that is not a finite "
                                  "number (its length or its speed " + num(speeds[k]) + " m/s is out of any plausible range)");
    g.endTime = t;
  }
}

ScanPath ScanPath::hatching(const Hatching& h, double startTime) {
  if (!(h.length > 0) || !(h.spacing > 0) || h.count < 1 || !(h.speed > 0) || !(h.jumpSpeed > 0))
    throw std::invalid_argument("hatching needs 'Hatch Length', 'Hatch Spacing', 'Hatch Speed', 'Hatch Jump Speed' "
                                "> 0 and 'Hatch Count' >= 1");
  const double a = h.angleDegrees * std::acos(-1.0) / 180.0;
  const double along[2] = {std::cos(a), std::sin(a)}, across[2] = {-std::sin(a), std::cos(a)};
  std::vector<double> points, speeds;
  std::vector<bool> on;
  auto addPoint = [&](double s, double k) {  // s along the hatch, k hatches across
    points.push_back(h.start[0] + s * along[0] + k * h.spacing * across[0]);
    points.push_back(h.start[1] + s * along[1] + k * h.spacing * across[1]);
    points.push_back(h.start[2]);
  };
  for (int k = 0; k < h.count; ++k) {
    const bool backwards = h.bidirectional && k % 2 == 1;
    if (k > 0) {  // the jump to this hatch's start
      speeds.push_back(h.jumpSpeed);
      on.push_back(false);
    }
    addPoint(backwards ? h.length : 0.0, k);
    addPoint(backwards ? 0.0 : h.length, k);
    speeds.push_back(h.speed);
    on.push_back(true);
  }
  return ScanPath(points, speeds, on, startTime);
}

ScanPath ScanPath::readCsv(const std::string& fileName, double startTime) {
  std::ifstream in(fileName);
  if (!in) {
    std::error_code ec;
    const std::string cwd = std::filesystem::current_path(ec).string();
    throw std::invalid_argument("'Path File': cannot open scan path file '" + fileName + "'" +
                                (std::filesystem::path(fileName).is_relative() ? " (relative to the working directory '" +
                                                                                     cwd + "')"
                                                                               : std::string()));
  }
  const std::string where = "'Path File' '" + fileName + "'";
  std::vector<double> points, speeds;
  std::vector<bool> on;
  std::string line;
  int lineNo = 0;
  bool seenRow = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) {
      const auto b = f.find_first_not_of(" \t"), e = f.find_last_not_of(" \t");
      fields.push_back(b == std::string::npos ? "" : f.substr(b, e - b + 1));
    }
    if (line.back() == ',') fields.push_back("");
    const std::string at = where + " line " + std::to_string(lineNo);
    auto parse = [&](std::size_t i, const char* column) {
      const std::string& f = fields[i];
      char* end = nullptr;
      errno = 0;
      const double v = f.empty() ? 0.0 : std::strtod(f.c_str(), &end);
      if (f.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw std::invalid_argument(at + ": column '" + column + "' is '" + f + "', not a finite number");
      return v;
    };
    if (!seenRow && !fields.empty()) {  // a header: the first line whose first field is not a number
      char* end = nullptr;
      std::strtod(fields[0].c_str(), &end);
      if (fields[0].empty() || *end != '\0') {
        seenRow = true;
        continue;
      }
    }
    seenRow = true;
    if (fields.size() != 5)
      throw std::invalid_argument(at + " has " + std::to_string(fields.size()) + " columns: give 5, "
                                  "x,y,z,speed,laser_on (m, m/s, 0 or 1)");
    for (std::size_t c = 0; c < 3; ++c) points.push_back(parse(c, c == 0 ? "x" : c == 1 ? "y" : "z"));
    if (points.size() == 3) continue;  // the start point: its speed and laser state are not used
    const double v = parse(3, "speed"), flag = parse(4, "laser_on");
    if (!(v > 0)) throw std::invalid_argument(at + ": speed " + num(v) + " must be > 0 (m/s)");
    if (flag != 0 && flag != 1) throw std::invalid_argument(at + ": laser_on " + num(flag) + " must be 0 or 1");
    const std::size_t n = points.size();
    if (points[n - 1] == points[n - 4] && points[n - 2] == points[n - 5] && points[n - 3] == points[n - 6])
      throw std::invalid_argument(at + ": the waypoint equals the previous one (a segment of zero length)");
    double len2 = 0;
    for (int c = 1; c <= 3; ++c) len2 += (points[n - c] - points[n - c - 3]) * (points[n - c] - points[n - c - 3]);
    if (!std::isfinite(std::sqrt(len2) / v))
      throw std::invalid_argument(at + ": the move from the previous waypoint takes a time that is not a finite number "
                                  "(a coordinate or the speed is out of any plausible range)");
    speeds.push_back(v);
    on.push_back(flag == 1);
  }
  if (points.size() < 6)
    throw std::invalid_argument(where + " has " + std::to_string(points.size() / 3) +
                                " waypoints: a scan path needs at least 2");
  return ScanPath(points, speeds, on, startTime);
}

ScanPath::Beam ScanPath::beamAt(double t) const {
  Beam b;
  if (t < segments_.front().startTime) {
    b.centre = segments_.front().start;
    return b;
  }
  if (t >= segments_.back().endTime) {
    b.centre = segments_.back().end;
    return b;
  }
  // The segment being travelled: the first one ending after t.
  const auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                                   [](double time, const Segment& g) { return time < g.endTime; });
  const double f = (t - it->startTime) / (it->endTime - it->startTime);
  for (int c = 0; c < 3; ++c) b.centre[c] = it->start[c] + f * (it->end[c] - it->start[c]);
  b.on = it->laserOn;
  return b;
}

double ScanPath::onTime(double a, double b) const {
  double on = 0;
  for (const Segment& g : segments_)
    if (g.laserOn) on += std::max(0.0, std::min(b, g.endTime) - std::max(a, g.startTime));
  return on;
}

double ScanPath::onCentroid(double a, double b) const {
  double on = 0, moment = 0;
  for (const Segment& g : segments_) {
    if (!g.laserOn) continue;
    const double lo = std::max(a, g.startTime), hi = std::min(b, g.endTime);
    if (hi <= lo) continue;
    on += hi - lo;
    moment += (hi - lo) * 0.5 * (lo + hi);
  }
  return on > 0 ? moment / on : b;
}

}  // namespace hotm
