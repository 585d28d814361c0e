#include "discretization/Hotm_GlobalDiscretization.hpp"

#include <algorithm>
#include <array>
#include <unordered_map>
#include <cmath>
#include <limits>

#include "core/Hotm_Error.hpp"
#include "discretization/Hotm_LmeShapeFunctions.hpp"
#include "mesh/Hotm_MeshTopology.hpp"

namespace hotm {

namespace {

struct TripleHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& t) const {
    return std::hash<std::int64_t>()(t[0] * 73856093 ^ t[1] * 19349663 ^ t[2] * 83492791);
  }
};

std::array<std::int64_t, 3> sortedTriple(const std::int64_t* v) {
  std::array<std::int64_t, 3> t = {v[0], v[1], v[2]};
  std::sort(t.begin(), t.end());
  return t;
}

// Morton (Z-order) key of a point in the bounding box, 21 bits per axis: nearby points get nearby keys.
std::uint64_t mortonKey(const double* x, const double* lo, const double* scale) {
  std::uint64_t key = 0;
  std::uint64_t q[3];
  for (int c = 0; c < 3; ++c) {
    double t = (x[c] - lo[c]) * scale[c];
    t = std::min(std::max(t, 0.0), 2097151.0);
    q[c] = static_cast<std::uint64_t>(t);
  }
  for (int b = 20; b >= 0; --b)
    for (int c = 0; c < 3; ++c) key = (key << 1) | ((q[c] >> b) & 1u);
  return key;
}

// The mesh with nodes and tetrahedra renumbered along a Z-order curve. Global ids follow this order, so the
// neighbour search, the LME gathers and the partition all see spatially coherent data (a Gmsh numbering is
// coherent only per entity). Deterministic: ties keep the original order.
TetMesh spatiallyOrdered(const TetMesh& mesh) {
  const std::int64_t nn = mesh.numNodes(), nt = mesh.numTets();
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, scale[3];
  for (std::int64_t n = 0; n < nn; ++n)
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], mesh.coords[3 * n + c]);
      hi[c] = std::max(hi[c], mesh.coords[3 * n + c]);
    }
  const double ext = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300});
  for (int c = 0; c < 3; ++c) scale[c] = 2097151.0 / ext;
  auto order = [&](std::int64_t count, auto point) {
    std::vector<std::pair<std::uint64_t, std::int64_t>> keys(static_cast<std::size_t>(count));
    for (std::int64_t i = 0; i < count; ++i) {
      double x[3];
      point(i, x);
      keys[i] = {mortonKey(x, lo, scale), i};
    }
    std::sort(keys.begin(), keys.end());
    return keys;
  };
  const auto nodeOrder = order(nn, [&](std::int64_t n, double* x) {
    for (int c = 0; c < 3; ++c) x[c] = mesh.coords[3 * n + c];
  });
  std::vector<std::int64_t> newId(static_cast<std::size_t>(nn));
  TetMesh out;
  out.regionNames = mesh.regionNames;
  out.coords.resize(mesh.coords.size());
  for (std::int64_t k = 0; k < nn; ++k) {
    const std::int64_t n = nodeOrder[k].second;
    newId[n] = k;
    for (int c = 0; c < 3; ++c) out.coords[3 * k + c] = mesh.coords[3 * n + c];
  }
  out.nodeSetNames = mesh.nodeSetNames;
  out.nodeSetTriangles = mesh.nodeSetTriangles;
  for (auto& set : out.nodeSetTriangles)
    for (auto& v : set) v = newId[static_cast<std::size_t>(v)];
  const auto tetOrder = order(nt, [&](std::int64_t t, double* x) {
    for (int c = 0; c < 3; ++c) {
      x[c] = 0;
      for (int a = 0; a < 4; ++a) x[c] += 0.25 * mesh.coords[3 * mesh.tets[4 * t + a] + c];
    }
  });
  out.tets.resize(mesh.tets.size());
  out.tetRegion.resize(mesh.tetRegion.size());
  for (std::int64_t k = 0; k < nt; ++k) {
    const std::int64_t t = tetOrder[k].second;
    for (int a = 0; a < 4; ++a) out.tets[4 * k + a] = newId[mesh.tets[4 * t + a]];
    out.tetRegion[k] = mesh.tetRegion[t];
  }
  return out;
}

}  // namespace

