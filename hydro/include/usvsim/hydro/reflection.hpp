// The mean wave drift force of short waves reflected by the hull (docs/WAVES.md): the second-order
// force that strip theory lacks, because a strip model has no diffracted (reflected) wave.
//
// A wall-sided body in short regular waves of amplitude a, travelling along the horizontal unit
// vector d, feels the mean force (Faltinsen 1990, "Sea loads on ships and offshore structures",
// eq. 5.45, the asymptotic short-wave form; Maruo 1960 in 2-D)
//     F = 1/2 rho g a^2 alpha_T  integral over the lit waterline of (n . d)^2 (-n) dl,
// n the waterline's outward horizontal normal; lit: the parts that face the incoming waves
// (n . d < 0) and that no other part of the waterline shadows (a catamaran's lee hull in beam
// seas). For a wall across the waves that is 1/2 rho g a^2 per metre (full reflection); for a
// vertical circular cylinder of radius R, 2/3 rho g a^2 R. The yaw moment is the moment of the
// same element forces about the CG, and the force acts at the waterline's height.
//
// alpha_T is the finite-draft factor of Fujii & Takahashi (1975), as the ITTC's STAwave-2
// (ITTC Recommended Procedure 7.5-04-01-01.2, 2017; ISO 15016:2015) uses it for the reflection
// part of the added resistance:
//     alpha_T = pi^2 I1(x)^2 / (pi^2 I1(x)^2 + K1(x)^2),   x = 1.5 k T,
// I1, K1 the modified Bessel functions and T the draft: a wave much longer than the draft passes
// under the hull (alpha_T ~ pi^2 x^4 / 4 -> 0), a short one is reflected whole (alpha_T -> 1).
// For the V2500 (T = 0.201 m) alpha_T is 0.025 at 2 s, 0.06 at 1.8 s, 0.26 at 1.5 s and 0.97 at
// 1 s.
//
// Both are fixed-body results: they hold where the waves are short against the body's extent
// along them as well as against its draft (Faltinsen's condition), which for a ship in head
// seas is always so. A 2.5 m craft beam-on is 0.8 m across, and follows (heaves and rolls
// with) waves a few metres long, which it then hardly reflects. usvsim's own assumption, not a
// published formula, takes that into account quasi-statically: the wave is reflected in
// proportion to the part the hull cannot follow as a rigid plane. With l the waterline's
// extent along d and u = k l / 2, the following factor is the mean square of the incident
// elevation at the upwave end less the heave and tilt fitted to it over [-l/2, l/2],
//     F(u) = |e^{-iu} - sin(u)/u + 3i (sin u - u cos u) / u^2|^2,
// which is u^4 / 9 for long waves (the hull follows: no reflection, so the strips' own long-wave
// drift, the Stokes drift, is not counted twice), rises monotonically to 1 at u1 = 2.05
// (lambda = 1.5 l) and is held at 1 beyond (the fixed-body limit; the plane fit's edge error
// swings about 1 there). Head seas on the V2500 (l = 2.5 m): F = 1 at 1.5 s, 0.46 at 1.8 s;
// beam-on (l = 0.83 m): 0.16 at 1.2 s, 0.03 at 1.5 s.
//
// In irregular seas each Airy component adds its own mean force (the diagonal of the quadratic
// transfer function; the slowly varying part, from pairs of components, is left out):
//     F = sum_j 1/2 rho g a_j^2 alpha_T(k_j) F(k_j l(beta_j) / 2) G(beta_j),
//     beta_j = theta_j - psi,
// theta_j the component's travel direction and psi the heading, both clockwise from north, so
// beta is the angle from the body's x axis towards its y axis. G(beta) is tabulated once per hull
// at 1 deg (linear interpolation), from the waterline at the floating equilibrium.
//
// Left out, and said so in docs/WAVES.md: the forward-speed factor (1 + alpha_U) of STAwave-2
// and the encounter frequency (the tables are the zero-speed ones), the dynamics of the motions
// in the following factor (near the heave, roll and pitch resonances the hull follows less or
// more than quasi-statically), and the change of the waterline with the motions (the table is
// the equilibrium's).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "usvsim/hydro/vessel.hpp"
#include "usvsim/hydro/waves.hpp"

