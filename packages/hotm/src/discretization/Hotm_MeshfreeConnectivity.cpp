#include "discretization/Hotm_MeshfreeConnectivity.hpp"

#include "core/Hotm_HugePages.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numeric>

namespace hotm {

ParameterSchema MeshfreeParameters::schema() {
  ParameterSchema s("Local max-entropy (LME) shape functions and their supports (paper sec. 3.1; Arroyo & Ortiz 2006).");
  s.addDouble("Gamma", 1.8, "Locality gamma of beta = gamma / h^2, h the nodal spacing at the point (mean distance of "
                            "the nearest nodes); larger is more local (gamma -> infinity: linear finite elements).", "-")
      .greaterThan(0).atMost(30);
  s.addDouble("Support Tolerance", 1e-6, "Nodes with exp(-beta r^2) below this are left out of a support: the cut-off "
                                         "radius is h sqrt(-ln(tol)/gamma).", "-")
      .greaterThan(0).lessThan(1);
  s.addDouble("Newton Tolerance", 1e-12, "Newton on the Lagrange multiplier stops when |sum_a N_a (x - x_a)| <= tol * h.", "-")
      .greaterThan(0).lessThan(1e-3);
  s.addInt("Maximum Newton Iterations", 50, "Newton iterations per point and step before the point is reported.").positive();
  s.addDouble("Support Growth", 1.5, "Factor by which the support radius of a point with too few nodes, or outside the "
                                     "convex hull of its nodes, is enlarged per retry.", "-")
      .greaterThan(1);
  s.addInt("Support Retries", 3, "Enlargements tried before the run stops for a point without valid shape functions.").nonNegative();
  s.addString("Contact", "Seizing",
              "Supports across bodies (docs/contact.md). Seizing: a material point's support holds its own body's "
              "nodes and those of the bodies it has seized, a body being seized when one of its nodes within the "
              "point's radius approaches the point (paper eq. 28); kept from then on. Welded: every node within the "
              "radius, whatever its body (bodies closer than a support radius conduct heat and stick from step 0).")
      .oneOf({"Seizing", "Welded"});
  s.addDouble("Contact Distance", 0.5,
              "With Contact = Seizing: a point seizes another body only where that body's nodes in its radius come "
              "closer than this to its own body's nodes (the meshes touch), in units of the point's spacing h; at "
              "least the gap the meshes were made with (docs/contact.md). 1e300: the paper's eq. 28 within the "
              "support radius alone.", "-")
      .greaterThan(0);
  {
    ParamSpec& w = s.addDoubleArray("Welded Body Pairs",
                                    "Pairs of body ids (b0 b1 b0' b1' ...; integers, the point field body_id) that share "
                                    "supports from the start as if one body, with Contact = Seizing. Absent: none.", "-");
    w.check = [](const Teuchos::ParameterList& l) -> std::string {
      if (!l.isParameter("Welded Body Pairs")) return "";
      const auto& a = l.get<Teuchos::Array<double>>("Welded Body Pairs");
      if (a.size() % 2 != 0) return "\"Welded Body Pairs\" has " + std::to_string(a.size()) + " entries, not a list of pairs";
      for (double v : a)
        if (!(v >= 0) || v != std::floor(v) || v > 2e9) return "\"Welded Body Pairs\" holds " + std::to_string(v) + ", not a body id (an integer >= 0)";
      return "";
    };
  }
  s.addDouble("Ghost Skin", 1.0, "Extra width of the ghost-node layer in units of the largest h; ghosts are re-found "
                                 "when some node has moved more than half of it.", "-")
      .greaterThan(0);
  return s;
}

MeshfreeParameters MeshfreeParameters::fromList(const Teuchos::ParameterList& p) {
  MeshfreeParameters m;
  m.lme.gamma = p.get<double>("Gamma");
  m.lme.supportTolerance = p.get<double>("Support Tolerance");
  m.lme.newtonTolerance = p.get<double>("Newton Tolerance");
  m.lme.maxNewtonIterations = p.get<int>("Maximum Newton Iterations");
  m.supportGrowth = p.get<double>("Support Growth");
  m.supportRetries = p.get<int>("Support Retries");
  m.ghostSkin = p.get<double>("Ghost Skin");
  m.contact = p.get<std::string>("Contact") == "Seizing";
  m.contactDistance = p.get<double>("Contact Distance");
  if (p.isParameter("Welded Body Pairs"))
    for (double v : p.get<Teuchos::Array<double>>("Welded Body Pairs")) m.weldedPairs.push_back(static_cast<long long>(v));
  return m;
}

ConnectivityDiagnostics MeshfreeConnectivity::rebuild(const double* points, const double* spacing, const GO* pointGid,
                                                      std::size_t np, const double* nodes, const GO* nodeGid,
                                                      std::size_t nn, const ContactSupportInput* contact) {
  static std::atomic<std::uint64_t> rebuilds{0};  // unique in the process: a new connectivity at an old address differs
  generation_ = ++rebuilds;
  nodeX_.assign(nodes, nodes + 3 * nn);
  ConnectivityDiagnostics diag;
  diag.points = static_cast<long long>(np);
  if (lambda_.size() != 3 * np) lambda_.assign(3 * np, 0.0);
  if (radiusFactor_.size() != np) radiusFactor_.assign(np, 1.0);

  // Search over the nodes in increasing global id: rows come out sorted by global id, so every sum over a
  // support runs in the same order on any number of ranks.
  order_.resize(nn);
  std::iota(order_.begin(), order_.end(), std::size_t(0));
  std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return nodeGid[a] < nodeGid[b]; });
  sortedNodes_.resize(3 * nn);
  for (std::size_t i = 0; i < nn; ++i)
    for (int c = 0; c < 3; ++c) sortedNodes_[3 * i + c] = nodes[3 * order_[i] + c];
  ContactSupportInput sortedContact;
  if (contact) {
    sortedGroup_.resize(nn);
    for (std::size_t i = 0; i < nn; ++i) sortedGroup_[i] = contact->nodeGroup[order_[i]];
    sortedContact = *contact;
    sortedContact.nodeGroup = sortedGroup_.data();
    if (contact->nodeVelocity) {
      sortedVelocity_.resize(3 * nn);
      for (std::size_t i = 0; i < nn; ++i)
        for (int c = 0; c < 3; ++c) sortedVelocity_[3 * i + c] = contact->nodeVelocity[3 * order_[i] + c];
      sortedContact.nodeVelocity = sortedVelocity_.data();
    }
  }

  radii_.resize(np);
  effSpacing_.resize(np);
  std::vector<LmeStatus> status(np);
  std::vector<int> iterations(np);
  // A point keeps an enlarged radius only for the step that needed it. A retry starts every point from the same
  // warm start as the first pass, so points that did not need it get bit-identical results (and so the same
  // results on any partition, whether or not another point of their rank needed a retry).
  std::fill(radiusFactor_.begin(), radiusFactor_.end(), 1.0);
  const std::vector<double> lambda0 = lambda_;
  for (int attempt = 0;; ++attempt) {
    // Enlarging a support means a wider kernel: the spacing seen by the LME (beta = gamma / h^2) grows with the
    // radius, or the kernel would still drop the added nodes as below Tol0.
    for (std::size_t p = 0; p < np; ++p) {
      effSpacing_[p] = radiusFactor_[p] * spacing[p];
      radii_[p] = cutoffRadius(effSpacing_[p], params_.lme);
    }
    const auto t0 = std::chrono::steady_clock::now();
    findNeighborsWithinRadius(kDefaultNeighborSearch, points, np, radii_.data(), sortedNodes_.data(), nn, lists_);
    if (contact) {
      // Seizures on the first pass only: a retry (and a restart's replay) filters with the slots as they are.
      if (attempt > 0) sortedContact.capture = false;
      const ContactSupportStats cs =
          filterContactSupports(sortedContact, points, effSpacing_.data(), params_.lme.gamma, sortedNodes_.data(), lists_);
      diag.contact.captures += cs.captures;
      diag.contact.overflow += cs.overflow;
      diag.contact.foreignEntries = cs.foreignEntries;
    }
    const std::size_t ne = lists_.indices.size();
    // Grow with headroom: the support sizes drift from step to step, and a reallocation of these arrays (2.8 kB
    // per point) would page-fault the whole new block in during the LME pass.
    // Fresh blocks are advised as huge pages (core/Hotm_HugePages: 7 times cheaper page faults per byte here).
    if (shape_.capacity() < ne) {
      reserveHuge(shape_, ne + ne / 4);
      reserveHuge(gradient_, 3 * (ne + ne / 4));
    }
    shape_.resize(ne);
    gradient_.resize(3 * ne);
    // The output storage (its first touch is page faults, on the first call about 2.8 kB per point) counts with
    // the search, so that the LME figure is the shape-function evaluation alone.
    const auto t2 = std::chrono::steady_clock::now();
    evaluateLmeBatch(params_.lme, np, points, effSpacing_.data(), sortedNodes_.data(), lists_.offsets.data(), lists_.indices.data(),
                     lambda_.data(), shape_.data(), gradient_.data(), iterations.data(), status.data());
    diag.searchSeconds += std::chrono::duration<double>(t2 - t0).count();
    diag.lmeSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
    bool anyBad = false;
    for (std::size_t p = 0; p < np; ++p) {
      // Newton that did not converge is treated as a bad support too: its gradients cannot be trusted (seen with
      // a point of a coarse mesh given the fine spacing of a nearby body).
      const bool bad = status[p] != LmeStatus::Converged;
      if (!bad) continue;
      if (attempt >= params_.supportRetries || status[p] == LmeStatus::InvalidInput) {
        diag.failedPoint = pointGid[p];
        diag.failure = std::string(toString(status[p])) + " with " + std::to_string(lists_.count(p)) +
                       " support nodes within " + std::to_string(radii_[p]) + " m after " + std::to_string(attempt) +
                       " enlargements";
        break;
      }
      radiusFactor_[p] *= params_.supportGrowth;
      ++diag.enlarged;
      anyBad = true;
    }
    if (diag.failedPoint >= 0 || !anyBad) break;
    lambda_ = lambda0;
    for (std::size_t p = 0; p < np; ++p)
      if (radiusFactor_[p] > 1.0) lambda_[3 * p] = lambda_[3 * p + 1] = lambda_[3 * p + 2] = 0.0;
  }
  maxRadius_ = 0;
  for (std::size_t p = 0; p < np; ++p) maxRadius_ = std::max(maxRadius_, radii_[p]);
  for (std::size_t p = 0; p < np; ++p) {
    diag.newtonIterations += iterations[p];
    diag.maxIterations = std::max(diag.maxIterations, iterations[p]);
    if (status[p] == LmeStatus::NotConverged) ++diag.notConverged;
  }
  offsets_ = lists_.offsets;
  if (nodes_.capacity() < lists_.indices.size()) nodes_.reserve(lists_.indices.size() + lists_.indices.size() / 4);
  nodes_.resize(lists_.indices.size());
  for (std::size_t e = 0; e < nodes_.size(); ++e) nodes_[e] = static_cast<LO>(order_[static_cast<std::size_t>(lists_.indices[e])]);
  diag.neighbors = static_cast<long long>(nodes_.size());
  return diag;
}

}  // namespace hotm
