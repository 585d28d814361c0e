#include "core/Hotm_Format.hpp"
#include "mesh/Hotm_MeshCheck.hpp"
#include "mesh/Hotm_MeshQuality.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>
#include <sstream>

#include "core/Hotm_Error.hpp"
#include "mesh/Hotm_MeshTopology.hpp"

namespace hotm {
namespace {

std::string num(double v) { return formatNumber(v, 6); }

// Counts the items with one kind of problem and remembers the first.
struct Tally {
  std::int64_t count = 0, first = -1;
  void add(std::int64_t i) {
    if (count++ == 0) first = i;
  }
};

}  // namespace

void checkTetMesh(const TetMesh& mesh, const std::string& source) { checkTetMesh(mesh, source, MeshEntityNames{}); }

void checkTetMesh(const TetMesh& mesh, const std::string& source, const MeshEntityNames& names) {
  auto fail = [&](const std::string& problem, const std::string& hint) {
    throw Error(ExitCode::Mesh, formatFileError("mesh", source, problem, hint));
  };
  const std::int64_t numNodes = mesh.numNodes(), numTets = mesh.numTets();
  if (mesh.coords.size() % 3 != 0)
    fail("the coordinate array holds " + std::to_string(mesh.coords.size()) + " values, not a multiple of 3", "");
  if (mesh.tets.size() % 4 != 0)
    fail("the tetrahedron array holds " + std::to_string(mesh.tets.size()) + " node indices, not a multiple of 4", "");
  if (numTets == 0) fail("the mesh has no tetrahedra", "a mesh with at least one tetrahedron");
  if (std::int64_t(mesh.tetRegion.size()) != numTets)
    fail(std::to_string(mesh.tetRegion.size()) + " region indices for " + std::to_string(numTets) + " tetrahedra", "");
  if (mesh.nodeSetTriangles.size() != mesh.nodeSetNames.size())
    fail(std::to_string(mesh.nodeSetTriangles.size()) + " node-set triangle lists for " +
             std::to_string(mesh.nodeSetNames.size()) + " node-set names", "");
  for (std::size_t k = 0; k < mesh.nodeSetTriangles.size(); ++k) {
    const auto& tri = mesh.nodeSetTriangles[k];
    if (tri.size() % 3 != 0)
      fail("node set '" + mesh.nodeSetNames[k] + "' holds " + std::to_string(tri.size()) +
               " triangle corners, not a multiple of 3", "");
    for (std::int64_t v : tri)
      if (v < 0 || v >= numNodes)
        fail("node set '" + mesh.nodeSetNames[k] + "' refers to node " + std::to_string(v) + " of " +
                 std::to_string(numNodes), "");
  }

  const auto* t4 = mesh.tets.data();
  auto tetText = [&](std::int64_t t) {
    std::string s = "tet " + std::to_string(t);
    if (names.tet) s += " (" + names.tet(t) + ")";
    s += " with nodes";
    for (int k = 0; k < 4; ++k) s += " " + std::to_string(t4[4 * t + k]);
    return s;
  };
  auto nodeText = [&](std::int64_t n) {
    std::string s = "node " + std::to_string(n);
    if (names.node) s += " (" + names.node(n) + ")";
    return s;
  };
  auto ofTets = [&](const Tally& c) {
    return std::to_string(c.count) + " of " + std::to_string(numTets) + (numTets == 1 ? " tetrahedron" : " tetrahedra");
  };

  Tally badRegion;
  const int numRegions = int(mesh.regionNames.size());
  for (std::int64_t t = 0; t < numTets; ++t)
    if (mesh.tetRegion[t] < 0 || mesh.tetRegion[t] >= numRegions) badRegion.add(t);
  if (badRegion.count)
    fail(ofTets(badRegion) + " have a region index outside 0.." + std::to_string(numRegions - 1) + "; the first is " +
             tetText(badRegion.first) + " and region index " + std::to_string(mesh.tetRegion[badRegion.first]),
         "");

  // Connectivity before geometry: volumes of tets with bad indices are meaningless.
  Tally outOfRange, repeated;
  for (std::int64_t t = 0; t < numTets; ++t) {
    const std::int64_t* v = t4 + 4 * t;
    bool bad = false;
    for (int k = 0; k < 4; ++k) bad = bad || v[k] < 0 || v[k] >= numNodes;
    if (bad) outOfRange.add(t);
    else if (v[0] == v[1] || v[0] == v[2] || v[0] == v[3] || v[1] == v[2] || v[1] == v[3] || v[2] == v[3])
      repeated.add(t);
  }
  if (outOfRange.count)
    fail(ofTets(outOfRange) + " reference node indices outside 0.." + std::to_string(numNodes - 1) + " (the mesh has " +
             std::to_string(numNodes) + " nodes); the first is " + tetText(outOfRange.first),
         "every tetrahedron must reference four existing nodes");
  if (repeated.count)
    fail(ofTets(repeated) + " use the same node twice; the first is " + tetText(repeated.first),
         "four distinct nodes per tetrahedron");

  // A node no tetrahedron uses would become a node with no material point, no mass and no region.
  std::vector<char> used(static_cast<std::size_t>(numNodes), 0);
  for (std::int64_t v : mesh.tets) used[static_cast<std::size_t>(v)] = 1;
  Tally unused;
  for (std::int64_t n = 0; n < numNodes; ++n)
    if (!used[static_cast<std::size_t>(n)]) unused.add(n);
  if (unused.count)
    fail(std::to_string(unused.count) + " of " + std::to_string(numNodes) + " nodes belong to no tetrahedron; the first is " +
             nodeText(unused.first),
         "a mesh whose every node is a vertex of a tetrahedron (a geometry source must drop unused nodes)");

  Tally nonFinite;
  for (std::int64_t n = 0; n < numNodes; ++n) {
    const double* x = mesh.coords.data() + 3 * n;
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) nonFinite.add(n);
  }
  if (nonFinite.count) {
    const double* x = mesh.coords.data() + 3 * nonFinite.first;
    fail(std::to_string(nonFinite.count) + " of " + std::to_string(numNodes) +
             " nodes have a non-finite coordinate (NaN or infinity); the first is " + nodeText(nonFinite.first) + " at (" +
             num(x[0]) + ", " + num(x[1]) + ", " + num(x[2]) + ")",
         "finite node coordinates");
  }

