#include "powder/Hotm_BedOutput.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/Hotm_Error.hpp"
#include "powder/Hotm_PackingDensity.hpp"

namespace hotm::powder {
namespace {

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void outputError(const std::string& path, const std::string& problem) {
  throw Error(ExitCode::Output, formatFileError("output", path, problem, "a path in a writable directory"));
}

void writeDataset(hid_t group, const char* name, hid_t type, const void* data, hsize_t rows, hsize_t cols,
                  const std::string& path) {
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr);
  const hid_t ds = H5Dcreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t st = ds < 0 ? -1 : H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  if (ds >= 0) H5Dclose(ds);
  H5Sclose(space);
  if (st < 0) outputError(path, std::string("cannot write the HDF5 dataset '") + name + "'");
}

void writeAttribute(hid_t obj, const char* name, const double* v, hsize_t n) {
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t a = H5Acreate2(obj, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, v);
  H5Aclose(a);
  H5Sclose(space);
}

double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const double pos = q * double(sorted.size() - 1);
  const std::size_t i = std::size_t(pos);
  const double t = pos - double(i);
  return i + 1 < sorted.size() ? sorted[i] * (1 - t) + sorted[i + 1] * t : sorted[i];
}

}  // namespace

void writeParticleCsv(const std::string& path, const ParticleBed& bed) {
  std::ofstream out(path);
  if (!out) outputError(path, "cannot open the file for writing");
  out.precision(17);
  out << "id,sphere,x_m,y_m,z_m,radius_m,inner_radius_m,qw,qx,qy,qz\n";
  for (const Particle& p : bed.particles)
    for (std::size_t s = 0; s < p.spheres.size(); ++s) {
      const Sphere& sp = p.spheres[s];
      out << p.id << ',' << s << ',' << sp.center[0] << ',' << sp.center[1] << ',' << sp.center[2] << ','
          << sp.radius << ',' << sp.innerRadius << ',' << p.orientation[0] << ',' << p.orientation[1] << ','
          << p.orientation[2] << ',' << p.orientation[3] << '\n';
    }
  if (!out) outputError(path, "writing failed");
}


