// The 6-DOF physics of one vessel (DESIGN.md §4.1): a Bullet rigid body (double precision,
// kept behind a pimpl: no Bullet type in this header) driven by the hydro/ force models.
//
// One step() = exactly one fixed Bullet step (stepSimulation(dt, 0)):
//   1. the thrusters' lags advance over dt (ThrusterBank::step; battery charge integrated);
//   2. in Bullet's internal PRE-tick callback, from the current pose and velocity:
//        net = hull (buoyancy, drag, resistance, C_A, damping; HullModel::compute)
//            + thrusters (end-of-step thrust) + wind (WindModel, if any) + gravity m g
//            + external (set_external_force_N) + HullModel::frame_terms,
//      the list of force terms of engine/sim/src/force_terms.hpp (one small type each),
//      scaled per body axis by HullModel::added_mass_scaled (the stable added-mass scheme of
//      DESIGN.md §4.2: world gravity is ZERO so that gravity passes through the same scaling),
//      applied as a central force and a torque;
//   3. Bullet integrates (semi-implicit Euler), resolves contacts with the quays;
//   4. the new state is checked: a non-finite value or an absurd speed (|v| > 50 m/s,
//      |w| > 50 rad/s) throws PhysicsError naming the time and the quantity, so no NaN ever
//      reaches telemetry.
// Bullet's own damping is zero, sleeping is disabled, its gyroscopic term is off (the hull
// model's frame_terms supply -w x I w so that the added-mass scaling stays exact).
//
// Quays: each polygon of quays_N (x north, y east, closed implicitly, land inside) becomes one
// static box per edge (1 m thick, on the land side of the edge, from 2 m above the water to
// 10 m below; as thick as the land behind the edge where that is thinner, but at least 0.25 m,
// centred on the land, so that a thin pier is still a wall). The vessel's collision shape is the
// convex hull of its sections. A collision is counted each time the vessel comes into contact with
// a quay (contact begins).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "usvsim/hydro/current.hpp"
#include "usvsim/hydro/hull.hpp"
#include "usvsim/hydro/thruster.hpp"
#include "usvsim/hydro/vessel.hpp"
#include "usvsim/hydro/waves.hpp"
#include "usvsim/hydro/wind.hpp"

namespace usvsim {

// A physics blow-up: non-finite state or an absurd velocity.
class PhysicsError : public std::runtime_error {
 public:
  PhysicsError(double t, std::string quantity, const std::string& detail);
  [[nodiscard]] double time() const { return t_; }
  [[nodiscard]] const std::string& quantity() const { return quantity_; }

 private:
  double t_;
  std::string quantity_;
};

// The environment the vessel sees; all pointers may be null (calm, no current, no wind) and
// must outlive the world. The wind model is only read: its owner steps its gusts.
struct EnvironmentModels {
  const hydro::WaveField* waves = nullptr;
  const hydro::CurrentModel* current = nullptr;
  const hydro::WindModel* wind = nullptr;
  hydro::FluidProperties fluid;
};

using QuayList = std::vector<std::vector<Eigen::Vector2d>>;  // N-frame polygons (m)

// Initial pose of the reference point. Unset z / roll / pitch: the floating equilibrium
// (compute_hydrostatics). The vessel starts at rest except for the surge speed u.
struct InitialPose {
  double x_N = 0.0, y_N = 0.0;        // m
  double psi = 0.0;                   // rad, heading
  std::optional<double> z_N;          // m, reference-point depth
  std::optional<double> roll, pitch;  // rad
  double u = 0.0;                     // m/s, initial surge speed (through the ground)
};

// Reference-point state for telemetry.
struct ReferenceState {
  Eigen::Vector3d p_NR_N = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();     // rad, ZYX Euler (roll, pitch, yaw)
  Eigen::Vector3d v_NR_B = Eigen::Vector3d::Zero();  // m/s, (u, v, w) at the reference point
  Eigen::Vector3d w_NB_B = Eigen::Vector3d::Zero();  // rad/s, (p, q, r)
  Eigen::Quaterniond q_NB = Eigen::Quaterniond::Identity();
};

// The mutable state of a PhysicsWorld, for checkpoints (Simulation::state(), sim_state.hpp): the
// rigid body as Bullet holds it (transform, velocities and the interpolation transform and
// velocities, every double copied bit for bit), the thruster bank (commands, lags, battery
// integral), the clock, the held external force, the last step's diagnostics and the contact
// bookkeeping. What it does not hold: Bullet's contact manifolds (the warm-start impulses of
// touching points). restore() clears the body's broadphase pairs so that the next step rebuilds
// them from the restored pose; a restored run is therefore bit-exact when no contact point
// existed at save time (`no_contact_points`), and physically consistent but not bit-exact when
// the vessel was touching or within Bullet's contact margin of a quay.
struct PhysicsState {
  explicit PhysicsState(const hydro::ThrusterBank& bank) : thrusters(bank) {}
  Eigen::Matrix3d R_NB = Eigen::Matrix3d::Identity();  // body basis
  Eigen::Vector3d p_NC_N = Eigen::Vector3d::Zero();    // m, CG
  Eigen::Matrix3d interp_R_NB = Eigen::Matrix3d::Identity();
  Eigen::Vector3d interp_p_NC_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_NC_N = Eigen::Vector3d::Zero();  // m/s
  Eigen::Vector3d w_NB_N = Eigen::Vector3d::Zero();  // rad/s
  Eigen::Vector3d interp_v_NC_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d interp_w_NB_N = Eigen::Vector3d::Zero();
  hydro::ThrusterBank thrusters;
  double t = 0.0;
  Eigen::Vector3d external_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d external_M_N = Eigen::Vector3d::Zero();
  hydro::HullDiagnostics diag;
  hydro::RadiationState rad;  // the hull's radiation memory (hull.hpp)
  hydro::Wrench applied;
  int collisions = 0;
  bool contact = false;
  bool no_contact_points = true;  // no contact manifold point at save time: restore is exact
};

// What every PhysicsWorld of one vessel, water and harbour shares and that no step changes, built
// once (compile() builds one per Model): the vessel, its hull model (strips, hydrostatics, the
// roll radiation fit, the reflection drift's tables), the Bullet collision shape of the hull
// and a box shape with its pose for each quay edge. Immutable after construction: worlds in
// several threads, or in processes forked after it was built, share one.
class PhysicsModel {
 public:
  // The hull uses vessel.hydrostatics as given (load_vessel computes them for `fluid`). Throws
  // std::invalid_argument for unusable parameters, hydrostatics not computed, inertia not
  // positive or a quay polygon of fewer than 3 vertices.
  PhysicsModel(const hydro::VesselParams& vessel, const hydro::FluidProperties& fluid,
               const QuayList& quays);
  ~PhysicsModel();
  PhysicsModel(const PhysicsModel&) = delete;
  PhysicsModel& operator=(const PhysicsModel&) = delete;

