// Thrust allocation after the controller plugin: a control mixer (the study's small-angle
// mixer, or an exact constrained allocation on the real thruster geometry) and the delay
// compensator (paper.tex, "Control Mixer" and "Delay Compensator"), each switchable.
//
// Thrusters, in this order everywhere (Gamma = [F_SL, F_SR, F_B]):
//   0  F_SL  port ("left") stern thruster at (x_S, -y_ST), thrust along (cos a, +-sin a)
//   1  F_SR  starboard ("right") stern thruster at (x_S, +y_ST)
//   2  F_B   bow tunnel thruster at (x_BT, 0), thrust along +y_B (to starboard)
// Body frame FRD (x forward, y starboard, z down); positions are measured from the CG, and
// a yaw moment (about the CG) is positive when it turns the bow to starboard:
// Mz = x Fy - y Fx for a force (Fx, Fy) applied at (x, y).
//
// ---- mixer: paper ---------------------------------------------------------------------
// Small-angle assumption (paper): the toe-in a of the stern thrusters changes their
// forward force by cos(a) but their lateral force (sin a) and its moment are neglected.
// Then, in FRD,
//   Fx = cos(a) (F_SL + F_SR)
//   Fy = F_B
//   Mz = y_ST cos(a) (F_SL - F_SR) + x_BT F_B
// (port stern pushing forward at y = -y_ST gives +Mz; the bow thruster pushing to
// starboard at x = +x_BT gives +Mz). Solving for the thrusts:
//   F_SL = 1/(2 cos a) (Fx + (Mz - Fy x_BT) / y_ST)
//   F_SR = 1/(2 cos a) (Fx - (Mz - Fy x_BT) / y_ST)
//   F_B  = Fy
// The stern pair thus supplies Mz minus the bow thruster's own moment Fy x_BT. The paper
// prints "+ Fy x_BT": with FRD signs that would double the bow thruster's moment instead
// of compensating it, so the paper's F_B (or Fy) must be positive to port; usvsim keeps FRD
// and the minus sign, which recompose() inverts exactly (unit-tested).
//
// What the hull really receives from these thrusts (stern thrust lines toed in by a, at
// x_S = -|x_S| behind the CG) is B T with the effectiveness matrix
//   B = [ c        c        0    ]     c = cos a, s = sin a
//       [ s       -s        1    ]     k = y_ST c - |x_S| s   (true yaw arm of each stern)
//       [ k       -k        x_BT ]
// det B = 2 c (k - s x_BT): it vanishes where tan a = y_ST / (|x_S| + x_BT), 8.3 deg for the
// V2500 layout, where the differential stern thrust acts along the same line as the bow
// thruster. The paper's mixer composed with B maps the commanded (Fy, Mz) onto the
// delivered (Fy, Mz) with determinant (k - s x_BT) / (y_ST c): 1 at a = 0, 0 at 8.3 deg and
// negative beyond, where the heading and lateral loops fight (tools/toe_in_sweep.py).
//
// ---- mixer: exact ---------------------------------------------------------------------
// Constrained allocation on the asset's actual thruster positions, directions and limits:
//   minimise  || W (B T - tau) ||^2   subject to  T_min <= T <= T_max,
// W = diag(w_x, w_y, w_m). With three thrusters and three degrees of freedom B is square;
// away from det B = 0 the unconstrained optimum is T = B^-1 tau exactly (a commanded yaw
// moment is delivered as that moment, whatever the toe-in). The solver enumerates every
// active set of the box (each thruster free, at its lower or at its upper limit: 3^3 = 27
// cases), solves the free thrusters' normal equations in closed form, keeps the feasible
// candidates and returns the one with the smallest objective. The optimum of a convex QP
// is such a candidate (with its active set fixed, the free thrusters minimise the reduced
// problem), so this is the exact constrained optimum, found in a fixed number of operations,
// without iteration, tolerances on convergence or cycling, deterministically and without
// allocating; for three variables it is cheaper than an iterative active-set or
// bounded-variable least-squares method and has no failure modes. Sub-problems whose
// reduced normal matrix is singular are skipped (a minimiser on a face of lower dimension
// has the same objective). When the demand cannot be met, the weights set the priority:
// the default W = diag(1 /N, 100 /N, 300 /(N m)) makes a newton of sway or a third of a
// newton-metre of yaw moment cost as much as 100 N of surge (in the residual; squared in the
// cost), close to a strict priority: the allocator first keeps M_z (the heading loop), then
// F_y (the lateral loop; a newton-metre of yaw weighs three newtons of sway, about the stern
// pair's yaw arm of 0.3 m per newton), and gives up surge force; a vessel that slows down
// briefly keeps its heading, one whose heading is lost leaves the path. The weights are
// scenario keys (allocation.weights).
//
// ---- delay compensator ----------------------------------------------------------------
// The paper (after Zou et al. 2018) writes Gamma_bar = Gamma + tau_d Gamma_dot with
// tau_d = [0.5, 0.5, 0.25] s (= T_s / 4 with settling times 2 s stern, 1 s bow): the lead
// zero (1 + tau_d s) cancels the thrusters' first-order lag 1 / (1 + tau s) when
// tau_d = tau. A pure derivative amplifies measurement noise without bound (its gain at
// 1 Hz is |1 + j 2 pi tau_d| = 3.3, and the TD with h0 = h used before raised the noise
// about 5x between 0.5 and 10 Hz). usvsim uses a first-order lead with roll-off:
//   C(s) = (1 + tau_d s) / (1 + tau_f s),   tau_f = tau_d / N,
// N = lead_ratio. Its gain rises monotonically from 1 at DC to N at high frequency, so N is
// the noise gain; with N = 1.5 the compensator never amplifies noise by more than 1.5x.
// In series with a thruster of time constant tau = tau_d the lag becomes 1 / (1 + tau_f s):
// the apparent thruster lag shrinks by the factor N (0.5 s -> 0.33 s stern, 0.25 s ->
// 0.17 s bow), the phase advance at omega = 1/tau_d is 45 deg - atan(1/N) = 11.3 deg and the
// low-frequency time advance is tau_d - tau_f. The paper's full 45 deg at 1/tau_d is not
// reachable with a gain of at most 1.5 above 1 Hz by any causal filter (Bode's gain-phase
// relation); the first-order lead is the simplest filter that reaches the bound, it is
// linear (its noise gain does not depend on the signal amplitude, as a TD's fhan does) and
// has no tuning constant besides N. Discretised at the controller period h, with the
// low-pass part x_k = a x_(k-1) + (1 - a) Gamma_k, a = exp(-h / tau_f), and
// Gamma_bar_k = N Gamma_k - (N - 1) x_k: the gain on the unit circle is at most N (reached
// at the Nyquist frequency), and 1 at DC.
#pragma once

