// Bullet world for one vessel: see physics_world.hpp.
#include "usvsim/physics_world.hpp"

#include <btBulletDynamicsCommon.h>

#include <array>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "force_terms.hpp"
#include "usvsim/hydro/polygon.hpp"

namespace usvsim {

namespace {

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

Eigen::Matrix3d eig(const btMatrix3x3& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  }
  return r;
}

btMatrix3x3 bt_mat(const Eigen::Matrix3d& m) {
  return btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1),
                     m(2, 2));
}

constexpr double kMaxSpeed = 50.0;      // m/s
constexpr double kMaxRate = 50.0;       // rad/s
constexpr double kQuayThickness = 1.0;  // m, of the box behind each quay edge
// The thinnest collision box: a quay thinner than this (a pier, a pontoon's edge) becomes a box
// this thick centred on its land, so that one step of the hull cannot carry it through the
// box, which Bullet would then resolve out of the far side. 0.25 m is twice the travel in one
// step of the largest dt (0.02 s) at 6 m/s, twice the top speed of a harbour USV; the wall
// moves out by at most half of it (12.5 cm) on either side.
constexpr double kMinQuayThickness = 0.25;  // m
constexpr double kQuayTop = -2.0;           // m (z_N, above the water)
constexpr double kQuayBottom = 10.0;        // m (z_N, below)

// The vessel's hydrostatics as load_vessel computed them (for env.fluid): the hull model uses
// them, not computing them again.
const hydro::HydrostaticSummary& loaded_hydrostatics(const hydro::VesselParams& v) {
  if (!(v.hydrostatics.volume > 0.0)) {
    throw std::invalid_argument("PhysicsWorld: the vessel's hydrostatics are not computed");
  }
  return v.hydrostatics;
}

}  // namespace

PhysicsError::PhysicsError(double t, std::string quantity, const std::string& detail)
    : std::runtime_error([&] {
        std::ostringstream os;
        os << "physics blow-up at t = " << t << " s: " << quantity << " " << detail;
        return os.str();
      }()),
      t_(t),
      quantity_(std::move(quantity)) {}

Eigen::Vector3d euler_zyx(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double pitch = -std::asin(std::max(-1.0, std::min(1.0, R(2, 0))));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return Eigen::Vector3d(roll, pitch, yaw);
}

// A quay edge: its box shape and pose (PhysicsModel), a static body in each world.
struct QuayEdge {
  std::unique_ptr<btBoxShape> shape;
  btTransform pose;
};

struct PhysicsModel::Impl {
  hydro::VesselParams vessel;
  hydro::FluidProperties fluid;
  hydro::HullModel hull;
  std::unique_ptr<btConvexHullShape> hull_shape;
  std::vector<QuayEdge> quays;

  Impl(const hydro::VesselParams& v, const hydro::FluidProperties& f, const QuayList& quay_list)
      : vessel(v), fluid(f), hull(v, loaded_hydrostatics(v), f) {
    build_hull_shape();
    build_quays(quay_list);
  }

  // Collision shape: convex hull of the section vertices (CG-relative); end sections at
  // their outer faces so that the shape spans the whole hull length.
  void build_hull_shape() {
    hull_shape = std::make_unique<btConvexHullShape>();
    const size_t ns = vessel.hull.size();
    for (size_t i = 0; i < ns; ++i) {
      const auto& s = vessel.hull[i];
      std::vector<double> xs{s.x_B};
      if (i == 0) xs = {s.x_B - 0.5 * s.dx, s.x_B};
      if (i + 1 == ns) xs = {s.x_B, s.x_B + 0.5 * s.dx};
      for (double x : xs) {
        for (const auto& p : s.yz) {
          hull_shape->addPoint(
              bt(Eigen::Vector3d(Eigen::Vector3d(x, p.x(), p.y()) - vessel.r_cg_B)), false);
        }
      }
    }
    hull_shape->recalcLocalAabb();
    hull_shape->optimizeConvexHull();
    hull_shape->setMargin(0.01);
  }

