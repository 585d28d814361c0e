#pragma once
// What a run keeps of the OTM seizing contact (docs/contact.md): the bodies' contact groups, the point state of
// the seizures (the point field "contact_bodies": output and restart), the nodes in contact and the surface
// nodes' loads switched off there. The supports themselves are filtered by contact/Hotm_ContactSupports inside
// MeshfreeConnectivity::rebuild; Simulation::reconnect calls input() before and update() after it.
#include <vector>

#include "contact/Hotm_ContactSupports.hpp"
#include "core/Hotm_Types.hpp"

namespace hotm {

struct LocalDiscretization;
struct SurfaceState;
class NodalFields;
class PointFields;
class MeshfreeConnectivity;

class BodyContact {
 public:
  // groups: contact group per body (contactGroups()). Registers "contact_bodies" (points) and "contact_points"
  // (nodes: in how many (point, node pair) the node touches another body, within the contact distance of a node
  // of that body in the point's support; > 0: in contact; output only).
  BodyContact(std::vector<int> groups, double contactDistance, const LocalDiscretization& d, NodalFields& fields,
              PointFields& points);

  // Collective (ghost updates). The filter's input for this reconnection: node groups and (with velocities; zero without)
  // the nodal velocities of the overlap copy; capture = false replays the saved seizures.
  const ContactSupportInput& input(const LocalDiscretization& d, NodalFields& fields, PointFields& points,
                                   bool velocities, bool capture);
  // Collective. After the rebuild: which nodes other bodies' points hold, the surface mask; the seizures of
  // this rebuild counted (diag: this rank's figures).
  void update(const LocalDiscretization& d, NodalFields& fields, const MeshfreeConnectivity& c,
              const ContactSupportStats& diag);
  // Surface loads act on free surface nodes only: the area and area vector of a surface node in contact are zero
  // in the state handed to them (buffers kept here; s.area may already be the other mask's buffer). held =
  // false (heat fluxes): touching nodes (contact_points > 0). held = true (tractions): also the nodes that a
  // point of another body holds in its support: the supports bridge the gap there, so for the mechanics the
  // merged body's free surface is where no other body's support reaches (the facing surfaces of two drops
  // under surface tension otherwise push them apart: measured, the neck stalled).
  void maskSurface(SurfaceState& s, bool held) const;

  // For its lifetime, d's surface area vectors are those of the free surface: zero on nodes in contact. The
  // integration corrections (thermal and mechanical) enforce sum_p V_p grad N_a = b_a; where the supports bridge
  // two facing surfaces, N_a spans both and their area vectors cancel, so b_a = 0 (measured: with the plain b_a a
  // hot and a cold block in contact drifted apart, 400/300 K -> 412/288 K in 36 us, instead of meeting at 350 K).
  class BoundaryScope {
   public:
    BoundaryScope(const BodyContact* c, LocalDiscretization& d);
    ~BoundaryScope();
    BoundaryScope(const BoundaryScope&) = delete;
    BoundaryScope& operator=(const BoundaryScope&) = delete;

   private:
    LocalDiscretization* d_ = nullptr;
    std::vector<double> saved_;
  };

  long long& seizures() { return seizures_; }      // global, over the run (restart counter)
  long long overflow() const { return overflow_; }  // global, over the run
  long long surfaceNodesInContact() const { return surfaceInContact_; }  // global, last rebuild
  long long crossEntries() const { return crossEntries_; }                // global, last rebuild

 private:
  std::vector<int> groups_, pointGroup_, nodeGroup_;
  std::vector<double> velocity_;
  std::vector<char> surfaceContact_, surfaceHeld_, held_;  // per owned surface node; held_: per overlap node
  mutable std::vector<double> area_[2], areaVector_[2];
  ContactSupportInput in_;
  double distance_ = 0.5;
  long long seizures_ = 0, overflow_ = 0, surfaceInContact_ = 0, crossEntries_ = 0, localMasked_ = 0, localHeld_ = 0;
};

}  // namespace hotm
