#include "contact/Hotm_BodyContact.hpp"

#include <Teuchos_CommHelpers.hpp>

#include "boundary/Hotm_SurfaceState.hpp"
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
  // up to 2.8 h away, is not enough: that band switched surface tension off around the whole neck of two
  // coalescing drops and stalled them.
  const auto& off = c.offsets();
  const auto& nodes = c.nodes();
  const auto& x = c.nodePositions();
  if (!fields.has("contact_held")) fields.add("contact_held", 1, false, false);
  held_.assign(static_cast<std::size_t>(d.numOverlapNodes()), 0);
  {
    auto k = fields.overlap("contact_points").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < d.numOverlapNodes(); ++i) k(i, 0) = 0.0;
    for (LO p = 0; p < d.numPoints(); ++p) {
      const int own = pointGroup_[p];
      const double delta = distance_ * d.mpSpacing[p], delta2 = delta * delta;
      for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
        const LO a = nodes[e];
        if (nodeGroup_[a] == own) continue;
        held_[a] = 1;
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
  {
    auto k = fields.overlap("contact_held").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < d.numOverlapNodes(); ++i) k(i, 0) = held_[i];
  }
  fields.sumIntoOwners("contact_points");
  fields.sumIntoOwners("contact_held");
  const std::size_t ns = d.surfaceNode.size();
  surfaceContact_.assign(ns, 0);
  surfaceHeld_.assign(ns, 0);
  long long loc[4] = {diag.captures, diag.overflow, 0, diag.foreignEntries}, glob[4];
  localHeld_ = 0;
  {
    auto k = fields.owned("contact_points").getLocalViewHost(Tpetra::Access::ReadOnly);
    auto h = fields.owned("contact_held").getLocalViewHost(Tpetra::Access::ReadOnly);
    for (std::size_t s = 0; s < ns; ++s) {
      if (k(d.surfaceNode[s], 0) > 0) {
        surfaceContact_[s] = 1;
        ++loc[2];
      }
      if (h(d.surfaceNode[s], 0) > 0) {
        surfaceHeld_[s] = 1;
        ++localHeld_;
      }
    }
  }
  localMasked_ = loc[2];
  Teuchos::reduceAll(*d.comm, Teuchos::REDUCE_SUM, 4, loc, glob);
  seizures_ += glob[0];
  overflow_ += glob[1];
  surfaceInContact_ = glob[2];
  crossEntries_ = glob[3];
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

void BodyContact::maskSurface(SurfaceState& s, bool held) const {
  const std::vector<char>& mask = held ? surfaceHeld_ : surfaceContact_;
  if ((held ? localHeld_ : localMasked_) == 0 || mask.size() != s.count) return;
  std::vector<double>& area = area_[held];
  std::vector<double>& areaVector = areaVector_[held];
  area.assign(s.area, s.area + s.count);
  if (s.areaVector) areaVector.assign(s.areaVector, s.areaVector + 3 * s.count);
  for (std::size_t k = 0; k < s.count; ++k)
    if (mask[k]) {
      area[k] = 0.0;
      if (s.areaVector) areaVector[3 * k] = areaVector[3 * k + 1] = areaVector[3 * k + 2] = 0.0;
    }
  s.area = area.data();
  if (s.areaVector) s.areaVector = areaVector.data();
}

}  // namespace hotm