namespace usvsim::hydro {

// Fujii & Takahashi's draft factor alpha_T at wave number k (rad/m) and draft T (m), computed
// with the Bessel functions (not the table). 0 for k T <= 0.
double reflection_draft_factor(double k, double draft);

// One closed waterline contour in the body's (x, y) plane (m; x forward, y to starboard), the
// last point joined back to the first; either orientation.
using WaterlineContour = std::vector<Eigen::Vector2d>;

// The hull's waterline at the floating equilibrium of hs, from the sections: per section the
// intervals of y where its polygon crosses the water plane (one on a monohull, two on a
// catamaran's pontoons), joined from section to section into one closed contour per run of
// sections with the same number of intervals. Each contour ends at the outer edges of its end
// strips (x_i -+ dx_i / 2), where its sides are extended by the slope of the last two sections,
// never wider than the end section: the transom or the blunt bow that the strips describe.
// z_wl_B (optional): the mean body-frame z of the crossings (the waterline's height in B).
std::vector<WaterlineContour> equilibrium_waterline(const VesselParams& p,
                                                    const HydrostaticSummary& hs,
                                                    double* z_wl_B = nullptr);

class WaveReflection;

// What WaveReflection::wrench_H needs of a wave field that does not change over a run, computed
// once (PhysicsWorld holds one): per component a^2 alpha_T(k), k and the travel direction, in
// arrays. wrench_H with it gives bit for bit what it gives from the field itself, without the
// per-step table look-up of alpha_T.
class ReflectionSea {
 public:
  ReflectionSea() = default;
  ReflectionSea(const WaveReflection& hull, const WaveField& waves);
  [[nodiscard]] bool empty() const { return w_.empty(); }

 private:
  friend class WaveReflection;
  std::vector<double> w_, k_, dir_;
  bool long_crested_ = false;  // every component travels the same way
};

class WaveReflection {
 public:
  static constexpr int kDirections = 360;  // table step 1 deg
  static constexpr int kDraftSamples = 256;
  static constexpr int kFollowSamples = 1201;  // following factor on u in [0, kFollowUMax]
  static constexpr double kFollowUMax = 6.0;

  WaveReflection() = default;  // no waterline: every force is zero
  // contours: the waterline (body frame, as above); cg_xy: the CG's (x, y) in the same frame
  // (the yaw moment's origin); z_arm: the waterline's height relative to the CG along body z
  // (z_wl - z_G; the roll and pitch moments of the force); draft: T of alpha_T (m).
  WaveReflection(const std::vector<WaterlineContour>& contours, const Eigen::Vector2d& cg_xy,
                 double z_arm, double draft);

  [[nodiscard]] bool empty() const { return !built_; }
  // G(beta) per unit 1/2 rho g a^2 alpha_T: (Fx m, Fy m, Mz m^2) in the body's horizontal axes,
  // from the table.
  [[nodiscard]] Eigen::Vector3d coefficients(double beta) const;
  // The same computed directly (no table), for the tests of the table.
  [[nodiscard]] Eigen::Vector3d coefficients_exact(double beta) const;
  // alpha_T(k) at this hull's draft from the table (linear in ln(1.5 k T)).
  [[nodiscard]] double draft_factor(double k) const;
  // The waterline's extent l along d(beta) (m), computed, and from the table.
  [[nodiscard]] double extent(double beta) const;
  [[nodiscard]] double extent_at(double beta) const;
  // The following factor F(u), u = k l / 2, from its table (0 at u = 0, 1 from u1 = 2.05 on).
  [[nodiscard]] double following_factor(double u) const;

  // The mean force of every component of `waves` on the hull at heading psi (rad, clockwise
  // from north), in the heading frame H (x along the heading, y to starboard, z down): force F_H
  // and moment M_H about the CG. No allocation.
  void wrench_H(const WaveField& waves, double psi, double rho, double g, Eigen::Vector3d& F_H,
                Eigen::Vector3d& M_H) const;
  // The same from the precomputed field (built from this hull and the same waves).
  void wrench_H(const ReflectionSea& sea, double psi, double rho, double g, Eigen::Vector3d& F_H,
                Eigen::Vector3d& M_H) const;

 private:
  // The per-component sum of wrench_H; weight(j) gives (a^2 alpha_T, k, direction).
  template <class Weight>
  void sum_components(std::size_t n, Weight weight, double psi, double rho, double g,
                      Eigen::Vector3d& F_H, Eigen::Vector3d& M_H) const;
  // F_H, M_H from the summed coefficients (per unit 1/2 rho g), applied at the waterline.
  void to_wrench(const Eigen::Vector3d& sum, double rho, double g, Eigen::Vector3d& F_H,
                 Eigen::Vector3d& M_H) const;

  struct Segment {
    Eigen::Vector2d a, b, mid, n;  // end points, midpoint, outward unit normal
    double len = 0.0;
  };
  std::vector<Segment> seg_;
  Eigen::Vector2d cg_ = Eigen::Vector2d::Zero();
  double z_arm_ = 0.0;
  double draft_ = 0.0;
  bool built_ = false;
  std::array<Eigen::Vector3d, kDirections + 1> table_{};
  std::array<double, kDraftSamples> alpha_{};  // at ln x on [kLnXMin, kLnXMax]
  std::array<double, kDirections + 1> extent_{};
  std::array<double, kFollowSamples> follow_{};
};

}  // namespace usvsim::hydro