#include <array>
#include <cstddef>
#include <span>

namespace usvsim {

enum class MixerKind {
  Paper,  // the paper's small-angle mixer (mix())
  Exact,  // weighted least squares with box bounds on the real geometry (allocate_exact())
};

struct MixerParams {
  double alpha = 0.0;  // rad, toe-in angle a of the stern thrusters
  double x_bt = 0.0;   // m, CG -> bow thruster, positive forward
  double y_st = 0.0;   // m, CG -> each stern thruster, lateral, positive
};

// One thruster in the horizontal plane, position measured from the CG, in B.
struct ThrusterAxis {
  double x = 0.0, y = 0.0;    // m, position relative to the CG
  double dx = 1.0, dy = 0.0;  // unit direction of a positive thrust (horizontal part)
  double min = 0.0;           // N, <= 0, reverse limit
  double max = 0.0;           // N, > 0, forward limit
};

struct ExactMixerParams {
  std::array<ThrusterAxis, 3> thrusters{};           // [F_SL, F_SR, F_B]
  std::array<double, 3> weights{1.0, 100.0, 300.0};  // 1/N, 1/N, 1/(N m): W = diag(w_x, w_y, w_m)
};

struct DelayCompensatorParams {
  bool enabled = false;
  std::array<double, 3> tau_d = {0.5, 0.5, 0.25};  // s, per thruster [F_SL, F_SR, F_B]
  double lead_ratio = 1.5;  // N = tau_d / tau_f >= 1: the compensator's high-frequency gain
};

// Thrusts [F_SL, F_SR, F_B] (N) for a generalized force demand in B (paper mixer, above).
[[nodiscard]] std::array<double, 3> mix(const MixerParams& p, double fx, double fy, double mz);

// The generalized force [Fx, Fy, Mz] that thrusts [F_SL, F_SR, F_B] produce under the
// mixer's small-angle model (stern lateral force sin(a) neglected): the exact inverse of
// mix().
[[nodiscard]] std::array<double, 3> recompose(const MixerParams& p,
                                              const std::array<double, 3>& thrust);

// The generalized force [Fx, Fy, Mz] (N, N, N m about the CG, in B) that thrusts produce on
// the real geometry: sum of T_i d_i and of (x_i T_i dy_i - y_i T_i dx_i). Any number of
// thrusters (thrust.size() entries of axes are used).
[[nodiscard]] std::array<double, 3> recompose_exact(std::span<const ThrusterAxis> axes,
                                                    std::span<const double> thrust);

// The exact constrained allocation (above): thrusts within the limits minimising the
// weighted residual. Does not allocate.
[[nodiscard]] std::array<double, 3> allocate_exact(const ExactMixerParams& p, double fx, double fy,
                                                   double mz);

// The weighted objective || W (B T - tau) ||^2 of thrusts T for a demand tau (for tests and
// diagnostics).
[[nodiscard]] double allocation_cost(const ExactMixerParams& p, const std::array<double, 3>& thrust,
                                     double fx, double fy, double mz);

// Per-thruster delay compensator (filtered lead, above); disabled, it passes Gamma through.
class DelayCompensator {
 public:
  // Throws std::invalid_argument for a negative tau_d, lead_ratio < 1 or period <= 0.
  DelayCompensator(const DelayCompensatorParams& params, double controller_period);
  // Forgets the filter states; the next compensate() starts them at its input (no kick).
  void reset();
  // Gamma_bar for the newest Gamma; call once per controller tick.
  std::array<double, 3> compensate(const std::array<double, 3>& gamma);
  [[nodiscard]] const DelayCompensatorParams& params() const { return params_; }

