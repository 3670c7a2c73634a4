// Path-following guidance behind one interface, GuidanceLaw, with two laws (chosen by the
// scenario key guidance.law, parsed into GuidanceLawKind):
//
//   l1       Park, Deyst & How's nonlinear guidance law (S. Park, J. Deyst, J. P. How, "A New
//            Nonlinear Guidance Logic for Trajectory Tracking", AIAA GNC 2004; "Performance and
//            Lyapunov Stability of a Nonlinear Path-Following Guidance Method", J. Guidance,
//            Control and Dynamics 30(6), 2007): a lateral acceleration computed from the COURSE
//            over ground (the velocity vector, not the heading), turned into a heading setpoint
//            with explicit crab (drift-angle) handling.
//   pursuit  A pursuit law, for comparison: the heading setpoint is the
//            bearing to the L1 reference point (pure pursuit of the L1 point with the bow).
//
// Both give the three setpoints of the paper's controller (section "Controller Design"): a
// heading setpoint, a surge-speed setpoint that is the mission speed reduced in corners, and a
// lateral-offset setpoint of zero (the lateral controller receives the cross-track error).
//
// Common to both, per update (angles in N, clockwise from north):
//   V      = ground speed |v_N|; course chi = atan2(v_E, v_N) when V >= min_course_speed,
//            else chi = psi (the course of a vessel at rest is undefined),
//   L1     = max(min_l1, damping * period * V / pi)   (the period/damping rule of PX4's ECL L1
//            position controller, ecl_l1_pos_controller: L1_ratio = damping * period / pi,
//            K_L1 = 4 damping^2; ArduPilot's AP_L1_Control uses the same, NAVL1_PERIOD /
//            NAVL1_DAMPING),
//   L1_eff = max(L1, |xte| / sin(max_intercept))      (ArduPilot's 45 deg intercept limit: far
//            from the path the reference point moves ahead so that the vessel intercepts at
//            no more than max_intercept instead of heading straight at the path),
//   P_ref  = the first point ahead of the closest point on the path (progress from
//            PathTracker) at Euclidean distance L1_eff from the vessel (Park et al., Fig. 1;
//            beyond the path end the path is extended straight), among the points the
//            tracker can reach ("fold rule"): a point on a later segment counts only if it
//            lies beyond the end normal of every segment from the tracker's current one to it,
//            which is how the tracker advances. Otherwise P_ref is the first point that does
//            not, closer than L1_eff. Near the path every point up to the crossing is
//            reachable and the rule does nothing (the paper's calm and current runs are
//            bit-identical with and without it). It acts when the route folds back inside the
//            L1_eff circle: a vessel thrown far off a leg near a hairpin, where the first
//            crossing is on a later leg that the tracker cannot follow the vessel to and a
//            vessel steered there never comes back (docs/studies/guidance_in_waves.md), and, more
//            mildly, a vessel a few metres off before a corner sharper than 90 degrees, whose
//            outgoing leg starts behind the incoming leg's end normal; with the rule the vessel
//            returns to the route ahead of its progress,
//   eta    = angle from the course chi to the line of sight to P_ref (+ = P_ref to starboard),
//   beta_m = wrap(chi - psi), the measured drift (crab) angle: the direction of the velocity
//            over ground in the body frame, atan2(v_B, u_B); beta = a first-order low-pass of
//            beta_m (time constant crab_filter_time, updated only while V >= min_course_speed).
//
// l1, per update of period dt:
//   a_cmd  = K V^2 / L1_eff sin(eta) + (1 - K/2) V^2 kappa,  K = 4 damping^2
//            The first term is Park's law (eq. 1 there has K = 2, i.e. damping = 1/sqrt(2)),
//            linearised on a straight line d'' + K (V/L1) d' + K (V/L1)^2 d = 0: natural
//            frequency 2 zeta V / L1 = 2 pi / period and damping ratio zeta = damping. The
//            second is a curvature feed-forward (kappa: signed path curvature at the closest
//            point, + right): Park et al. show that on a circle of radius R the vessel on the
//            circle sees sin(eta) = L1 / (2R), so K = 2 gives exactly a = V^2 / R; for K != 2
//            the circle would be followed at radius sqrt(R^2 + L1^2 (2/K - 1)) instead, and the
//            feed-forward restores R. It is zero on straight legs and when damping = 1/sqrt 2.
//   chi_d  = desired course, a state: chi_d += dt * (a_cmd / V) (the course rate the lateral
//            acceleration asks for), kept within +-max_course_lead of the estimated course
//            psi + beta (anti-windup when the vessel cannot turn as fast as asked); it starts at
//            the measured course, and while V < min_course_speed it is the bearing to P_ref.
//   psi_ref = chi_d - beta + heading_lead_time * a_cmd / V   (crab on)
//           = chi_d        + heading_lead_time * a_cmd / V   (crab off)
//            "heading = desired course - drift angle": in a cross current the vessel crabs,
//            its bow turned into the current by beta so that its COURSE follows chi_d. The last
//            term is a lead that cancels a first-order heading response of that time constant
//            (a heading loop psi' = (psi_ref - psi) / tau with tau = heading_lead_time then
//            turns the course at exactly a_cmd / V); 0 disables it.
//   With crab off the integrator in chi_d still absorbs the drift in steady state (zero
//   cross-track error), but only after a transient in which guidance, not the feed-forward,
//   has to find the crab angle.
//
// pursuit:
//   psi_ref = bearing to P_ref            (crab off: plain pursuit; the bow
//            points at P_ref, so the drift that a beam current causes is NOT removed by
//            guidance and the lateral-offset controller (bow thruster) has to; with the
//            kinematic vessel of the unit tests the steady offset is xte = -L1 Vc / U),
//   psi_ref = bearing to P_ref - beta     (crab on: the course points at P_ref).
//   a_cmd is still reported (the l1 formula) for comparison; pursuit does not use it.
//
// Surge-speed setpoint (both laws): u_ref = clamp(sqrt(corner_lateral_accel / kappa_max),
//                                                 min_speed_fraction * U, U),
// where kappa_max is the largest |curvature| of the path from the closest point to
// max(L1, U * lookahead_time) ahead (a steady turn at u on a radius 1/kappa needs a lateral
// acceleration u^2 kappa), U the mission speed. At the auto radius of path.hpp (R = U^2 /
// 0.25 m/s^2 = 7.84 m at 1.4 m/s) and the default 0.15 m/s^2 this gives 1.08 m/s in corners.
//
// Free of Bullet: guidance reads a GuidanceInput (measured pose and velocity over ground).
#pragma once