  // The depth of land behind edge i of `poly` (along `nrm`, its normal towards the land), up to
  // kQuayThickness: the least distance from points along the edge to the boundary beyond.
  static double land_depth(const std::vector<Eigen::Vector2d>& poly, size_t i,
                           const Eigen::Vector2d& nrm) {
    const size_t n = poly.size();
    const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % n];
    double depth = kQuayThickness;
    for (const double f : {0.05, 0.275, 0.5, 0.725, 0.95}) {
      const Eigen::Vector2d p = a + f * (b - a);
      for (size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        const Eigen::Vector2d q = poly[j], e = poly[(j + 1) % n] - q;
        // p + s nrm = q + w e: Cramer's rule on [nrm, -e] [s, w]^T = q - p.
        const double det = -nrm.x() * e.y() + nrm.y() * e.x();
        if (std::abs(det) < 1e-12 * e.norm()) continue;  // parallel: no crossing
        const Eigen::Vector2d r = q - p;
        const double s_hit = (-r.x() * e.y() + r.y() * e.x()) / det;
        const double w = (nrm.x() * r.y() - nrm.y() * r.x()) / det;
        if (s_hit > 1e-9 && w >= 0.0 && w <= 1.0) depth = std::min(depth, s_hit);
      }
    }
    return depth;
  }

  // Quays: one static box per polygon edge, on the land side: kQuayThickness deep, or as deep as
  // the land behind the edge where it is thinner, and never thinner than kMinQuayThickness
  // (centred on the land then).
  void build_quays(const QuayList& quay_list) {
    for (const auto& poly : quay_list) {
      const size_t n = poly.size();
      if (n < 3) throw std::invalid_argument("PhysicsWorld: a quay polygon needs >= 3 vertices");
      // interior on the left for positive area
      const double side = hydro::signed_area(poly) >= 0.0 ? 1.0 : -1.0;
      for (size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % n];
        const Eigen::Vector2d d = b - a;
        const double len = d.norm();
        if (len < 1e-6) continue;
        const Eigen::Vector2d tan = d / len;
        const Eigen::Vector2d nrm = side * Eigen::Vector2d(-tan.y(), tan.x());  // towards the land
        const double depth = land_depth(poly, i, nrm);
        const double thickness = std::max(depth, kMinQuayThickness);
        const Eigen::Vector2d c = 0.5 * (a + b) + 0.5 * depth * nrm;
        QuayEdge q;
        q.shape = std::make_unique<btBoxShape>(
            btVector3(0.5 * len, 0.5 * thickness, 0.5 * (kQuayBottom - kQuayTop)));
        q.pose.setIdentity();
        q.pose.setOrigin(btVector3(c.x(), c.y(), 0.5 * (kQuayTop + kQuayBottom)));
        q.pose.setRotation(btQuaternion(btVector3(0, 0, 1), std::atan2(tan.y(), tan.x())));
        quays.push_back(std::move(q));
      }
    }
  }
};

PhysicsModel::PhysicsModel(const hydro::VesselParams& vessel, const hydro::FluidProperties& fluid,
                           const QuayList& quays) {
  const Eigen::Vector3d I = vessel.inertia_cg_B.diagonal();
  if (!(I.minCoeff() > 0.0)) throw std::invalid_argument("PhysicsWorld: inertia must be > 0");
  impl_ = std::make_unique<const Impl>(vessel, fluid, quays);
}
PhysicsModel::~PhysicsModel() = default;
const hydro::VesselParams& PhysicsModel::vessel() const { return impl_->vessel; }
const hydro::HullModel& PhysicsModel::hull() const { return impl_->hull; }
const hydro::FluidProperties& PhysicsModel::fluid() const { return impl_->fluid; }

struct PhysicsWorld::Impl {
  std::shared_ptr<const PhysicsModel> model;  // shared, immutable: hull model and shapes
  const hydro::HullModel& hull;
  hydro::ThrusterBank thrusters;
  EnvironmentModels env;
  hydro::WindageParams windage;
  double dt;
  double t = 0.0;
  double mass;
  double draft;  // m, at equilibrium
  Eigen::Vector3d r_cg;
  hydro::HullDiagnostics diag;
  hydro::RadiationState rad;        // radiation memory (hull.hpp), advanced once per step
  hydro::ReflectionSea reflection;  // the reflection drift's per-run part (reflection.hpp)
  hydro::Wrench applied;
  std::array<hydro::Wrench, forces::kCount> term_wrench{};  // each term's last wrench
  Eigen::Vector3d external_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d external_M_N = Eigen::Vector3d::Zero();

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::unique_ptr<btRigidBody> body;
  std::vector<std::unique_ptr<btRigidBody>> quay_bodies;
  int collisions = 0;
  bool contact = false;

