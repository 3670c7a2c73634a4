// 3-DOF reference manoeuvring model: see maneuvering3dof.hpp.
#include "usvsim/hydro/maneuvering3dof.hpp"

#include "usvsim/hydro/hull.hpp"  // clip_section (cross-flow strips from the hull sections)

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace usvsim::hydro {

ManeuveringModel3Dof::ManeuveringModel3Dof(const VesselParams& p, const FluidProperties& fluid)
    : p_(p.maneuvering),
      rho_(fluid.rho),
      m_(p.mass),
      izz_(p.inertia_cg_B(2, 2)),
      r_cg_(p.r_cg_B),
      thrusters_(p.thrusters, p.electrical, fluid.rho) {
  Eigen::Matrix3d M;
  M << p_.m11, 0.0, 0.0, 0.0, p_.m22, p_.m23, 0.0, p_.m23, p_.m33;
  Eigen::LLT<Eigen::Matrix3d> llt(M);
  if (llt.info() != Eigen::Success || !M.allFinite()) {
    throw std::invalid_argument("3-DOF model: mass matrix M is not positive definite");
  }
  if (p_.cf_cd < 0.0 || p_.cf_strips < 1 || p_.cf_draft_aft < 0.0 || p_.cf_draft_fore < 0.0 ||
      (p_.cf_cd > 0.0 && !p_.cf_from_hull && !(p_.cf_x_fore > p_.cf_x_aft))) {
    throw std::invalid_argument("3-DOF model: bad cross-flow strips");
  }
  Minv_ = M.inverse();
  if (p_.cf_cd > 0.0 && p_.cf_from_hull) {
    // Each hull section's projected draft z_max - z_min below the equilibrium waterline, as the
    // 6-DOF hull model takes it (hull.cpp), at its section centre x.
    const HydrostaticSummary& hs = p.hydrostatics;
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(hs.pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(hs.roll, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    std::vector<double> ys, zs;
    for (const HullSection& sec : p.hull) {
      ys.clear();
      zs.clear();
      for (const Eigen::Vector2d& q : sec.yz) {
        ys.push_back(q.x());
        zs.push_back(q.y());
      }
      const double c0 = hs.z_ref + sec.x_B * R(2, 0);
      const SectionClip c = clip_section(ys.data(), zs.data(), ys.size(), c0, R(2, 1), R(2, 2));
      if (c.area <= 0.0) continue;
      cf_lever_.push_back(sec.x_B - r_cg_.x());
      cf_k_.push_back(0.5 * rho_ * p_.cf_cd * (c.z_max - c.z_min) * sec.dx);
    }
    if (cf_k_.empty()) throw std::invalid_argument("3-DOF model: no wet hull section");
  } else if (p_.cf_cd > 0.0) {
    const int n = p_.cf_strips;
    const double len = p_.cf_x_fore - p_.cf_x_aft;
    const double dx = len / n;
    for (int i = 0; i < n; ++i) {
      const double xb = p_.cf_x_aft + (i + 0.5) * dx;
      const double draft =
          p_.cf_draft_aft + (p_.cf_draft_fore - p_.cf_draft_aft) * (xb - p_.cf_x_aft) / len;
      cf_lever_.push_back(xb - r_cg_.x());
      cf_k_.push_back(0.5 * rho_ * p_.cf_cd * draft * dx);
    }
  }
}

void ManeuveringModel3Dof::reset(const PlanarState& s) {
  s_ = s;
  t_ = 0.0;
  thrusters_.reset();
}

Eigen::Vector3d ManeuveringModel3Dof::damping_force(double u, double v, double r) const {
  const double au = std::abs(u), av = std::abs(v), ar = std::abs(r);
  Eigen::Vector3d f(p_.X_u * u + p_.X_uu * au * u,
                    p_.Y_v * v + p_.Y_r * r + p_.Y_vv * av * v + p_.Y_rv * ar * v +
                        p_.Y_vr * av * r + p_.Y_rr * ar * r,
                    p_.N_v * v + p_.N_r * r + p_.N_vv * av * v + p_.N_rv * ar * v +
                        p_.N_vr * av * r + p_.N_rr * ar * r);
  f.y() += au * (p_.Y_uv * v + p_.Y_ur * r);
  f.z() += au * (p_.N_uv * v + p_.N_ur * r);
  double Y = 0.0, N = 0.0;
  for (std::size_t i = 0; i < cf_k_.size(); ++i) {
    const double U = v + cf_lever_[i] * r;
    const double q = cf_k_[i] * std::abs(U) * U;
    Y -= q;
    N -= q * cf_lever_[i];
  }
  f.y() += Y;
  f.z() += N;
  return f;
}

Eigen::Vector3d ManeuveringModel3Dof::nu_dot(const PlanarState& s,
                                             const Eigen::Vector3d& tau) const {
  const double c = std::cos(s.psi), sn = std::sin(s.psi);
  // Current in B (constant in N).
  const double ucb = c * current_N_.x() + sn * current_N_.y();
  const double vcb = -sn * current_N_.x() + c * current_N_.y();
  const double ur = s.u - ucb, vr = s.v - vcb, r = s.r;
  const double A11 = p_.m11 - m_, A22 = p_.m22 - m_, A23 = p_.m23;
  Eigen::Vector3d Cnu(-m_ * r * vr - A22 * vr * r - A23 * r * r, m_ * r * ur + A11 * ur * r,
                      p_.munk_moment ? (A22 - A11) * ur * vr + A23 * ur * r : 0.0);
  const Eigen::Vector3d nur_dot = Minv_ * (tau - Cnu + damping_force(ur, vr, r));
  // nu_dot = nu_r_dot - w x v_c (w = r e_z): w x v_c = (-r vcb, r ucb, 0).
  return Eigen::Vector3d(nur_dot.x() + r * vcb, nur_dot.y() - r * ucb, nur_dot.z());
}

void ManeuveringModel3Dof::step_with_tau(double dt, const Eigen::Vector3d& tau) {
  using V6 = Eigen::Matrix<double, 6, 1>;
  auto f = [&](const V6& x) {
    PlanarState s{x[0], x[1], x[2], x[3], x[4], x[5]};
    const Eigen::Vector3d nd = nu_dot(s, tau);
    const double c = std::cos(s.psi), sn = std::sin(s.psi);
    V6 d;
    d << c * s.u - sn * s.v, sn * s.u + c * s.v, s.r, nd.x(), nd.y(), nd.z();
    return d;
  };
  V6 x;
  x << s_.x, s_.y, s_.psi, s_.u, s_.v, s_.r;
  const V6 k1 = f(x);
  const V6 k2 = f(x + 0.5 * dt * k1);
  const V6 k3 = f(x + 0.5 * dt * k2);
  const V6 k4 = f(x + dt * k3);
  x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  s_ = PlanarState{x[0], x[1], x[2], x[3], x[4], x[5]};
  t_ += dt;
}

Eigen::Vector3d ManeuveringModel3Dof::thrust_tau() const {
  Eigen::Vector3d tau = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < thrusters_.size(); ++i) {
    const ThrusterParams& t = thrusters_.params(i);
    const double T = thrusters_.thrust(i);
    const double fx = T * t.direction_B.x(), fy = T * t.direction_B.y();
    const Eigen::Vector3d r = t.position_B - r_cg_;
    tau += Eigen::Vector3d(fx, fy, r.x() * fy - r.y() * fx);
  }
  return tau;
}

void ManeuveringModel3Dof::step(double dt) {
  // Advance speeds for the thruster power: the CG's velocity through the current.
  const double c = std::cos(s_.psi), sn = std::sin(s_.psi);
  const double ucb = c * current_N_.x() + sn * current_N_.y();
  const double vcb = -sn * current_N_.x() + c * current_N_.y();
  thrusters_.set_inflow(r_cg_, Eigen::Vector3d(s_.u - ucb, s_.v - vcb, 0.0),
                        Eigen::Vector3d(0.0, 0.0, s_.r));
  thrusters_.step(dt);
  step_with_tau(dt, thrust_tau());
}

Eigen::Vector2d ManeuveringModel3Dof::reference_point_N() const {
  const double c = std::cos(s_.psi), sn = std::sin(s_.psi);
  const double rx = -r_cg_.x(), ry = -r_cg_.y();
  return Eigen::Vector2d(s_.x + c * rx - sn * ry, s_.y + sn * rx + c * ry);
}

}  // namespace usvsim::hydro
