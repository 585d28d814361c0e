#include "parallel/Hotm_Distribution.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <unordered_map>

#include "parallel/Hotm_Collective.hpp"
#include "parallel/Hotm_Partitioner.hpp"

namespace hotm {

namespace {
void broadcastGlobal(const Teuchos::Comm<int>& comm, GlobalDiscretization& g, std::vector<int>& nodePart) {
  broadcastVector(comm, g.nodeX);
  broadcastVector(comm, g.nodeBody);
  broadcastVector(comm, g.nodeRegion);
  broadcastVector(comm, g.mpX);
  broadcastVector(comm, g.mpVolume);
  broadcastVector(comm, g.mpSpacing);
  broadcastVector(comm, g.mpRegion);
  broadcastVector(comm, g.mpBody);
  broadcastVector(comm, g.mpNodes);
  broadcastVector(comm, g.surfaceNode);
  broadcastVector(comm, g.surfaceArea);
  broadcastVector(comm, g.surfaceNormal);
  broadcastVector(comm, g.surfaceAreaVector);
  broadcastVector(comm, g.surfaceTriangles);
  broadcastVector(comm, g.surfaceSetOffsets);
  broadcastVector(comm, g.surfaceSetIds);
  broadcastVector(comm, g.surfaceSetFractions);
  broadcastVector(comm, nodePart);
  long long nr = static_cast<long long>(g.regionNames.size());
  Teuchos::broadcast(comm, 0, 1, &nr);
  g.regionNames.resize(static_cast<std::size_t>(nr));
  for (auto& s : g.regionNames) broadcastString(comm, s);
  long long ns = static_cast<long long>(g.nodeSetNames.size());
  Teuchos::broadcast(comm, 0, 1, &ns);
  g.nodeSetNames.resize(static_cast<std::size_t>(ns));
  for (auto& s : g.nodeSetNames) broadcastString(comm, s);
  Teuchos::broadcast(comm, 0, 1, &g.numBodies);
}
}  // namespace

LocalDiscretization distribute(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, GlobalDiscretization& g,
                               std::vector<int>& nodePart) {
  if (comm->getSize() > 1) broadcastGlobal(*comm, g, nodePart);
  const int me = comm->getRank();
  LocalDiscretization d;
  d.comm = comm;
  d.regionNames = g.regionNames;
  d.nodeSetNames = g.nodeSetNames;
  d.numBodies = g.numBodies;
  d.numGlobalNodes = g.numNodes();
  d.numGlobalPoints = g.numMaterialPoints();
  const std::vector<int> pointPart = assignTets(g.mpNodes, nodePart);

  // Owned nodes in increasing global id, then ghosts in increasing global id.
  const GO nn = g.numNodes();
  std::vector<LO> localOf(static_cast<std::size_t>(nn), -1);
  for (GO i = 0; i < nn; ++i)
    if (nodePart[static_cast<std::size_t>(i)] == me) {
      localOf[static_cast<std::size_t>(i)] = static_cast<LO>(d.nodeGid.size());
      d.nodeGid.push_back(i);
    }
  d.numOwnedNodes = static_cast<LO>(d.nodeGid.size());
  std::vector<GO> ghosts;
  const GO np = g.numMaterialPoints();
  for (GO p = 0; p < np; ++p) {
    if (pointPart[static_cast<std::size_t>(p)] != me) continue;
    for (int a = 0; a < 4; ++a) {
      const GO n = g.mpNodes[static_cast<std::size_t>(4 * p + a)];
      if (nodePart[static_cast<std::size_t>(n)] != me) ghosts.push_back(n);
    }
  }
  std::sort(ghosts.begin(), ghosts.end());
  ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
  for (GO n : ghosts) {
    localOf[static_cast<std::size_t>(n)] = static_cast<LO>(d.nodeGid.size());
    d.nodeGid.push_back(n);
  }
  const std::size_t nl = d.nodeGid.size(), no = static_cast<std::size_t>(d.numOwnedNodes);
  d.nodeX0.resize(3 * no);
  d.nodeBody.resize(no);
  d.nodeRegion.resize(no);
  for (std::size_t i = 0; i < no; ++i) {
    const std::size_t gi = static_cast<std::size_t>(d.nodeGid[i]);
    for (int c = 0; c < 3; ++c) d.nodeX0[3 * i + c] = g.nodeX[3 * gi + c];
    d.nodeBody[i] = g.nodeBody[gi];
    d.nodeRegion[i] = g.nodeRegion[gi];
  }

  // Material points.
  for (GO p = 0; p < np; ++p) {
    if (pointPart[static_cast<std::size_t>(p)] != me) continue;
    const std::size_t sp = static_cast<std::size_t>(p);
    d.mpGid.push_back(p);
    for (int c = 0; c < 3; ++c) d.mpX.push_back(g.mpX[3 * sp + c]);
    d.mpVolume0.push_back(g.mpVolume[sp]);
    d.mpSpacing.push_back(g.mpSpacing[sp]);
    d.mpRegion.push_back(g.mpRegion[sp]);
    d.mpBody.push_back(g.mpBody[sp]);
    for (int a = 0; a < 4; ++a) d.mpNodes.push_back(localOf[static_cast<std::size_t>(g.mpNodes[4 * sp + a])]);
  }
  d.mpVolume = d.mpVolume0;
  d.mpF.assign(9 * d.mpGid.size(), 0.0);
  for (std::size_t p = 0; p < d.mpGid.size(); ++p) d.mpF[9 * p] = d.mpF[9 * p + 4] = d.mpF[9 * p + 8] = 1.0;
  d.mpMass.assign(d.mpGid.size(), 0.0);
  d.mpDensity.assign(d.mpGid.size(), 0.0);
  d.mpMaterial.assign(d.mpGid.size(), -1);

  // Owned surface nodes.
  for (std::size_t s = 0; s < g.surfaceNode.size(); ++s) {
    const std::size_t n = static_cast<std::size_t>(g.surfaceNode[s]);
    if (nodePart[n] != me) continue;
    d.surfaceNode.push_back(localOf[n]);
    d.surfaceArea.push_back(g.surfaceArea[s]);
    for (int c = 0; c < 3; ++c) d.surfaceNormal.push_back(g.surfaceNormal[3 * s + c]);
    for (int c = 0; c < 3; ++c) d.surfaceAreaVector.push_back(g.surfaceAreaVector[3 * s + c]);
    if (!g.surfaceSetOffsets.empty()) {
      if (d.surfaceSetOffsets.empty()) d.surfaceSetOffsets.push_back(0);
      for (std::int64_t e = g.surfaceSetOffsets[s]; e < g.surfaceSetOffsets[s + 1]; ++e) {
        d.surfaceSetIds.push_back(g.surfaceSetIds[static_cast<std::size_t>(e)]);
        d.surfaceSetFractions.push_back(g.surfaceSetFractions[static_cast<std::size_t>(e)]);
      }
      d.surfaceSetOffsets.push_back(static_cast<std::int64_t>(d.surfaceSetIds.size()));
    }
  }

  for (std::size_t t = 0; 3 * t < g.surfaceTriangles.size(); ++t) {
    const std::int64_t* v = &g.surfaceTriangles[3 * t];
    if (nodePart[v[0]] == me || nodePart[v[1]] == me || nodePart[v[2]] == me)
      for (int k = 0; k < 3; ++k) d.surfaceTriangles.push_back(static_cast<GO>(v[k]));
  }

  const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  d.ownedNodeMap = Teuchos::rcp(new map_t(invalid, Teuchos::ArrayView<const GO>(d.nodeGid.data(), d.numOwnedNodes), 0, comm));
  d.overlapNodeMap = Teuchos::rcp(new map_t(invalid, Teuchos::ArrayView<const GO>(d.nodeGid.data(), nl), 0, comm));
  d.ownedPointMap = Teuchos::rcp(new map_t(invalid, Teuchos::ArrayView<const GO>(d.mpGid.data(), d.mpGid.size()), 0, comm));
  d.nodeImporter = Teuchos::rcp(new import_t(d.ownedNodeMap, d.overlapNodeMap));
  return d;
}

DistributionStats distributionStats(const LocalDiscretization& d) {
  DistributionStats s;
  const GO owned = d.numOwnedNodes, pts = d.numPoints(), ghosts = d.numOverlapNodes() - d.numOwnedNodes;
  Teuchos::reduceAll(*d.comm, Teuchos::REDUCE_MIN, owned, Teuchos::outArg(s.ownedNodesMin));
  Teuchos::reduceAll(*d.comm, Teuchos::REDUCE_MAX, owned, Teuchos::outArg(s.ownedNodesMax));
  Teuchos::reduceAll(*d.comm, Teuchos::REDUCE_MIN, pts, Teuchos::outArg(s.pointsMin));
  Teuchos::reduceAll(*d.comm, Teuchos::REDUCE_MAX, pts, Teuchos::outArg(s.pointsMax));
  Teuchos::reduceAll(*d.comm, Teuchos::REDUCE_SUM, ghosts, Teuchos::outArg(s.ghostNodesTotal));
  return s;
}

}  // namespace hotm
