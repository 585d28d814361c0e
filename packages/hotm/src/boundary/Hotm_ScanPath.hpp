#pragma once
// A laser scan path: a polyline of straight segments, each travelled at its own speed with the laser on or off.
// Built from XML arrays, a hatching generator or a CSV file; gives the beam centre and on/off state at a time t.
// The beam leaves the first point at the start time; before it and after the last segment the laser is off.
#include <Teuchos_ParameterList.hpp>

#include <array>
#include <string>
#include <vector>

#include "core/Hotm_ParameterSchema.hpp"

namespace hotm {

using Vec3 = std::array<double, 3>;

// Makes an Array(double) parameter take exactly three entries {x, y, z} (the schema's error names it otherwise).
ParamSpec& exactlyThreeEntries(ParamSpec& spec);
// The first three entries of a validated Array(double) parameter.
Vec3 vec3Parameter(const Teuchos::ParameterList& p, const std::string& name);

class ScanPath {
 public:
  struct Segment {
    Vec3 start, end;         // m
    double speed = 0;        // m/s, > 0
    bool laserOn = true;
    double startTime = 0;    // s
    double endTime = 0;      // s
  };
  struct Beam {
    Vec3 centre;  // m
    bool on = false;
  };
  struct Hatching {
    Vec3 start{};              // first point of the first hatch (m)
    double length = 0;         // of each hatch (m)
    double spacing = 0;        // between neighbouring hatches (m)
    int count = 1;             // number of hatches
    double angleDegrees = 0;   // hatch direction in the x-y plane, counter-clockwise from +x
    double speed = 0;          // along the hatches, laser on (m/s)
    double jumpSpeed = 0;      // between hatches, laser off (m/s)
    bool bidirectional = true; // every other hatch runs backwards
  };

  // Adds the path parameters ("Path Type" and those of each kind of path) to a laser's schema.
  static void addSchema(ParameterSchema& s);
  // From a list validated against addSchema(). Throws std::invalid_argument naming the parameter at fault.
  // A relative "Path File" is taken relative to baseDirectory (the input file's directory).
  explicit ScanPath(const Teuchos::ParameterList& p, const std::string& baseDirectory = ".");
  // From waypoints (3 per point, m) and, per segment, a speed (m/s, > 0) and the laser state.
  ScanPath(const std::vector<double>& points, const std::vector<double>& speeds, const std::vector<bool>& laserOn,
           double startTime = 0);

  static ScanPath hatching(const Hatching& h, double startTime = 0);
  // CSV rows "x,y,z,speed,laser_on" (m, m/s, 0/1), one per waypoint; see the "Path File" doc in addSchema().
  static ScanPath readCsv(const std::string& fileName, double startTime = 0);

  Beam beamAt(double t) const;
  // Laser-on time within [a, b] (s), and the mean time of those on-pieces (b when there are none).
  double onTime(double a, double b) const;
  double onCentroid(double a, double b) const;
  double startTime() const { return segments_.front().startTime; }
  double endTime() const { return segments_.back().endTime; }
  const std::vector<Segment>& segments() const { return segments_; }

 private:
  std::vector<Segment> segments_;
};

}  // namespace hotm
