// Glue between a C++ controller class and the plain-C plugin ABI (controller_abi.h), plus
// helpers every plugin needs: force limits from the vessel constants, diagnostics, input
// checks.
//
// A controller class provides
//   explicit Controller(std::string_view config_yaml);        // may throw
//   void reset(uint64_t seed);                                // may throw
//   void step(const usvsim_controller_input&, usvsim_controller_output&);  // may throw
// optionally (ABI 1.4) its configuration keys and defaults (config_keys.hpp)
//   static constexpr KeyTable config_keys();
// and one line
//   USVSIM_DEFINE_CONTROLLER(Controller, "name", "one-line description")
// in one source file exports the ABI entry point. Exceptions never cross the boundary:
// ConfigError -> USVSIM_ERR_CONFIG, InputError -> USVSIM_ERR_INPUT, anything else ->
// USVSIM_ERR_INTERNAL, each with its message in the host's buffer.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include "config.hpp"
#include "config_keys.hpp"
#include "usvsim/controller_abi.h"

namespace usvsim::blocks {

// Bad or inconsistent input from the host.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline void write_error(char* err, size_t err_len, const char* msg) noexcept {
  if (err == nullptr || err_len == 0) return;
  std::snprintf(err, err_len, "%s", msg);
}

// Appends a named diagnostic (silently ignored beyond USVSIM_MAX_DIAGNOSTICS).
inline void add_diagnostic(usvsim_controller_output& out, const char* name, double value) noexcept {
  if (out.n_diagnostics >= USVSIM_MAX_DIAGNOSTICS) return;
  usvsim_diagnostic& d = out.diag[out.n_diagnostics++];
  std::snprintf(d.name, sizeof(d.name), "%s", name);
  d.value = value;
}

// A generalised-force output (the host mixes it) with no thruster commands and no
// diagnostics yet.
inline void set_force_output(usvsim_controller_output& out, double fx, double fy,
                             double mz) noexcept {
  out.flags = USVSIM_OUT_FORCES;
  out.fx = fx;
  out.fy = fy;
  out.mz = mz;
  out.n_thrusters = 0;
  out.n_diagnostics = 0;
}

// Throws InputError when `v` is not finite.
inline void require_finite(double v, const char* field) {
  if (!std::isfinite(v)) throw InputError(std::string("input field '") + field + "' is not finite");
}

// Sizes of the ABI 1.0 structs: the prefix every host fills (1.1 appended fields, see
// controller_abi.h).
inline constexpr size_t kInputSize_1_0 = offsetof(usvsim_controller_input, input_flags);
inline constexpr size_t kVesselSize_1_0 = offsetof(usvsim_vessel_constants, x_cg);

// True when the host's struct (which starts with its size) holds `Member` entirely.
template <class Struct, class Field>
[[nodiscard]] bool has_field(const Struct& s, const Field& member) noexcept {
  const auto* base = reinterpret_cast<const unsigned char*>(&s);
  const auto* f = reinterpret_cast<const unsigned char*>(&member);
  return s.struct_size >= static_cast<size_t>(f - base) + sizeof(Field);
}

// The realised generalised force (ABI 1.1) when the host provides it.
[[nodiscard]] inline bool has_realised_forces(const usvsim_controller_input& in) noexcept {
  return has_field(in, in.mz_realised) && (in.input_flags & USVSIM_IN_REALISED) != 0u;
}

// Added mass / inertia of the vessel constants (ABI 1.1), 0 when the host is older.
struct AddedMass {
  double surge = 0.0, sway = 0.0, yaw = 0.0;  // kg, kg, kg m^2 (A11, A22, A66 about the CG)
  bool known = false;                         // false: a 1.0 host, or the host gave zeros
};
[[nodiscard]] inline AddedMass added_mass(const usvsim_vessel_constants& v) noexcept {
  AddedMass a;
  if (!has_field(v, v.added_inertia_yaw)) return a;
  a.surge = v.added_mass_surge;
  a.sway = v.added_mass_sway;
  a.yaw = v.added_inertia_yaw;
  a.known = a.surge > 0.0 && a.sway > 0.0 && a.yaw > 0.0 && std::isfinite(a.surge) &&
            std::isfinite(a.sway) && std::isfinite(a.yaw);
  return a;
}

