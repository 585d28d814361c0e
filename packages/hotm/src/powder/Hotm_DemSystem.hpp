#pragma once
// Step 2 of the paper's sec. 2: the discrete element method on rigid particles (single spheres and multisphere
// clumps as rigid bodies with their principal inertia). Normal contact Hertz (with Tsuji's restitution damping)
// or linear spring-dashpot; optional Coulomb-limited tangential friction; gravity; the substrate top as the floor;
// walls or periodic sides in x and y. Velocity Verlet on flat arrays; contacts from a Verlet list (skin) built on
// a cell grid. Formulas: docs/powder_bed.md and ../shared/reference/verification_formulas.md sec. 5.
#include <array>
#include <cstdint>
#include <vector>

#include "powder/Hotm_ParticleShape.hpp"
#include "powder/Hotm_RandomInsertion.hpp"

namespace hotm::powder {

enum class ContactModel { Hertz, LinearSpringDashpot };

struct DemParameters {
  ContactModel model = ContactModel::Hertz;
  double youngsModulus = 0;      // Pa (Hertz)
  double poissonRatio = 0.3;     // - (Hertz)
  double normalStiffness = 0;    // N/m (linear spring-dashpot)
  double restitution = 0.5;      // -, normal coefficient of restitution in (0, 1]
  double friction = 0;           // -, Coulomb sliding friction (0: none)
  double density = 0;            // kg/m^3 of the particles' material
  std::array<double, 3> gravity{0, 0, -9.81};  // m/s^2
  double backgroundDamping = 0;  // 1/s, a drag -c m v on every particle (0: none)
  bool periodic = false;         // x and y periodic; otherwise walls at lower/upper x and y
  bool floor = true;             // a plane at lower[2] (the substrate top)
  bool sideWalls = true;         // walls in x and y when not periodic (off for free collisions in tests)
  std::array<double, 3> lower{}, upper{};  // m; upper[2] is not a wall
  double timeStep = 0;           // s
};

// Effective modulus E* of two bodies of the same material, E / (2 (1 - nu^2)) (Pa).
double effectiveModulus(const DemParameters& p);
// Hertz contact time of a head-on impact at speed v (s): 2.868 (m*^2 / (R* E*^2 v))^(1/5).
double hertzContactTime(double mStar, double rStar, double eStar, double v);
// Linear spring-dashpot contact time (s): pi / (omega0 sqrt(1 - zeta^2)), omega0 = sqrt(k / m*).
double linearContactTime(double mStar, double k, double restitution);
// The coefficient c of the Hertz contact's damping force -c sqrt(S_n m*) v_n (S_n = 2 E* sqrt(R* delta), Tsuji's
// form) for which a collision restitutes e: from the nondimensional contact, which depends on c only. Tsuji's
// closed form 2 sqrt(5/6) |beta| (beta = ln e / sqrt(ln^2 e + pi^2)) gives 0.55 for e = 0.5 with the force clipped at 0.
double hertzDampingCoefficient(double restitution);
// Damping ratio zeta = -ln e / sqrt(pi^2 + ln^2 e) of the linear model.
double dampingRatio(double restitution);
// The restitution that DemSystem's velocity Verlet gives a head-on linear spring-dashpot contact of damping ratio
// zeta at omega0 dt = omegaDt (the discrete contact integrated as step() does, mean over four starting phases).
double verletLinearRestitution(double zeta, double omegaDt);
// The damping ratio for which that discrete contact restitutes e (at omegaDt; bisection). Velocity Verlet with
// the continuous zeta restitutes e - 4.6e-3 for e = 0.5 at dt = 0.05 t_c; this one gives e. -1 if none exists.
double verletDampingRatio(double restitution, double omegaDt);

class DemSystem {
 public:
  DemSystem(const std::vector<ParticleShape>& shapes, const std::vector<Pose>& poses, const DemParameters& p);

  void setVelocity(std::size_t body, const std::array<double, 3>& v);
  void setAllVelocities(const std::array<double, 3>& v);  // every body (one force evaluation, not one per body)
  void step();  // one time step

