#include "powder/Hotm_Compaction.hpp"

#include <ctime>
#include <cstdio>
#include <ostream>

namespace hotm::powder {

const char* stopReasonText(StopReason r) {
  switch (r) {
    case StopReason::Target: return "target packing density reached";
    case StopReason::Rest: return "at rest";
    case StopReason::MaxSteps: return "step limit reached";
  }
  return "";
}

double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double packingDensity(const DemSystem& dem, const CompactionControl& c, double* height) {
  const std::size_t ns = dem.numSpheres();
  std::vector<double> z(ns), r(ns);
  for (std::size_t s = 0; s < ns; ++s) z[s] = dem.spherePosition(s)[2], r[s] = dem.sphereRadius(s);
  const DemParameters& p = dem.parameters();
  LayerSpec layer;
  layer.floor = p.lower[2];
  layer.thickness = c.layerThickness;
  layer.area = (p.upper[0] - p.lower[0]) * (p.upper[1] - p.lower[1]);
  std::vector<double> w = c.sphereWeights;
  w.resize(ns, 1.0);
  return packingDensity(z.data(), r.data(), w.data(), ns, layer, height);
}

CompactionResult compact(DemSystem& dem, const CompactionControl& c, std::ostream* progress) {
  CompactionResult res;
  const double cpu0 = processCpuSeconds();
  const std::int64_t checks0 = dem.contactChecks(), builds0 = dem.listBuilds(), steps0 = dem.steps();
  auto line = [&](const char* what) {
    if (!progress) return;
    double h = 0;
    const double phi = packingDensity(dem, c, &h);
    char buf[256];
    std::snprintf(buf, sizeof buf, "  DEM %s step %9lld  t = %.4e s  packing %.4f (layer %.2f um)  rms speed %.3e m/s\n",
                  what, (long long)(dem.steps() - steps0), dem.time(), phi, h * 1e6, dem.rmsSpeed());
    *progress << buf << std::flush;
  };
  line("start");
  for (;;) {
    const std::int64_t n = dem.steps() - steps0;
    if (n % c.densityInterval == 0) {
      if (c.targetDensity > 0 && packingDensity(dem, c) >= c.targetDensity) {
        res.reason = StopReason::Target;
        break;
      }
      // At rest: slow on average and everywhere, and nothing in flight: every particle touches something or is
      // within half a skin of it (a rattler in its cage; a bounce that high needs more than the rest speed).
      if (n > 0 && dem.rmsSpeed() < c.restSpeed && dem.maxSpeed() < 10 * c.restSpeed &&
          dem.supportedFraction(0.5 * dem.skin()) >= 1.0) {
        res.reason = StopReason::Rest;
        break;
      }
    }
    if (n >= c.maxSteps) {
      res.reason = StopReason::MaxSteps;
      break;
    }
    dem.step();
    if (c.progressInterval > 0 && (dem.steps() - steps0) % c.progressInterval == 0) line("     ");
  }
  res.steps = dem.steps() - steps0;
  res.time = dem.time();
  res.density = packingDensity(dem, c, &res.layerHeight);
  res.rmsSpeed = dem.rmsSpeed();
  res.contactChecks = dem.contactChecks() - checks0;
  res.listBuilds = dem.listBuilds() - builds0;
  res.cpuSeconds = processCpuSeconds() - cpu0;
  line("stop ");
  return res;
}

}  // namespace hotm::powder