// Checks the parts of the input every controller here relies on. A 1.0 host's input (the
// prefix without the 1.1 fields) is accepted.
inline void check_input(const usvsim_controller_input& in) {
  if (in.struct_size < kInputSize_1_0) {
    throw InputError("input struct has " + std::to_string(in.struct_size) +
                     " bytes, this plugin needs at least " + std::to_string(kInputSize_1_0) +
                     " (ABI 1.0)");
  }
  if (!(in.period > 0.0) || !std::isfinite(in.period)) {
    throw InputError("input field 'period' must be a finite number > 0");
  }
  require_finite(in.t, "t");
  require_finite(in.x_N, "x_N");
  require_finite(in.y_N, "y_N");
  require_finite(in.psi, "psi");
  require_finite(in.u, "u");
  require_finite(in.v, "v");
  require_finite(in.r, "r");
  require_finite(in.psi_ref, "psi_ref");
  require_finite(in.u_ref, "u_ref");
  require_finite(in.lateral_ref, "lateral_ref");
  require_finite(in.xte, "xte");
  require_finite(in.path_heading, "path_heading");
  require_finite(in.path_curvature, "path_curvature");
  if (has_realised_forces(in)) {
    require_finite(in.fx_realised, "fx_realised");
    require_finite(in.fy_realised, "fy_realised");
    require_finite(in.mz_realised, "mz_realised");
  }
}

// Independent per-channel limits of the generalized force that the three-thruster
// layout of the paper can produce (thrusters in the order of the mixer: 0 = port stern
// F_SL, 1 = starboard stern F_SR, 2 = bow F_B). With the small-angle mixer
// Fx = cos(a) (F_SL + F_SR), Mz = y_ST cos(a) (F_SL - F_SR) + x_BT F_B:
//   fx in [2 cos(a) T_rev, 2 cos(a) T_fwd]   (both sterns at one limit),
//   |mz| <= y_ST cos(a) (T_fwd - T_rev)     (one stern forward, one reverse, Fy = 0),
//   fy in [T_B,rev, T_B,fwd]                  (bow thruster),
// where T_fwd / T_rev are the weaker stern thruster's limits. The limits are coupled in
// reality (full Fx leaves no yaw authority); controllers use them for anti-windup and
// output clamps only. A vessel with two thrusters (no bow thruster) gets fy = 0.
struct ForceLimits {
  double fx_min = 0.0;  // N (negative)
  double fx_max = 0.0;  // N
  double fy_min = 0.0;  // N (negative)
  double fy_max = 0.0;  // N
  double mz_max = 0.0;  // N m, symmetric
};

inline ForceLimits force_limits(const usvsim_vessel_constants& v) {
  if (v.struct_size < kVesselSize_1_0) {
    throw InputError("vessel constants struct has " + std::to_string(v.struct_size) + " bytes");
  }
  if (v.n_thrusters < 2 || v.n_thrusters > USVSIM_MAX_THRUSTERS) {
    throw InputError("vessel.n_thrusters = " + std::to_string(v.n_thrusters) +
                     ": the controller needs two stern thrusters (and optionally a bow thruster)");
  }
  for (uint32_t i = 0; i < std::min<uint32_t>(v.n_thrusters, 3u); ++i) {
    if (!(v.thrust_max[i] > 0.0) || !(v.thrust_min[i] <= 0.0) || !std::isfinite(v.thrust_max[i]) ||
        !std::isfinite(v.thrust_min[i])) {
      throw InputError("vessel.thrust_max/thrust_min[" + std::to_string(i) +
                       "] must satisfy thrust_min <= 0 < thrust_max");
    }
  }
  if (!(v.y_stern_thruster > 0.0) || !std::isfinite(v.y_stern_thruster)) {
    throw InputError("vessel.y_stern_thruster must be > 0");
  }
  if (!(std::abs(v.alpha_stern) < 1.5) || !std::isfinite(v.alpha_stern)) {
    throw InputError("vessel.alpha_stern must be in (-1.5, 1.5) rad");
  }
  const double ca = std::cos(v.alpha_stern);
  const double t_fwd = std::min(v.thrust_max[0], v.thrust_max[1]);
  const double t_rev = std::max(v.thrust_min[0], v.thrust_min[1]);
  ForceLimits l;
  l.fx_min = 2.0 * ca * t_rev;
  l.fx_max = 2.0 * ca * t_fwd;
  l.mz_max = v.y_stern_thruster * ca * (t_fwd - t_rev);
  if (v.n_thrusters >= 3) {
    l.fy_min = v.thrust_min[2];
    l.fy_max = v.thrust_max[2];
  }
  return l;
}

inline void check_mass_properties(const usvsim_vessel_constants& v) {
  if (!(v.mass > 0.0) || !std::isfinite(v.mass)) throw InputError("vessel.mass must be > 0");
  if (!(v.inertia_zz > 0.0) || !std::isfinite(v.inertia_zz)) {
    throw InputError("vessel.inertia_zz must be > 0");
  }
}