  Tally inverted, degenerate;
  for (std::int64_t t = 0; t < numTets; ++t) {
    const std::int64_t* v = t4 + 4 * t;
    const double* x[4];
    for (int k = 0; k < 4; ++k) x[k] = mesh.coords.data() + 3 * v[k];
    double longest2 = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
        longest2 = std::max(longest2, dx * dx + dy * dy + dz * dz);
      }
    const double vol = signedTetVolume(x[0], x[1], x[2], x[3]);
    const double l = std::sqrt(longest2);
    if (l == 0 || std::abs(vol) < kDegenerateVolumeRatio * l * l * l) degenerate.add(t);
    else if (vol < 0) inverted.add(t);
  }
  std::string problem, hint;
  auto volumeOf = [&](std::int64_t t) {
    const std::int64_t* v = t4 + 4 * t;
    const double* c = mesh.coords.data();
    return signedTetVolume(c + 3 * v[0], c + 3 * v[1], c + 3 * v[2], c + 3 * v[3]);
  };
  if (inverted.count) {
    problem = ofTets(inverted) + " are inverted (negative signed volume det[x1-x0, x2-x0, x3-x0]/6); the first is " +
              tetText(inverted.first) + " and volume " + num(volumeOf(inverted.first)) + " m^3";
    hint = "positively oriented tetrahedra (Gmsh's convention); HOTM does not reorder nodes silently: fix the "
           "exporter's node order or re-mesh with Gmsh";
  }
  if (degenerate.count) {
    const std::int64_t t = degenerate.first;
    const double* c = mesh.coords.data();
    double longest = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const double* a = c + 3 * t4[4 * t + i];
        const double* b = c + 3 * t4[4 * t + j];
        longest = std::max(longest, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
      }
    if (!problem.empty()) problem += "; and ";
    problem += ofTets(degenerate) + " are degenerate (flat: |volume| < " + num(kDegenerateVolumeRatio) +
               " L^3, L the longest edge); the first is " + tetText(t) + ", volume " + num(volumeOf(t)) +
               " m^3 and longest edge " + num(longest) + " m";
    hint += std::string(hint.empty() ? "" : "; ") +
            "no flat or collapsed tetrahedra: re-mesh (Gmsh's Mesh.Optimize removes slivers) or merge duplicate nodes";
  }
  if (!problem.empty()) fail(problem, hint);
}

}  // namespace hotm

