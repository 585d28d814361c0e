#include "contact/Hotm_BodyContact.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <utility>

#include "boundary/Hotm_SurfaceState.hpp"
#include "contact/Hotm_JoinedGroups.hpp"
#include "core/Hotm_PointFields.hpp"
#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "parallel/Hotm_Distribution.hpp"
#include "parallel/Hotm_NodalFields.hpp"

namespace hotm {

BodyContact::BodyContact(std::vector<int> groups, double contactDistance, const LocalDiscretization& d,
                         NodalFields& fields, PointFields& points)
    : groups_(std::move(groups)), distance_(contactDistance) {
  points.add({"contact_bodies", kContactSlots, std::vector<double>(kContactSlots, -1.0), kPointOutput | kPointRestart, "-",
              "contact groups (bodies) this point has seized, -1 for a free slot (docs/contact.md)"});
  if (!fields.has("contact_points")) fields.add("contact_points", 1, true, false);
  pointGroup_.resize(d.mpBody.size());
  for (std::size_t p = 0; p < d.mpBody.size(); ++p) pointGroup_[p] = groups_[d.mpBody[p]];
}

const ContactSupportInput& BodyContact::input(const LocalDiscretization& d, NodalFields& fields, PointFields& points,
                                              bool velocities, bool capture) {
  // The ghosts' body ids (a ghost layer rebuild leaves them to the owners' import; done every time, it is cheap).
  fields.updateGhosts("body_id");
  const LO nl = d.numOverlapNodes();
  nodeGroup_.resize(static_cast<std::size_t>(nl));
  {
    auto b = fields.overlap("body_id").getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO i = 0; i < nl; ++i) nodeGroup_[i] = groups_[static_cast<std::size_t>(b(i, 0))];
  }
  in_ = ContactSupportInput{};
  in_.pointGroup = pointGroup_.data();
  in_.nodeGroup = nodeGroup_.data();
  in_.slots = points.data("contact_bodies");
  in_.capture = capture;
  in_.contactDistance = distance_;
  if (velocities) {
    fields.updateGhosts("velocity");
    auto v = fields.overlap("velocity").getLocalViewHost(Tpetra::Access::ReadOnly);
    velocity_.resize(3 * static_cast<std::size_t>(nl));
    for (LO i = 0; i < nl; ++i)
      for (int c = 0; c < 3; ++c) velocity_[3 * i + c] = v(i, c);
    in_.nodeVelocity = velocity_.data();
  } else {  // no mechanics: every body at rest, so touching bodies seize each other (the test's equality)
    velocity_.assign(3 * static_cast<std::size_t>(nl), 0.0);
    in_.nodeVelocity = velocity_.data();
  }
  return in_;
}

void BodyContact::update(const LocalDiscretization& d, NodalFields& fields, const MeshfreeConnectivity& c,
                         const ContactSupportStats& diag) {
  // A node is in contact where it touches the other body: a node of a seized body closer than the contact
  // distance of a point holding both (the seizing test's own criterion). Merely lying in another body's support,
  // up to 2.8 h away, is not enough: masking that band switched surface tension off on the whole outer surface of
  // the neck of two coalescing drops, the surface whose concave curvature drives coalescence.
  const auto& off = c.offsets();
  const auto& nodes = c.nodes();
  const auto& x = c.nodePositions();
  {
    auto k = fields.overlap("contact_points").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < d.numOverlapNodes(); ++i) k(i, 0) = 0.0;
    for (LO p = 0; p < d.numPoints(); ++p) {
      const int own = pointGroup_[p];
      const double delta = distance_ * d.mpSpacing[p], delta2 = delta * delta;
      for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
        const LO a = nodes[e];
        if (nodeGroup_[a] == own) continue;
        for (std::int64_t f = off[p]; f < off[p + 1]; ++f) {
          const LO b = nodes[f];
          if (nodeGroup_[b] != own) continue;
          double d2 = 0;
          for (int q = 0; q < 3; ++q) d2 += (x[3 * a + q] - x[3 * b + q]) * (x[3 * a + q] - x[3 * b + q]);
          if (d2 < delta2) {
            k(a, 0) += 1.0;
            k(b, 0) += 1.0;
          }
        }
      }
    }
  }
  fields.sumIntoOwners("contact_points");
  const std::size_t ns = d.surfaceNode.size();
  surfaceContact_.assign(ns, 0);
  long long loc[4] = {diag.captures, diag.overflow, 0, diag.foreignEntries}, glob[4];
  {
    auto k = fields.owned("contact_points").getLocalViewHost(Tpetra::Access::ReadOnly);
    for (std::size_t s = 0; s < ns; ++s)
      if (k(d.surfaceNode[s], 0) > 0) {
        surfaceContact_[s] = 1;
        ++loc[2];
      }
  }
  localMasked_ = loc[2];
  Teuchos::reduceAll(*d.comm, Teuchos::REDUCE_SUM, 4, loc, glob);
  seizures_ += glob[0];
  overflow_ += glob[1];
  surfaceInContact_ = glob[2];
  crossEntries_ = glob[3];
  // The joined groups from every point's seizures (its own group and the groups in its slots).
  std::vector<std::pair<int, int>> seized;
  for (std::size_t p = 0; in_.slots && p < pointGroup_.size(); ++p)
    for (int k = 0; k < kContactSlots; ++k)
      if (in_.slots[kContactSlots * p + k] >= 0)
        seized.emplace_back(pointGroup_[p], static_cast<int>(in_.slots[kContactSlots * p + k]));
  std::sort(seized.begin(), seized.end());
  seized.erase(std::unique(seized.begin(), seized.end()), seized.end());
  std::vector<int> pairs;
  for (const auto& pr : seized) {
    pairs.push_back(pr.first);
    pairs.push_back(pr.second);
  }
  joined_ = joinedGroups(static_cast<int>(groups_.size()), pairs, *d.comm);
}

BodyContact::BoundaryScope::BoundaryScope(const BodyContact* c, LocalDiscretization& d) {
  if (!c || c->surfaceContact_.size() != d.surfaceNode.size()) return;
  d_ = &d;
  saved_ = d.surfaceAreaVector;
  for (std::size_t k = 0; k < c->surfaceContact_.size(); ++k)
    if (c->surfaceContact_[k]) d.surfaceAreaVector[3 * k] = d.surfaceAreaVector[3 * k + 1] = d.surfaceAreaVector[3 * k + 2] = 0.0;
}

BodyContact::BoundaryScope::~BoundaryScope() {
  if (d_) d_->surfaceAreaVector.swap(saved_);
}

void BodyContact::maskSurface(SurfaceState& s) const {
  if (localMasked_ == 0 || surfaceContact_.size() != s.count) return;
  area_.assign(s.area, s.area + s.count);
  if (s.areaVector) areaVector_.assign(s.areaVector, s.areaVector + 3 * s.count);
  for (std::size_t k = 0; k < s.count; ++k)
    if (surfaceContact_[k]) {
      area_[k] = 0.0;
      if (s.areaVector) areaVector_[3 * k] = areaVector_[3 * k + 1] = areaVector_[3 * k + 2] = 0.0;
    }
  s.area = area_.data();
  if (s.areaVector) s.areaVector = areaVector_.data();
}

}  // namespace hotm