void writeParticleHdf5(const std::string& path, const ParticleBed& bed) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) outputError(path, "cannot create the HDF5 file");
  std::vector<std::int64_t> sid, pid, count, hollow, kind, skind;
  std::vector<double> sc, sr, sri, so, pc;
  for (const Particle& p : bed.particles) {
    double vol = 0, c[3] = {0, 0, 0};
    bool isHollow = false;
    for (const Sphere& s : p.spheres) {
      sid.push_back(p.id);
      skind.push_back(std::int64_t(p.kind));
      sc.insert(sc.end(), s.center.begin(), s.center.end());
      sr.push_back(s.radius);
      sri.push_back(s.innerRadius);
      so.insert(so.end(), p.orientation.begin(), p.orientation.end());
      const double v = s.radius * s.radius * s.radius;
      vol += v;
      for (int k = 0; k < 3; ++k) c[k] += v * s.center[k];
      isHollow = isHollow || s.innerRadius > 0;
    }
    pid.push_back(p.id);
    for (int k = 0; k < 3; ++k) pc.push_back(vol > 0 ? c[k] / vol : 0.0);
    count.push_back(std::int64_t(p.spheres.size()));
    hollow.push_back(isHollow ? 1 : 0);
    kind.push_back(std::int64_t(p.kind));
  }
  const hsize_t ns = sr.size(), np = pid.size();
  const hid_t gs = H5Gcreate2(f, "spheres", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  writeDataset(gs, "particle_id", H5T_NATIVE_INT64, sid.data(), ns, 1, path);
  writeDataset(gs, "center", H5T_NATIVE_DOUBLE, sc.data(), ns, 3, path);
  writeDataset(gs, "radius", H5T_NATIVE_DOUBLE, sr.data(), ns, 1, path);
  writeDataset(gs, "inner_radius", H5T_NATIVE_DOUBLE, sri.data(), ns, 1, path);
  writeDataset(gs, "orientation", H5T_NATIVE_DOUBLE, so.data(), ns, 4, path);
  writeDataset(gs, "kind", H5T_NATIVE_INT64, skind.data(), ns, 1, path);
  std::vector<std::int64_t> vertex(ns);  // the XDMF view's vertex cells: one per sphere
  for (hsize_t i = 0; i < ns; ++i) vertex[i] = std::int64_t(i);
  writeDataset(gs, "vertex", H5T_NATIVE_INT64, vertex.data(), ns, 1, path);
  H5Gclose(gs);
  const hid_t gp = H5Gcreate2(f, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  writeDataset(gp, "id", H5T_NATIVE_INT64, pid.data(), np, 1, path);
  writeDataset(gp, "center", H5T_NATIVE_DOUBLE, pc.data(), np, 3, path);
  writeDataset(gp, "sphere_count", H5T_NATIVE_INT64, count.data(), np, 1, path);
  writeDataset(gp, "hollow", H5T_NATIVE_INT64, hollow.data(), np, 1, path);
  writeDataset(gp, "kind", H5T_NATIVE_INT64, kind.data(), np, 1, path);
  H5Gclose(gp);
  writeAttribute(f, "box_lower", bed.boxLower.data(), 3);
  writeAttribute(f, "box_upper", bed.boxUpper.data(), 3);
  writeAttribute(f, "substrate_top", &bed.substrateTop, 1);
  if (H5Fclose(f) < 0) outputError(path, "cannot close the HDF5 file");
}

void writeParticleXdmf(const std::string& path, const std::string& h5Name, const ParticleBed& bed) {
  std::size_t ns = 0;
  for (const Particle& p : bed.particles) ns += p.spheres.size();
  std::ofstream out(path);
  if (!out) outputError(path, "cannot open the file for writing");
  const std::string n = std::to_string(ns);
  out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n  <Grid Name=\"powder_bed\" GridType=\"Uniform\">\n"
      << "   <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">\n"
      << "    <DataItem Dimensions=\"" << n << " 1\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">" << h5Name
      << ":/spheres/vertex</DataItem>\n   </Topology>\n"
      << "   <Geometry GeometryType=\"XYZ\">\n    <DataItem Dimensions=\"" << n << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
      << h5Name << ":/spheres/center</DataItem>\n   </Geometry>\n";
  auto attr = [&](const char* name, const char* ds, const char* type, const char* prec) {
    out << "   <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Node\">\n    <DataItem Dimensions=\"" << n
        << "\" NumberType=\"" << type << "\" Precision=\"" << prec << "\" Format=\"HDF\">" << h5Name << ":/spheres/" << ds
        << "</DataItem>\n   </Attribute>\n";
  };
  attr("radius", "radius", "Float", "8");
  attr("inner_radius", "inner_radius", "Float", "8");
  attr("particle_id", "particle_id", "Int", "8");
  attr("kind", "kind", "Int", "8");
  out << "  </Grid>\n </Domain>\n</Xdmf>\n";
  if (!out) outputError(path, "writing failed");
}

BedStatistics computeStatistics(const ParticleBed& bed, double layerThickness, bool periodic) {
  BedStatistics st;
  std::vector<double> d;
  std::vector<std::pair<double, double>> dv;  // diameter, volume
  for (const Particle& p : bed.particles) {
    ++st.particles;
    st.spheres += std::int64_t(p.spheres.size());
    if (p.spheres.size() > 1) ++st.clumps;
    bool hollow = false;
    for (const Sphere& s : p.spheres) hollow = hollow || s.innerRadius > 0;
    if (hollow) ++st.hollow;
    st.satellites += p.kind == ParticleKind::Satellite;
    st.irregular += p.kind == ParticleKind::Irregular;
    const double v = unionVolume(p.spheres, 32);
    st.solidVolume += v;
    d.push_back(std::cbrt(6 * v / kPi));
    dv.emplace_back(d.back(), v);
  }
  if (d.empty()) return st;
  double sum = 0, sum2 = 0;
  for (double x : d) sum += x, sum2 += x * x;
  st.meanDiameter = sum / double(d.size());
  st.sdDiameter = d.size() > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * st.meanDiameter) / double(d.size() - 1))) : 0.0;
  std::sort(d.begin(), d.end());
  st.minDiameter = d.front(), st.maxDiameter = d.back();
  st.d10 = quantile(d, 0.1), st.d50 = quantile(d, 0.5), st.d90 = quantile(d, 0.9);
  std::sort(dv.begin(), dv.end());
  double acc = 0;
  for (const auto& [di, vi] : dv) {
    acc += vi;
    if (acc >= 0.5 * st.solidVolume) { st.volumeD50 = di; break; }
  }
  st.layerThickness = layerThickness;
  if (layerThickness > 0) st.packingLayer = packingDensity(bed, layerThickness);
  st.packingBedHeight = packingDensity(bed, 0.0, &st.bedHeight);
  // Overlaps between spheres of different particles (minimum image in x and y when periodic).
  struct S { double x, y, z, r; std::int64_t id; };
  std::vector<S> all;
  for (const Particle& p : bed.particles)
    for (const Sphere& s : p.spheres) all.push_back({s.center[0], s.center[1], s.center[2], s.radius, p.id});
  const double L[2] = {bed.boxUpper[0] - bed.boxLower[0], bed.boxUpper[1] - bed.boxLower[1]};
  std::sort(all.begin(), all.end(), [](const S& a, const S& b) { return a.z < b.z; });
  double rMax = 0;
  for (const S& s : all) rMax = std::max(rMax, s.r);
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size() && all[j].z - all[i].z < 2 * rMax; ++j) {
      if (all[i].id == all[j].id) continue;
      double dx = all[j].x - all[i].x, dy = all[j].y - all[i].y;
      if (periodic && L[0] > 0 && L[1] > 0) dx -= L[0] * std::round(dx / L[0]), dy -= L[1] * std::round(dy / L[1]);
      const double dz = all[j].z - all[i].z;
      const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double ov = all[i].r + all[j].r - dist;
      if (ov <= 0) continue;
      const double ratio = ov / std::min(all[i].r, all[j].r);
      st.maxOverlapRatio = std::max(st.maxOverlapRatio, ratio);
      if (ratio > 0.01) ++st.overlapsAbove1Percent;
    }
  return st;
}