 private:
  DelayCompensatorParams params_;
  std::array<double, 3> a_{};  // exp(-h / tau_f) per thruster (0 where tau_d = 0)
  bool started_ = false;
  std::array<double, 3> x_{};  // low-pass states
};

// Mixer followed by the delay compensator: (Fx, Fy, Mz) -> commanded [F_SL, F_SR, F_B]
// before thruster saturation (the thruster model clips).
class Allocator {
 public:
  // Throws std::invalid_argument for y_st <= 0, |alpha| >= pi/2, bad exact-mixer limits or
  // weights, or bad compensator values.
  Allocator(MixerKind kind, MixerParams paper, ExactMixerParams exact, DelayCompensatorParams delay,
            double controller_period);
  // The paper's mixer.
  Allocator(MixerParams mixer, DelayCompensatorParams delay, double controller_period)
      : Allocator(MixerKind::Paper, mixer, {}, delay, controller_period) {}
  void reset() { delay_.reset(); }
  std::array<double, 3> allocate(double fx, double fy, double mz) {
    mixed_ =
        kind_ == MixerKind::Exact ? allocate_exact(exact_, fx, fy, mz) : mix(mixer_, fx, fy, mz);
    return delay_.compensate(mixed_);
  }
  // For a plugin that commands the thrusters directly (USVSIM_OUT_THRUSTERS): the
  // compensator alone.
  std::array<double, 3> compensate(const std::array<double, 3>& thrust) {
    mixed_ = thrust;
    return delay_.compensate(thrust);
  }
  // Mixer output of the last call (before compensation).
  [[nodiscard]] const std::array<double, 3>& mixed() const { return mixed_; }
  [[nodiscard]] MixerKind kind() const { return kind_; }
  [[nodiscard]] const MixerParams& mixer() const { return mixer_; }
  [[nodiscard]] const ExactMixerParams& exact() const { return exact_; }
  [[nodiscard]] const DelayCompensator& delay_compensator() const { return delay_; }

 private:
  MixerKind kind_;
  MixerParams mixer_;
  ExactMixerParams exact_;
  DelayCompensator delay_;
  std::array<double, 3> mixed_{};
};

}  // namespace usvsim
