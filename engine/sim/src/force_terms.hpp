// The force terms of the physics step (private to physics_world.cpp). Each term is a small type
// with its `name` (also the prefix of its telemetry columns, the `forces` channel group) and an
// `eval(in, w)` that writes its wrench about the CG in B from what it reads in ForceInputs. The
// pre-tick evaluates them in the order of ForceTerms and sums them (the first term gives the
// sum's start), and the sum then passes through the added-mass scaling; each term's last wrench
// is kept for telemetry (PhysicsWorld::force_term).
//
// Adding a term: a type here (its inputs in ForceInputs if it reads something new), its place in
// ForceTerms, its parameters where the vessel or scenario sets them. The order is the order of
// the floating-point sum: keep the existing terms' order, or results change in the last bits.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <string_view>
#include <tuple>
#include <utility>

#include "usvsim/hydro/hull.hpp"
#include "usvsim/hydro/thruster.hpp"
#include "usvsim/hydro/wind.hpp"
#include "usvsim/physics_world.hpp"

namespace usvsim::forces {

// What the terms read: the body state (CG, B), the clock, the environment, the models. `diag` is
// written by the hull term and read by the terms after it.
struct ForceInputs {
  const hydro::BodyState& s;
  double t;
  const EnvironmentModels& env;
  const hydro::HullModel& hull;
  const hydro::ThrusterBank& thrusters;
  const hydro::WindageParams& windage;
  const Eigen::Vector3d& r_cg_B;        // m, CG from the reference point
  const Eigen::Vector3d& external_F_N;  // N, set_external_force_N
  const Eigen::Vector3d& external_M_N;  // N m
  hydro::HullDiagnostics& diag;
  hydro::RadiationState& rad;  // the hull's radiation memory (hull.hpp), read and written
  const hydro::ReflectionSea* reflection;  // the reflection drift's per-run part (or nullptr)
};

// Buoyancy, Froude-Krylov, drag, resistance, C_A, damping, lift (HullModel::compute).
struct Hull {
  static constexpr std::string_view name = "hull";
  static void eval(const ForceInputs& in, hydro::Wrench& w) {
    hydro::WaterSurfaceView water;
    water.waves = in.env.waves;
    water.current = in.env.current;
    water.reflection = in.reflection;
    in.hull.compute(in.s, water, in.t, w, &in.diag, &in.rad);
  }
};

// The thrusters' end-of-step thrusts (ThrusterBank).
struct Thrusters {
  static constexpr std::string_view name = "thrusters";
  static void eval(const ForceInputs& in, hydro::Wrench& w) {
    w = in.thrusters.wrench_about(in.r_cg_B);
  }
};

// Windage (hydro::wind_wrench_B) in the air velocity relative to the reference point; zero
// without a wind model.
struct Wind {
  static constexpr std::string_view name = "wind";
  static void eval(const ForceInputs& in, hydro::Wrench& w) {
    if (in.env.wind == nullptr) {
      w = hydro::Wrench{};
      return;
    }
    const hydro::BodyState& s = in.s;
    const Eigen::Vector3d v_rel_air_B = s.q_NB.conjugate() * in.env.wind->velocity_N() -
                                        (s.v_NC_B - s.w_NB_B.cross(in.r_cg_B));  // air - v_R
    const Eigen::Matrix<double, 6, 1> ww =
        hydro::wind_wrench_B(in.windage, in.env.wind->spec().air_density, v_rel_air_B);
    w.F_B = ww.head<3>();
    // Moment given about the reference point: about the CG it is M_R + (0 - r_cg) x F.
    w.M_B = ww.tail<3>() - in.r_cg_B.cross(w.F_B);
  }
};

// m g through the CG (world gravity is zero: it passes through the added-mass scaling).
struct Gravity {
  static constexpr std::string_view name = "gravity";
  static void eval(const ForceInputs& in, hydro::Wrench& w) { w = in.hull.gravity(in.s.q_NB); }
};

// The held external force and moment (a mooring line in tests and tools), given in N.
struct External {
  static constexpr std::string_view name = "external";
  static void eval(const ForceInputs& in, hydro::Wrench& w) {
    w.F_B = in.s.q_NB.conjugate() * in.external_F_N;
    w.M_B = in.s.q_NB.conjugate() * in.external_M_N;
  }
};

// The frame terms that make Bullet's integrator solve Fossen's equations with the added mass
// (HullModel::frame_terms), relative to the water the hull floats in (current and waves), as C_A
// in compute(): hull.cpp, the derivation.
struct Frame {
  static constexpr std::string_view name = "frame";
  static void eval(const ForceInputs& in, hydro::Wrench& w) {
    const Eigen::Vector3d v_r = in.s.v_NC_B - in.diag.water_B;
    w = in.hull.frame_terms(v_r, in.s.w_NB_B, in.s.q_NB, in.diag.added_mass_factor);
  }
};

// The terms in the order of the sum.
using ForceTerms = std::tuple<Hull, Thrusters, Wind, Gravity, External, Frame>;
inline constexpr std::size_t kCount = std::tuple_size_v<ForceTerms>;

// f(index, term) for each term, in order (no allocation, no virtual call).
template <class F>
constexpr void for_each_term(F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (f(std::integral_constant<std::size_t, I>{}, std::tuple_element_t<I, ForceTerms>{}), ...);
  }
  (std::make_index_sequence<kCount>{});
}

inline constexpr std::array<std::string_view, kCount> kNames = [] {
  std::array<std::string_view, kCount> a{};
  for_each_term([&](auto i, auto term) { a[i] = decltype(term)::name; });
  return a;
}();

}  // namespace usvsim::forces