  [[nodiscard]] const hydro::VesselParams& vessel() const;
  [[nodiscard]] const hydro::HullModel& hull() const;
  [[nodiscard]] const hydro::FluidProperties& fluid() const;

 private:
  friend class PhysicsWorld;
  struct Impl;
  std::unique_ptr<const Impl> impl_;
};

class PhysicsWorld {
 public:
  // A world of a compiled PhysicsModel (shared, kept alive by the world); env.fluid must be the
  // model's. Throws std::invalid_argument for dt outside (0, 0.1].
  PhysicsWorld(std::shared_ptr<const PhysicsModel> model, const EnvironmentModels& env, double dt,
               const InitialPose& pose = {});
  // The same with a PhysicsModel of its own, built from vessel, env.fluid and quays (see
  // PhysicsModel for what it throws).
  PhysicsWorld(const hydro::VesselParams& vessel, const EnvironmentModels& env,
               const QuayList& quays, double dt, const InitialPose& pose = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Thruster commands (N), in the vessel's thruster order; held until changed.
  void set_thruster_commands(std::span<const double> commands_N);
  // An external force (N) through the CG and moment (N m), both in N, held until changed and
  // applied with the other forces (through the added-mass scaling): a mooring line in tests and
  // tools.
  void set_external_force_N(const Eigen::Vector3d& F_N,
                            const Eigen::Vector3d& M_N = Eigen::Vector3d::Zero());
  // One fixed step of dt. Throws PhysicsError on a blow-up (the world is then unusable).
  void step();
  // Checkpoints (see PhysicsState). restore() takes a state saved from a world built from the
  // same vessel, environment, quays and dt; it throws std::invalid_argument when the thruster
  // count differs.
  [[nodiscard]] PhysicsState save() const;
  void restore(const PhysicsState& s);

  [[nodiscard]] double time() const;
  [[nodiscard]] double dt() const;
  [[nodiscard]] hydro::BodyState body() const;     // CG state
  [[nodiscard]] ReferenceState reference() const;  // reference-point pose and velocities
  [[nodiscard]] const hydro::ThrusterBank& thrusters() const;
  [[nodiscard]] int collisions() const;   // contact events with quays so far
  [[nodiscard]] bool in_contact() const;  // touching a quay after the last step
  [[nodiscard]] bool finite() const;      // the state is finite
  [[nodiscard]] const hydro::HullModel& hull() const;
  [[nodiscard]] const hydro::HullDiagnostics& hull_diagnostics() const;  // of the last step
  [[nodiscard]] const hydro::Wrench& applied_wrench() const;  // last scaled wrench (CG, B)
  // The force terms of the step (engine/sim/src/force_terms.hpp), in the order of their sum, and
  // each one's wrench of the last step (about the CG, in B, before the added-mass scaling).
  [[nodiscard]] static std::span<const std::string_view> force_term_names();
  [[nodiscard]] const hydro::Wrench& force_term(size_t i) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ZYX Euler angles (roll, pitch, yaw) of R_NB.
Eigen::Vector3d euler_zyx(const Eigen::Quaterniond& q_NB);

}  // namespace usvsim