  Impl(std::shared_ptr<const PhysicsModel> pm, const EnvironmentModels& e, double step)
      : model(std::move(pm)),
        hull(model->hull()),
        thrusters(model->vessel().thrusters, model->vessel().electrical, e.fluid.rho),
        env(e),
        windage(model->vessel().windage),
        dt(step),
        mass(model->vessel().mass),
        draft(model->vessel().hydrostatics.draft),
        r_cg(model->vessel().r_cg_B) {
    if (env.waves != nullptr) reflection = hydro::ReflectionSea(hull.reflection(), *env.waves);
  }

  static void pre_tick(btDynamicsWorld* w, btScalar step) {
    static_cast<Impl*>(w->getWorldUserInfo())->apply_forces(static_cast<double>(step));
  }

  hydro::BodyState state() const {
    const btTransform& T = body->getCenterOfMassTransform();
    const Eigen::Matrix3d R = eig(T.getBasis());
    hydro::BodyState s;
    s.p_NC_N = eig(T.getOrigin());
    s.q_NB = Eigen::Quaterniond(R).normalized();
    s.v_NC_B = R.transpose() * eig(body->getLinearVelocity());
    s.w_NB_B = R.transpose() * eig(body->getAngularVelocity());
    return s;
  }

  // The force terms of force_terms.hpp in order, summed, then scaled for the added mass.
  void apply_forces(double /*step*/) {
    const hydro::BodyState s = state();
    const forces::ForceInputs in{s,    t,          env,
                                 hull, thrusters,  windage,
                                 r_cg, external_N, external_M_N,
                                 diag, rad,        reflection.empty() ? nullptr : &reflection};
    hydro::Wrench net;
    forces::for_each_term([&](auto i, auto term) {
      hydro::Wrench& w = term_wrench[i];
      decltype(term)::eval(in, w);
      if constexpr (i == 0) {
        net = w;
      } else {
        net += w;
      }
    });
    applied = hull.added_mass_scaled(net, s.q_NB, diag.added_mass_factor);
    const Eigen::Matrix3d R = s.q_NB.toRotationMatrix();
    body->applyCentralForce(bt(Eigen::Vector3d(R * applied.F_B)));
    body->applyTorque(bt(Eigen::Vector3d(R * applied.M_B)));
  }

  // Quays: a static body per edge shape of the model, on the land side.
  void add_quays() {
    for (const QuayEdge& q : model->impl_->quays) {
      btRigidBody::btRigidBodyConstructionInfo qi(0.0, nullptr, q.shape.get());
      qi.m_startWorldTransform = q.pose;
      qi.m_friction = 0.3;
      qi.m_restitution = 0.0;
      auto qb = std::make_unique<btRigidBody>(qi);
      world.addRigidBody(qb.get());
      quay_bodies.push_back(std::move(qb));
    }
  }

  void check(double time) const {
    const hydro::BodyState s = state();
    if (!s.p_NC_N.allFinite()) throw PhysicsError(time, "position", "is not finite");
    if (!s.v_NC_B.allFinite()) throw PhysicsError(time, "velocity", "is not finite");
    if (!s.w_NB_B.allFinite()) throw PhysicsError(time, "angular velocity", "is not finite");
    if (!s.q_NB.coeffs().allFinite()) throw PhysicsError(time, "attitude", "is not finite");
    const double sp = s.v_NC_B.norm();
    if (sp > kMaxSpeed) {
      std::ostringstream os;
      os << "|v| = " << sp << " m/s exceeds " << kMaxSpeed << " m/s";
      throw PhysicsError(time, "speed", os.str());
    }
    const double wr = s.w_NB_B.norm();
    if (wr > kMaxRate) {
      std::ostringstream os;
      os << "|w| = " << wr << " rad/s exceeds " << kMaxRate << " rad/s";
      throw PhysicsError(time, "angular rate", os.str());
    }
  }
};

PhysicsWorld::PhysicsWorld(const hydro::VesselParams& vessel, const EnvironmentModels& env,
                           const QuayList& quays, double dt, const InitialPose& pose)
    : PhysicsWorld(std::make_shared<const PhysicsModel>(vessel, env.fluid, quays), env, dt, pose) {}