std::string formatStatistics(const BedStatistics& s) {
  char buf[1536];
  std::snprintf(buf, sizeof buf,
                "particles %lld (spheres %lld, clumps %lld, hollow %lld; of the clumps satellite %lld, irregular %lld)\n"
                "equivalent diameter by number: mean %.3f um, sd %.3f um, min %.3f um, max %.3f um\n"
                "  d10 %.3f um, d50 %.3f um, d90 %.3f um; by volume d50 %.3f um\n"
                "particle volume %.6e m^3\n"
                "packing density in the layer of %.3f um: %.4f\n"
                "packing density up to the bed top (%.3f um above the substrate): %.4f\n"
                "largest overlap between particles: %.4f%% of the smaller radius (%lld pairs above 1%%)\n",
                (long long)s.particles, (long long)s.spheres, (long long)s.clumps, (long long)s.hollow,
                (long long)s.satellites, (long long)s.irregular,
                s.meanDiameter * 1e6, s.sdDiameter * 1e6, s.minDiameter * 1e6, s.maxDiameter * 1e6, s.d10 * 1e6,
                s.d50 * 1e6, s.d90 * 1e6, s.volumeD50 * 1e6, s.solidVolume, s.layerThickness * 1e6, s.packingLayer,
                s.bedHeight * 1e6, s.packingBedHeight, 100 * s.maxOverlapRatio, (long long)s.overlapsAbove1Percent);
  std::string out = buf;
  if (s.layerThickness <= 0) {  // no layer thickness: drop that line
    const auto a = out.find("packing density in the layer");
    out.erase(a, out.find('\n', a) + 1 - a);
  }
  return out;
}

}  // namespace hotm::powder