namespace hotm {

void checkMeshQuality(const TetMesh& mesh, const std::string& source, double minQuality, const InputContext& ctx,
                      const std::string& parameter) {
  // One measure everywhere: the radius ratio the mesh summaries print.
  const double* x = mesh.coords.data();
  std::int64_t below = 0, worstTet = -1;
  double worst = 1;
  for (std::int64_t t = 0; t < mesh.numTets(); ++t) {
    const std::int64_t* n = mesh.tets.data() + 4 * t;
    const double q = tetRadiusRatio(x + 3 * n[0], x + 3 * n[1], x + 3 * n[2], x + 3 * n[3]);
    if (q < minQuality) ++below;
    if (q < worst || worstTet < 0) worst = q, worstTet = t;
  }
  if (below == 0) return;
  const std::int64_t* v = mesh.tets.data() + 4 * worstTet;
  std::string nodes;
  for (int k = 0; k < 4; ++k) nodes += " " + std::to_string(v[k]);
  throw InputError(ctx, parameter,
                   std::to_string(below) + " of " + std::to_string(mesh.numTets()) + " tetrahedra of " + source +
                       " are slivers (radius ratio 3 r_in / R_circ below " + num(minQuality) + "); the worst is tet " +
                       std::to_string(worstTet) + " with nodes" + nodes + ", radius ratio " + num(worst),
                   "elements of radius ratio at least " + num(minQuality) + " (1 is a regular tetrahedron): re-mesh "
                   "(Gmsh's Mesh.Optimize / OptimizeNetgen remove slivers) or lower \"Minimum Element Quality\"",
                   ExitCode::Mesh);
}

namespace {

// Tetrahedra of one body binned on a uniform grid by their bounding boxes, for point-in-body queries.
struct TetGrid {
  const TetMesh* m = nullptr;
  double lo[3], hi[3], cell = 1;
  int n[3] = {1, 1, 1};
  std::vector<std::int64_t> start, items;