  std::size_t numBodies() const { return mass_.size(); }
  std::size_t numSpheres() const { return sRad_.size(); }
  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  std::int64_t contactChecks() const { return checks_; }  // sphere-pair and sphere-wall distance tests, in total
  std::int64_t listBuilds() const { return builds_; }
  const DemParameters& parameters() const { return p_; }

  std::array<double, 3> position(std::size_t b) const { return {x_[3 * b], x_[3 * b + 1], x_[3 * b + 2]}; }
  std::array<double, 3> velocity(std::size_t b) const { return {v_[3 * b], v_[3 * b + 1], v_[3 * b + 2]}; }
  std::array<double, 4> orientation(std::size_t b) const { return {q_[4 * b], q_[4 * b + 1], q_[4 * b + 2], q_[4 * b + 3]}; }
  double mass(std::size_t b) const { return mass_[b]; }
  // Poses with x and y wrapped into the box when periodic.
  std::vector<Pose> poses() const;
  // World position (3 entries) and radius of sphere s; its body.
  const double* spherePosition(std::size_t s) const { return &sx_[3 * s]; }
  double sphereRadius(std::size_t s) const { return sRad_[s]; }
  std::size_t sphereBody(std::size_t s) const { return sBody_[s]; }

  double kineticEnergy() const;  // J, translational and rotational
  double rmsSpeed() const;       // m/s, sqrt(2 * translational kinetic energy / total mass)
  // The fraction of the bodies touching, or closer than `gap` to, another particle, the floor or a wall (m).
  double supportedFraction(double gap) const;
  double skin() const { return skin_; }  // m, the Verlet list's skin
  double maxSpeed() const;  // m/s, the fastest body's speed
  int contactCount(std::size_t b) const { return contacts_[b]; }

 private:
  void updateSpheres();
  void angularVelocity(std::size_t b, const double* L, double* w) const;
  void buildList();
  void computeForces();
  // The normal force of a sphere pair (N), > 0 repulsive; vn the normal relative velocity (m/s), < 0 approaching.
  double normalForce(double mStar, double rStar, double delta, double vn) const;
  // The linear spring-dashpot force averaged over the time step's cell around now (delta may be < 0: apart now,
  // in contact within dt/2).
  double linearForce(double mStar, double delta, double vn) const;
  double linearDampingRatio(double mStar) const;  // of the discrete contact, from the table over omega0 dt
  void addContact(std::size_t pair, std::size_t i, std::size_t j, const double n[3], double delta, const double cp[3],
                  const double shift[3]);
  void addWall(std::size_t s, const double n[3], double delta);

  DemParameters p_;
  double eStar_ = 0, hertzDamp_ = 0;
  mutable std::vector<double> linZeta_;  // verletDampingRatio at omega0 dt = i * kLinTableStep, < 0: not yet computed
  // bodies
  std::vector<double> x_, v_, f_, t_, L_, w_, q_, mass_, invI_;  // invI_: body-frame principal inverse inertia
  std::vector<double> vHalf_, lHalf_;  // scratch: the half-step velocities and angular momenta
  std::vector<char> clump_;
  std::vector<double> bodyReach_;  // m, from the centre of mass to the farthest sphere surface
  std::vector<int> contacts_;
  // spheres
  std::vector<std::size_t> sBody_;
  std::vector<double> sOff_, sRad_, sx_, sRef_;
  double rMax_ = 0, rMin_ = 0, skin_ = 0;
  // Verlet list: pairs of spheres with the periodic shift (m) added to the second's position
  std::vector<std::uint32_t> pairI_, pairJ_;
  std::vector<double> pairShift_;
  std::vector<double> pairMStar_, pairRStar_;  // per pair: reduced mass (kg) and radius (m)
  double time_ = 0;
  std::int64_t steps_ = 0, checks_ = 0, builds_ = 0;
};

}  // namespace hotm::powder