GlobalDiscretization discretize(const TetMesh& input) {
  const TetMesh mesh = spatiallyOrdered(input);
  GlobalDiscretization g;
  const std::int64_t nn = mesh.numNodes(), nt = mesh.numTets();
  g.nodeX = mesh.coords;
  g.regionNames = mesh.regionNames;

  // Material points: barycentre and volume of each tetrahedron.
  g.mpX.resize(3 * static_cast<std::size_t>(nt));
  g.mpVolume.resize(static_cast<std::size_t>(nt));
  g.mpNodes = mesh.tets;
  g.mpRegion = mesh.tetRegion;
  for (std::int64_t t = 0; t < nt; ++t) {
    const double* x[4];
    for (int a = 0; a < 4; ++a) x[a] = &mesh.coords[3 * static_cast<std::size_t>(mesh.tets[4 * t + a])];
    for (int c = 0; c < 3; ++c) g.mpX[3 * t + c] = 0.25 * (x[0][c] + x[1][c] + x[2][c] + x[3][c]);
    g.mpVolume[t] = signedTetVolume(x[0], x[1], x[2], x[3]);
  }

  // LME spacing from the global node set, so that it does not depend on the partition.
  g.mpSpacing.resize(static_cast<std::size_t>(nt));
  computeLmeSpacing(g.mpX.data(), static_cast<std::size_t>(nt), mesh.coords.data(), static_cast<std::size_t>(nn),
                    g.mpSpacing.data());

  // Bodies, and each node's body and region from the lowest-numbered tetrahedron that touches it.
  Bodies bodies = findConnectedBodies(mesh);
  g.mpBody = std::move(bodies.tetBody);
  g.numBodies = bodies.count;
  g.nodeBody.assign(static_cast<std::size_t>(nn), -1);
  g.nodeRegion.assign(static_cast<std::size_t>(nn), -1);
  for (std::int64_t t = 0; t < nt; ++t)
    for (int a = 0; a < 4; ++a) {
      const std::size_t n = static_cast<std::size_t>(mesh.tets[4 * t + a]);
      if (g.nodeBody[n] < 0) {
        g.nodeBody[n] = g.mpBody[t];
        g.nodeRegion[n] = mesh.tetRegion[t];
      }
    }

  // Surface nodes: a third of each adjacent boundary triangle's area, and the area-weighted mean normal.
  const BoundaryFaces faces = findBoundaryFaces(mesh);
  std::vector<double> area(static_cast<std::size_t>(nn), 0.0), normal(3 * static_cast<std::size_t>(nn), 0.0);
  const std::size_t nf = faces.nodes.size() / 3;
  g.surfaceTriangles = faces.nodes;
  for (std::size_t f = 0; f < nf; ++f) {
    const std::int64_t* v = &faces.nodes[3 * f];
    const double* a = &mesh.coords[3 * v[0]];
    const double* b = &mesh.coords[3 * v[1]];
    const double* c = &mesh.coords[3 * v[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n2[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};  // 2 A n
    const double A = 0.5 * std::sqrt(n2[0] * n2[0] + n2[1] * n2[1] + n2[2] * n2[2]);
    for (int k = 0; k < 3; ++k) {
      area[static_cast<std::size_t>(v[k])] += A / 3.0;
      for (int c2 = 0; c2 < 3; ++c2) normal[3 * static_cast<std::size_t>(v[k]) + c2] += 0.5 * n2[c2] / 3.0;
    }
  }
  for (std::int64_t n = 0; n < nn; ++n) {
    if (area[n] <= 0) continue;
    const double* m = &normal[3 * n];
    const double len = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    g.surfaceNode.push_back(n);
    g.surfaceArea.push_back(area[n]);
    for (int c = 0; c < 3; ++c) g.surfaceAreaVector.push_back(m[c]);
    // A node whose adjacent faces' normals cancel (a knife edge) keeps a zero normal rather than a NaN.
    for (int c = 0; c < 3; ++c) g.surfaceNormal.push_back(len > 0 ? m[c] / len : 0.0);
  }

  // Node sets: each surface node's share of its area on the set's triangles that are boundary faces (a set's
  // faces inside the body carry no load), as a fraction of its area, per set it is in.
  g.nodeSetNames = mesh.nodeSetNames;
  if (!g.nodeSetNames.empty()) {
    std::unordered_map<std::array<std::int64_t, 3>, std::size_t, TripleHash> boundary;
    boundary.reserve(nf);
    for (std::size_t f = 0; f < nf; ++f) boundary.emplace(sortedTriple(&faces.nodes[3 * f]), f);
    std::vector<std::int64_t> surfaceIndex(static_cast<std::size_t>(nn), -1);
    for (std::size_t s = 0; s < g.surfaceNode.size(); ++s) surfaceIndex[static_cast<std::size_t>(g.surfaceNode[s])] = static_cast<std::int64_t>(s);
    std::vector<std::vector<std::pair<int, double>>> share(g.surfaceNode.size());  // (set, area) per surface node
    for (std::size_t k = 0; k < mesh.nodeSetTriangles.size(); ++k) {
      const auto& tri = mesh.nodeSetTriangles[k];
      for (std::size_t t = 0; t + 2 < tri.size(); t += 3) {
        const auto it = boundary.find(sortedTriple(&tri[t]));
        if (it == boundary.end()) continue;
        const std::int64_t* v = &faces.nodes[3 * it->second];
        const double* a = &mesh.coords[3 * v[0]];
        const double* b = &mesh.coords[3 * v[1]];
        const double* c = &mesh.coords[3 * v[2]];
        const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const double n2[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
        const double A = 0.5 * std::sqrt(n2[0] * n2[0] + n2[1] * n2[1] + n2[2] * n2[2]);
        for (int j = 0; j < 3; ++j) {
          auto& list = share[static_cast<std::size_t>(surfaceIndex[static_cast<std::size_t>(v[j])])];
          if (list.empty() || list.back().first != static_cast<int>(k)) list.push_back({static_cast<int>(k), 0.0});
          list.back().second += A / 3.0;  // the same third the node's area has
        }
      }
    }
    g.surfaceSetOffsets.assign(1, 0);
    for (std::size_t s = 0; s < share.size(); ++s) {
      for (const auto& [k, A] : share[s]) {
        g.surfaceSetIds.push_back(k);
        g.surfaceSetFractions.push_back(std::min(1.0, A / g.surfaceArea[s]));
      }
      g.surfaceSetOffsets.push_back(static_cast<std::int64_t>(g.surfaceSetIds.size()));
    }
  }
  return g;
}

}  // namespace hotm