  explicit TetGrid(const TetMesh& mesh) : m(&mesh) {
    for (int k = 0; k < 3; ++k) lo[k] = std::numeric_limits<double>::max(), hi[k] = -std::numeric_limits<double>::max();
    for (std::int64_t i = 0; i < mesh.numNodes(); ++i)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], mesh.coords[3 * i + k]);
        hi[k] = std::max(hi[k], mesh.coords[3 * i + k]);
      }
    // About one tetrahedron per cell: cell = (volume of the box / tets)^(1/3), at most 128 cells a side.
    const double ext = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300});
    cell = std::max(ext / 128.0, std::cbrt(std::max((hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]), ext * ext * ext * 1e-9) /
                                         double(std::max<std::int64_t>(1, mesh.numTets()))));
    for (int k = 0; k < 3; ++k) n[k] = std::max(1, std::min(128, int(std::ceil((hi[k] - lo[k]) / cell))));
    std::vector<std::int64_t> count(std::size_t(n[0]) * n[1] * n[2] + 1, 0);
    forEachCell([&](std::int64_t, std::size_t c) { ++count[c + 1]; });
    for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
    start = count;
    items.resize(static_cast<std::size_t>(count.back()));
    forEachCell([&](std::int64_t t, std::size_t c) { items[static_cast<std::size_t>(count[c]++)] = t; });
  }
  int idx(double x, int k) const { return std::max(0, std::min(n[k] - 1, int((x - lo[k]) / cell))); }
  template <class F>
  void forEachCell(F f) const {
    for (std::int64_t t = 0; t < m->numTets(); ++t) {
      double a[3] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
      double b[3] = {-a[0], -a[0], -a[0]};
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 3; ++k) {
          const double x = m->coords[3 * m->tets[4 * t + j] + k];
          a[k] = std::min(a[k], x);
          b[k] = std::max(b[k], x);
        }
      for (int i = idx(a[0], 0); i <= idx(b[0], 0); ++i)
        for (int j = idx(a[1], 1); j <= idx(b[1], 1); ++j)
          for (int k = idx(a[2], 2); k <= idx(b[2], 2); ++k) f(t, (std::size_t(k) * n[1] + j) * n[0] + i);
    }
  }
  bool inBox(const double* p) const {
    for (int k = 0; k < 3; ++k)
      if (p[k] <= lo[k] || p[k] >= hi[k]) return false;
    return true;
  }
  // Strictly inside some tetrahedron: every barycentric coordinate above a relative 1e-9 (a point on a shared
  // surface is not inside).
  bool contains(const double* p) const {
    if (!inBox(p)) return false;
    const std::size_t c = (std::size_t(idx(p[2], 2)) * n[1] + idx(p[1], 1)) * n[0] + idx(p[0], 0);
    const double* X = m->coords.data();
    for (std::int64_t e = start[c]; e < start[c + 1]; ++e) {
      const std::int64_t* v = m->tets.data() + 4 * items[static_cast<std::size_t>(e)];
      const double* x[4] = {X + 3 * v[0], X + 3 * v[1], X + 3 * v[2], X + 3 * v[3]};
      const double V = signedTetVolume(x[0], x[1], x[2], x[3]);
      if (V == 0) continue;
      bool inside = true;
      for (int f = 0; f < 4 && inside; ++f) {
        const double* y[4] = {x[0], x[1], x[2], x[3]};
        y[f] = p;
        inside = signedTetVolume(y[0], y[1], y[2], y[3]) / V > 1e-9;
      }
      if (inside) return true;
    }
    return false;
  }
};

}  // namespace

std::string bodiesOverlap(const TetMesh& a, const std::string& nameA, const TetMesh& b, const std::string& nameB) {
  const TetGrid ga(a), gb(b);
  for (int k = 0; k < 3; ++k)  // bounding boxes apart (or touching): no overlap
    if (ga.hi[k] <= gb.lo[k] || gb.hi[k] <= ga.lo[k]) return "";
  // One direction: the tetrahedra of `in` whose centroid (or a node) lies inside `out`.
  const auto inside = [](const TetMesh& in, const TetGrid& out, double& volume) {
    std::int64_t count = 0;
    volume = 0;
    std::vector<char> nodeIn(static_cast<std::size_t>(in.numNodes()), 0);
    for (std::int64_t i = 0; i < in.numNodes(); ++i) nodeIn[i] = out.contains(&in.coords[3 * i]) ? 1 : 0;
    for (std::int64_t t = 0; t < in.numTets(); ++t) {
      const std::int64_t* v = in.tets.data() + 4 * t;
      double c[3] = {0, 0, 0};
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 3; ++k) c[k] += 0.25 * in.coords[3 * v[j] + k];
      if (nodeIn[v[0]] || nodeIn[v[1]] || nodeIn[v[2]] || nodeIn[v[3]] || out.contains(c)) {
        ++count;
        const double* X = in.coords.data();
        volume += std::abs(signedTetVolume(X + 3 * v[0], X + 3 * v[1], X + 3 * v[2], X + 3 * v[3]));
      }
    }
    return count;
  };
  double vol = 0;
  std::int64_t n = inside(b, ga, vol);
  if (n > 0)
    return std::to_string(n) + " of " + std::to_string(b.numTets()) + " tetrahedra of '" + nameB + "' (about " + num(vol) +
           " m^3) reach into '" + nameA + "'";
  n = inside(a, gb, vol);
  if (n > 0)
    return std::to_string(n) + " of " + std::to_string(a.numTets()) + " tetrahedra of '" + nameA + "' (about " + num(vol) +
           " m^3) reach into '" + nameB + "'";
  return "";
}