namespace detail {

template <class Controller>
struct Glue {
  static void* create(const char* config_yaml, char* err, size_t err_len) noexcept {
    try {
      return new Controller(std::string_view(config_yaml != nullptr ? config_yaml : "{}"));
    } catch (const std::exception& e) {
      write_error(err, err_len, e.what());
    } catch (...) {
      write_error(err, err_len, "unknown error in create");
    }
    return nullptr;
  }
  static void destroy(void* self) noexcept { delete static_cast<Controller*>(self); }
  static int code_of(const std::exception& e) noexcept {
    if (dynamic_cast<const ConfigError*>(&e) != nullptr) return USVSIM_ERR_CONFIG;
    if (dynamic_cast<const InputError*>(&e) != nullptr) return USVSIM_ERR_INPUT;
    return USVSIM_ERR_INTERNAL;
  }
  static int reset(void* self, uint64_t seed, char* err, size_t err_len) noexcept {
    if (self == nullptr) {
      write_error(err, err_len, "reset called without an instance");
      return USVSIM_ERR_INTERNAL;
    }
    try {
      static_cast<Controller*>(self)->reset(seed);
      return USVSIM_OK;
    } catch (const std::exception& e) {
      write_error(err, err_len, e.what());
      return code_of(e);
    } catch (...) {
      write_error(err, err_len, "unknown error in reset");
      return USVSIM_ERR_INTERNAL;
    }
  }
  static int step(void* self, const usvsim_controller_input* in, usvsim_controller_output* out,
                  char* err, size_t err_len) noexcept {
    if (self == nullptr || in == nullptr || out == nullptr) {
      write_error(err, err_len, "step called with a null pointer");
      return USVSIM_ERR_INPUT;
    }
    if (out->struct_size < sizeof(usvsim_controller_output)) {
      write_error(err, err_len, "output struct is shorter than this plugin's ABI");
      return USVSIM_ERR_INPUT;
    }
    try {
      check_input(*in);
      static_cast<Controller*>(self)->step(*in, *out);
      return USVSIM_OK;
    } catch (const std::exception& e) {
      write_error(err, err_len, e.what());
      return code_of(e);
    } catch (...) {
      write_error(err, err_len, "unknown error in step");
      return USVSIM_ERR_INTERNAL;
    }
  }
  // ABI 1.3: a controller class that is copy-assignable (its state is plain members, as every
  // controller built from these blocks) copies its state by assignment.
  static int copy_state(void* dst, const void* src, char* err, size_t err_len) noexcept {
    if (dst == nullptr || src == nullptr) {
      write_error(err, err_len, "copy_state called with a null instance");
      return USVSIM_ERR_INTERNAL;
    }
    try {
      *static_cast<Controller*>(dst) = *static_cast<const Controller*>(src);
      return USVSIM_OK;
    } catch (const std::exception& e) {
      write_error(err, err_len, e.what());
      return USVSIM_ERR_INTERNAL;
    }
  }
  static constexpr auto copy_state_fn() noexcept {
    using Fn = int (*)(void*, const void*, char*, size_t);
    if constexpr (std::is_copy_assignable_v<Controller>) {
      return static_cast<Fn>(&copy_state);
    } else {
      return static_cast<Fn>(nullptr);
    }
  }
  // ABI 1.4: the table of a controller class with a static config_keys() (a KeyTable).
  static const usvsim_config_table* config_keys() noexcept {
    static constexpr usvsim_config_table table = Controller::config_keys().table();
    return &table;
  }
  static constexpr auto config_keys_fn() noexcept {
    using Fn = const usvsim_config_table* (*)();
    if constexpr (requires { Controller::config_keys(); }) {
      return static_cast<Fn>(&config_keys);
    } else {
      return static_cast<Fn>(nullptr);
    }
  }
};

}  // namespace detail
}  // namespace usvsim::blocks

// Exports the ABI entry point for `Class`. Use once per plugin, at namespace scope.
#define USVSIM_DEFINE_CONTROLLER(Class, NAME, DESCRIPTION)                                   \
  extern "C" USVSIM_PLUGIN_EXPORT const usvsim_controller_descriptor* usvsim_controller_get( \
      uint32_t /*host_abi_version*/) {                                                       \
    static const usvsim_controller_descriptor descriptor = {                                 \
        USVSIM_CONTROLLER_ABI_VERSION,                                                       \
        static_cast<uint32_t>(sizeof(usvsim_controller_descriptor)),                         \
        NAME,                                                                                \
        DESCRIPTION,                                                                         \
        &::usvsim::blocks::detail::Glue<Class>::create,                                      \
        &::usvsim::blocks::detail::Glue<Class>::destroy,                                     \
        &::usvsim::blocks::detail::Glue<Class>::reset,                                       \
        &::usvsim::blocks::detail::Glue<Class>::step,                                        \
        ::usvsim::blocks::detail::Glue<Class>::copy_state_fn(),                              \
        ::usvsim::blocks::detail::Glue<Class>::config_keys_fn()};                            \
    return &descriptor;                                                                      \
  }