PhysicsWorld::PhysicsWorld(std::shared_ptr<const PhysicsModel> model, const EnvironmentModels& env,
                           double dt, const InitialPose& pose) {
  if (!(dt > 0.0) || dt > 0.1) throw std::invalid_argument("PhysicsWorld: dt must be in (0, 0.1]");
  if (!model) throw std::invalid_argument("PhysicsWorld: no PhysicsModel");
  impl_ = std::make_unique<Impl>(std::move(model), env, dt);
  Impl& m = *impl_;
  const hydro::VesselParams& vessel = m.model->vessel();
  const Eigen::Vector3d I = vessel.inertia_cg_B.diagonal();
  m.world.setGravity(btVector3(0, 0, 0));
  m.world.setInternalTickCallback(&Impl::pre_tick, &m, true);

  // Initial pose: the equilibrium unless given.
  const hydro::HydrostaticSummary& hs = m.hull.hydrostatics();
  const double z = pose.z_N.value_or(hs.z_ref);
  const double roll = pose.roll.value_or(hs.roll);
  const double pitch = pose.pitch.value_or(hs.pitch);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(pose.psi, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Eigen::Vector3d p_C = Eigen::Vector3d(pose.x_N, pose.y_N, z) + R * vessel.r_cg_B;
  btTransform T;
  T.setBasis(bt_mat(R));
  T.setOrigin(bt(p_C));
  btRigidBody::btRigidBodyConstructionInfo ci(vessel.mass, nullptr,
                                              m.model->impl_->hull_shape.get(), bt(I));
  ci.m_startWorldTransform = T;
  ci.m_friction = 0.3;
  ci.m_restitution = 0.0;
  ci.m_linearDamping = 0.0;
  ci.m_angularDamping = 0.0;
  ci.m_linearSleepingThreshold = 0.0;
  ci.m_angularSleepingThreshold = 0.0;
  m.body = std::make_unique<btRigidBody>(ci);
  m.body->setFlags(0);  // no gyroscopic term: frame_terms() supplies -w x I w
  m.body->setActivationState(DISABLE_DEACTIVATION);
  m.body->setLinearVelocity(bt(Eigen::Vector3d(R * Eigen::Vector3d(pose.u, 0.0, 0.0))));
  m.world.addRigidBody(m.body.get());

  m.add_quays();
}

PhysicsWorld::~PhysicsWorld() {
  if (!impl_) return;
  for (auto& q : impl_->quay_bodies) impl_->world.removeRigidBody(q.get());
  impl_->world.removeRigidBody(impl_->body.get());
}

void PhysicsWorld::set_thruster_commands(std::span<const double> c) {
  impl_->thrusters.set_commands(c);
}

void PhysicsWorld::set_external_force_N(const Eigen::Vector3d& F_N, const Eigen::Vector3d& M_N) {
  impl_->external_N = F_N;
  impl_->external_M_N = M_N;
}

void PhysicsWorld::step() {
  Impl& m = *impl_;
  {
    // Advance speed of each thruster (thruster.hpp): the CG's velocity through the current
    // (taken at half the draft, as the hull model takes it); wave orbital velocity left out.
    const hydro::BodyState s = m.state();
    const Eigen::Vector3d cur_N =
        m.env.current ? m.env.current->velocity_N(0.5 * m.draft) : Eigen::Vector3d::Zero();
    m.thrusters.set_inflow(m.r_cg, s.v_NC_B - s.q_NB.conjugate() * cur_N, s.w_NB_B);
  }
  m.thrusters.step(m.dt);
  m.world.stepSimulation(m.dt, 0);
  m.hull.advance_radiation(m.rad, m.dt);
  m.t += m.dt;
  m.check(m.t);
  if (!m.quay_bodies.empty()) {
    bool touching = false;
    const int nm = m.dispatcher.getNumManifolds();
    for (int i = 0; i < nm && !touching; ++i) {
      const btPersistentManifold* pm = m.dispatcher.getManifoldByIndexInternal(i);
      if (pm->getBody0() != m.body.get() && pm->getBody1() != m.body.get()) continue;
      for (int j = 0; j < pm->getNumContacts(); ++j) {
        if (pm->getContactPoint(j).getDistance() < 0.005) {
          touching = true;
          break;
        }
      }
    }
    if (touching && !m.contact) ++m.collisions;
    m.contact = touching;
  }
}

PhysicsState PhysicsWorld::save() const {
  const Impl& m = *impl_;
  PhysicsState s(m.thrusters);
  const btTransform& T = m.body->getCenterOfMassTransform();
  const btTransform& Ti = m.body->getInterpolationWorldTransform();
  s.R_NB = eig(T.getBasis());
  s.p_NC_N = eig(T.getOrigin());
  s.interp_R_NB = eig(Ti.getBasis());
  s.interp_p_NC_N = eig(Ti.getOrigin());
  s.v_NC_N = eig(m.body->getLinearVelocity());
  s.w_NB_N = eig(m.body->getAngularVelocity());
  s.interp_v_NC_N = eig(m.body->getInterpolationLinearVelocity());
  s.interp_w_NB_N = eig(m.body->getInterpolationAngularVelocity());
  s.t = m.t;
  s.external_N = m.external_N;
  s.external_M_N = m.external_M_N;
  s.diag = m.diag;
  s.rad = m.rad;
  s.applied = m.applied;
  s.collisions = m.collisions;
  s.contact = m.contact;
  const int nm = m.dispatcher.getNumManifolds();
  for (int i = 0; i < nm; ++i) {
    if (m.dispatcher.getManifoldByIndexInternal(i)->getNumContacts() > 0)
      s.no_contact_points = false;
  }
  return s;
}

void PhysicsWorld::restore(const PhysicsState& s) {
  Impl& m = *impl_;
  if (s.thrusters.size() != m.thrusters.size()) {
    throw std::invalid_argument("PhysicsWorld::restore: the state has " +
                                std::to_string(s.thrusters.size()) + " thrusters, the world " +
                                std::to_string(m.thrusters.size()));
  }
  btTransform T;
  T.setBasis(bt_mat(s.R_NB));
  T.setOrigin(bt(s.p_NC_N));
  btTransform Ti;
  Ti.setBasis(bt_mat(s.interp_R_NB));
  Ti.setOrigin(bt(s.interp_p_NC_N));
  // setCenterOfMassTransform also recomputes the world inverse inertia from the basis, as the
  // step's own integrateTransforms does; the interpolation values are then set as saved.
  m.body->setCenterOfMassTransform(T);
  m.body->setInterpolationWorldTransform(Ti);
  m.body->setLinearVelocity(bt(s.v_NC_N));
  m.body->setAngularVelocity(bt(s.w_NB_N));
  m.body->setInterpolationLinearVelocity(bt(s.interp_v_NC_N));
  m.body->setInterpolationAngularVelocity(bt(s.interp_w_NB_N));
  m.body->clearForces();
  // Contact manifolds are not part of the state: drop the body's pairs (and their manifolds) so
  // that the next step finds them anew from the restored pose.
  m.world.getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(
      m.body->getBroadphaseHandle(), &m.dispatcher);
  m.world.updateSingleAabb(m.body.get());
  m.thrusters = s.thrusters;
  m.t = s.t;
  m.external_N = s.external_N;
  m.external_M_N = s.external_M_N;
  m.diag = s.diag;
  m.rad = s.rad;
  m.applied = s.applied;
  m.collisions = s.collisions;
  m.contact = s.contact;
}

double PhysicsWorld::time() const { return impl_->t; }
double PhysicsWorld::dt() const { return impl_->dt; }
hydro::BodyState PhysicsWorld::body() const { return impl_->state(); }

ReferenceState PhysicsWorld::reference() const {
  const hydro::BodyState s = impl_->state();
  ReferenceState r;
  r.q_NB = s.q_NB;
  r.p_NR_N = s.p_NC_N - s.q_NB.toRotationMatrix() * impl_->r_cg;
  r.rpy = euler_zyx(s.q_NB);
  r.v_NR_B = s.v_NC_B - s.w_NB_B.cross(impl_->r_cg);
  r.w_NB_B = s.w_NB_B;
  return r;
}

const hydro::ThrusterBank& PhysicsWorld::thrusters() const { return impl_->thrusters; }
int PhysicsWorld::collisions() const { return impl_->collisions; }
bool PhysicsWorld::in_contact() const { return impl_->contact; }
bool PhysicsWorld::finite() const {
  const hydro::BodyState s = impl_->state();
  return s.p_NC_N.allFinite() && s.v_NC_B.allFinite() && s.w_NB_B.allFinite() &&
         s.q_NB.coeffs().allFinite();
}
const hydro::HullModel& PhysicsWorld::hull() const { return impl_->hull; }
const hydro::HullDiagnostics& PhysicsWorld::hull_diagnostics() const { return impl_->diag; }
const hydro::Wrench& PhysicsWorld::applied_wrench() const { return impl_->applied; }
std::span<const std::string_view> PhysicsWorld::force_term_names() { return forces::kNames; }
const hydro::Wrench& PhysicsWorld::force_term(size_t i) const { return impl_->term_wrench.at(i); }

}  // namespace usvsim