#include <memory>
#include <string_view>

#include "usvsim/guidance_params.hpp"  // GuidanceParams, GuidanceLawKind
#include "usvsim/path.hpp"

namespace usvsim {

// The L1 distance rule: max(min_l1, damping * period * ground_speed / pi), m.
[[nodiscard]] double l1_distance(const GuidanceParams& params, double ground_speed);
// Corner speed rule: clamp(sqrt(a / |kappa|), fraction * U, U), m/s.
[[nodiscard]] double corner_speed(const GuidanceParams& params, double mission_speed,
                                  double kappa_abs);

// Measured (or true) vessel state that guidance reads.
struct GuidanceInput {
  double x_N = 0.0;  // m, north position
  double y_N = 0.0;  // m, east position
  double psi = 0.0;  // rad, heading
  double v_N = 0.0;  // m/s, north velocity over ground
  double v_E = 0.0;  // m/s, east velocity over ground
  double dt = 0.0;   // s (>= 0), time since the previous update (0 on the first)
};

struct GuidanceOutput {
  double psi_ref = 0.0;             // rad, heading setpoint, in [-pi, pi)
  double u_ref = 0.0;               // m/s, surge-speed setpoint
  double lateral_offset_ref = 0.0;  // m, lateral-offset setpoint (always 0)
  double l1_distance = 0.0;         // m, L1_eff used this update
  double eta = 0.0;                 // rad, course to line-of-sight angle (+ starboard)
  double a_lat_cmd = 0.0;           // m/s^2, l1 lateral acceleration command (+ starboard)
  double course = 0.0;              // rad, course over ground used (= psi when slow)
  double course_ref = 0.0;          // rad, l1: desired course chi_d; pursuit: the bearing
  double drift = 0.0;               // rad, filtered drift angle beta (course - heading)
  double ground_speed = 0.0;        // m/s
  Eigen::Vector2d ref_point_N = Eigen::Vector2d::Zero();  // the L1 reference point
  double ref_s = 0.0;                // m, its arc length on the (extended) path
  bool ref_held = false;             // the fold rule held the reference point short of L1_eff
  double lookahead_curvature = 0.0;  // 1/m, kappa_max used for u_ref
  TrackPoint track;                  // xte, along-track s, path heading, curvature, finished
};

// A guidance law: one per run, holding its PathTracker; the path must outlive it.
// update() allocates nothing.
class GuidanceLaw {
 public:
  virtual ~GuidanceLaw() = default;
  GuidanceLaw& operator=(const GuidanceLaw&) = delete;

  // A copy with the same state (a Simulation checkpoint, sim_state.hpp); it follows the same path.
  [[nodiscard]] virtual std::unique_ptr<GuidanceLaw> clone() const = 0;

  [[nodiscard]] virtual GuidanceLawKind kind() const = 0;
  virtual void reset() = 0;
  virtual const GuidanceOutput& update(const GuidanceInput& in) = 0;
  [[nodiscard]] virtual const GuidanceOutput& last() const = 0;
  [[nodiscard]] virtual const PathTracker& tracker() const = 0;
  [[nodiscard]] virtual const GuidanceParams& params() const = 0;
  [[nodiscard]] virtual double mission_speed() const = 0;

 protected:
  GuidanceLaw() = default;
  GuidanceLaw(const GuidanceLaw&) = default;  // for clone()
};

// The law named by params.law. Throws std::invalid_argument naming the parameter when a value
// is out of range.
[[nodiscard]] std::unique_ptr<GuidanceLaw> make_guidance(const Path& path, double mission_speed,
                                                         const GuidanceParams& params);
std::unique_ptr<GuidanceLaw> make_guidance(Path&&, double, const GuidanceParams&) = delete;

}  // namespace usvsim
