// The hull's added mass applied by scaling the net wrench, and the frame terms that go with it
// (hull.hpp).
//
// Why frame_terms() makes the scaled integration exact (diagonal added mass A_v = diag(A11,
// A22, A33), A_w = diag(A44, A55, A66), nu_1 = v the CG velocity in B, w the angular velocity,
// v_c the current in B (constant in N, so d(v_c)/dt = -w x v_c in B), v_r = v - v_c):
// Fossen (2021, eq. 6.27 with the added mass acting on the relative acceleration) reads
//   (m + A_v) v_dot = F - m w x v - [C_A nu_r]_1 - A_v (w x v_c)
//   (I + A_w) w_dot = M - w x I w - [C_A nu_r]_2
// where F, M are the physical forces (hull, thrust, wind, gravity). The integrator does
//   m (v_dot + w x v) = F_applied    (world-frame momentum)
//   I w_dot = M_applied              (body rates, no gyroscopic term)
// With F_applied = m (m + A_v)^-1 G and M_applied = I (I + A_w)^-1 H this equals Fossen's
// equations when
//   G = F - [C_A nu_r]_1 + A_v (w x v) - A_v (w x v_c) = F - [C_A nu_r]_1 + A_v (w x v_r),
//   H = M - [C_A nu_r]_2 - w x I w.
// compute() supplies -C_A nu_r; frame_terms() supplies A_v (w x v_r) and -w x I w.
// The engine uses the heading-frame forms (added_mass_scaled(q), frame_terms(q)): the same
// derivation with the force equations written in the frame H that turns with the yaw only, so
// that w becomes its yaw-rate part in the force terms, and v_c the water velocity including
// the (volume-averaged) wave orbital velocity, whose acceleration is the Morison C_a term.
#include <array>
#include <cmath>

#include "usvsim/hydro/hull.hpp"

namespace usvsim::hydro {

Wrench HullModel::added_mass_scaled(const Wrench& net, double f) const {
  const std::array<double, 6>& A = hs_.added_mass;
  Wrench o;
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    o.F_B[i] = net.F_B[i] * (mass_ / (mass_ + f * A[k]));
    o.M_B[i] = net.M_B[i] * (inertia_[i] / (inertia_[i] + f * A[k + 3]));
  }
  return o;
}

Wrench HullModel::added_mass_scaled(const Wrench& net, const Eigen::Quaterniond& q_NB,
                                    double f) const {
  // Force in the heading frame H (yaw only), moment in B.
  const Eigen::Matrix3d R = q_NB.toRotationMatrix();
  const double hxy = std::hypot(R(0, 0), R(1, 0));
  const double ch = hxy > 1e-12 ? R(0, 0) / hxy : 1.0;
  const double sh = hxy > 1e-12 ? R(1, 0) / hxy : 0.0;
  Eigen::Matrix3d R_NH;
  R_NH << ch, -sh, 0.0, sh, ch, 0.0, 0.0, 0.0, 1.0;
  const Eigen::Matrix3d R_BH = R.transpose() * R_NH;
  Eigen::Vector3d F_H = R_BH.transpose() * net.F_B;
  const std::array<double, 6>& A = hs_.added_mass;
  for (int i = 0; i < 3; ++i) F_H[i] *= mass_ / (mass_ + f * A[static_cast<std::size_t>(i)]);
  Wrench o = added_mass_scaled(net, f);
  o.F_B = R_BH * F_H;
  return o;
}

Wrench HullModel::frame_terms(const Eigen::Vector3d& v_r_B, const Eigen::Vector3d& w_B,
                              const Eigen::Quaterniond& q_NB, double f) const {
  const Eigen::Vector3d up_B = q_NB.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d w_yaw = up_B * up_B.dot(w_B);
  Wrench o = frame_terms(v_r_B, w_yaw, f);
  o.M_B = -w_B.cross(inertia_.cwiseProduct(w_B));
  return o;
}

Wrench HullModel::frame_terms(const Eigen::Vector3d& v_r_B, const Eigen::Vector3d& w_B,
                              double f) const {
  const std::array<double, 6>& A = hs_.added_mass;
  const Eigen::Vector3d wxv = w_B.cross(v_r_B);
  Wrench o;
  o.F_B = f * Eigen::Vector3d(A[0] * wxv.x(), A[1] * wxv.y(), A[2] * wxv.z());
  o.M_B = -w_B.cross(inertia_.cwiseProduct(w_B));
  return o;
}

Wrench added_mass_scaled(const VesselParams& p, const Wrench& net) {
  const std::array<double, 6>& A = p.hydrostatics.added_mass;
  Wrench o;
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    o.F_B[i] = net.F_B[i] * (p.mass / (p.mass + A[k]));
    const double I = p.inertia_cg_B(i, i);
    o.M_B[i] = net.M_B[i] * (I / (I + A[k + 3]));
  }
  return o;
}

}  // namespace usvsim::hydro