std::string bodiesOverlapWithin(const TetMesh& mesh) {
  const Bodies bodies = findConnectedBodies(mesh);
  if (bodies.count < 2) return "";
  // Each body as a mesh of its own (nodes renumbered), and its bounding box.
  std::vector<TetMesh> parts(static_cast<std::size_t>(bodies.count));
  std::vector<std::int64_t> local(static_cast<std::size_t>(mesh.numNodes()), -1);
  std::vector<std::array<double, 6>> box(parts.size(), {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                                                       std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                                                       -std::numeric_limits<double>::max(), -std::numeric_limits<double>::max()});
  std::vector<int> firstRegion(parts.size(), -1);
  for (std::int64_t t = 0; t < mesh.numTets(); ++t) {
    const std::size_t b = static_cast<std::size_t>(bodies.tetBody[static_cast<std::size_t>(t)]);
    TetMesh& m = parts[b];
    if (firstRegion[b] < 0) firstRegion[b] = mesh.tetRegion.empty() ? 0 : mesh.tetRegion[static_cast<std::size_t>(t)];
    for (int j = 0; j < 4; ++j) {
      const std::int64_t v = mesh.tets[static_cast<std::size_t>(4 * t + j)];
      // A node belongs to one body only (bodies are connected through nodes), so one renumbering serves all.
      if (local[static_cast<std::size_t>(v)] < 0) {
        local[static_cast<std::size_t>(v)] = m.numNodes();
        for (int k = 0; k < 3; ++k) {
          const double x = mesh.coords[static_cast<std::size_t>(3 * v + k)];
          m.coords.push_back(x);
          box[b][k] = std::min(box[b][k], x);
          box[b][3 + k] = std::max(box[b][3 + k], x);
        }
      }
      m.tets.push_back(local[static_cast<std::size_t>(v)]);
    }
  }
  const auto name = [&](std::size_t b) {
    const int r = firstRegion[b];
    return "body " + std::to_string(b + 1) + " of " + std::to_string(parts.size()) +
           (r >= 0 && static_cast<std::size_t>(r) < mesh.regionNames.size() ? " (region '" + mesh.regionNames[r] + "')" : std::string());
  };
  std::vector<std::size_t> order(parts.size());
  for (std::size_t b = 0; b < order.size(); ++b) order[b] = b;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return box[a][0] < box[b][0]; });
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size() && box[order[j]][0] < box[order[i]][3]; ++j) {
      const std::size_t a = std::min(order[i], order[j]), b = std::max(order[i], order[j]);
      bool apart = false;
      for (int k = 1; k < 3; ++k) apart = apart || box[a][3 + k] <= box[b][k] || box[b][3 + k] <= box[a][k];
      if (apart) continue;
      const std::string o = bodiesOverlap(parts[a], "body " + std::to_string(a + 1), parts[b], "body " + std::to_string(b + 1));
      if (!o.empty()) return "its " + name(a) + " and " + name(b) + ": " + o;
    }
  return "";
}

}  // namespace hotm
