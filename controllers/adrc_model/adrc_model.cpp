// usvsim controller plugin "adrc_model": the study's ADRC (controllers/adrc/adrc.cpp, the
// same three loops from usvsim/blocks/adrc_loops.hpp) given the known part of the dynamics
// and a scaled disturbance feedforward: the paper's future work ("scaling the feedforward
// term and incorporating known system dynamics to better distinguish internal and external
// effects", paper.tex, Conclusion). docs/ADRC_MODEL.md describes it and its results.
//
// Per channel the ESO is the model-assisted one (Han 2009's ESO with a known f0, e.g. Gao's
// "model-assisted ADRC"):
//   surge    u'   = f0_u + x2 + b0 Fx,     Fx = (u0 - f0_u - k_ff z2_f) / b0
//   heading  psi'' = f0_psi + x3 + b0 Mz,  Mz = (u0 - f0_psi - k_ff z3_f) / b0
//   lateral  e''  = f0_e + x3 + b0 F_lat,  F_lat = (u0 - f0_e - k_ff z3_f) / b0
// where u0 is the plain ADRC's law (surge P loop, NLSEF), z*_f the ESO's disturbance
// estimate (through an optional first-order low-pass, ff_tau) and k_ff in [0, 1] the
// fraction of it fed forward. What remains in z3 is the external disturbance (current,
// wind, waves) plus the model's error: the diagnostics show it.
//
// f0 comes from the vessel's 3-DOF manoeuvring model that the host passes (ABI 1.2,
// usvsim_maneuvering_model; the model `usvsim verify` runs), evaluated on the measured
// state with the realised generalised force tau = (fx, fy, mz)_realised (ABI 1.1):
//   nu_g = (u, v + x_cg r, r)        (the measured reference-point velocity moved to the CG)
//   a    = M^-1 (tau - C(nu_g) nu_g + d(nu_g))   (no current: the plugin cannot know it)
//   f0_u   = a_u - b0m_u fx
//   f0_psi = a_r - b0m_psi mz
//   f0_e   = a_u sin(dpsi) + (a_v - x_cg a_r) cos(dpsi) + (u cos dpsi - v sin dpsi)(r - kappa
//            s_dot) - b0m_e fy cos(dpsi),   dpsi = psi - psi_path,
//            s_dot = (u cos dpsi - v sin dpsi) / (1 - kappa e)   (Frenet kinematics of e)
// with the model gains b0m_u = (M^-1)_11, b0m_psi = (M^-1)_33, b0m_e = (M^-1)_22 - x_cg
// (M^-1)_32: b0 "from the real geometry". The loops' b0 = b0m * b0_scale (as in adrc).
//
// Configuration: every key of adrc (same defaults, see controllers/adrc/adrc.cpp) and
// kModelKeys below (the plugin's key table, ABI 1.4, is adrc's followed by these;
// `usvsim plugins --config adrc_model` prints it):
//
//  model                        use the host's 3-DOF model for f0 and b0; false: f0 = 0 and
//                               adrc's b0 (with all k_ff = 1 and ff_tau = 0 this is plain adrc,
//                               bit for bit)
//  surge/heading/lateral.model  false: f0 = 0 in this channel (b0 still from the model)
//  surge/heading/lateral.k_ff   in [0, 1]: fraction of the channel's disturbance estimate (surge
//                               z2, heading and lateral z3) fed forward
//  surge/heading/lateral.ff_tau >= 0 s: low-pass time constant on it before the feedforward
//
// With model: true the host must pass the model and the realised forces (ABI >= 1.2 and a
// vessel asset with a reference_model); otherwise the first step fails with a message.
//
// Diagnostics: those of adrc (surge.z2, heading.z3, lateral.z3 are the disturbance
// estimates) and surge.f0, heading.f0, lateral.f0 (the known accelerations).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "usvsim/blocks/blocks.hpp"
#include "usvsim/controller_abi.h"

namespace {

using usvsim::blocks::Bounds;
using usvsim::blocks::Config;

using usvsim::blocks::flag_key;
using usvsim::blocks::number_key;

// The keys of this plugin beyond adrc's (see the file comment).
inline constexpr std::array kModelKeys = {
    flag_key("model", true, "use the host's 3-DOF model for f0 and b0"),
    flag_key("surge.model", true, "false: f0 = 0 in this channel"),
    flag_key("heading.model", true, "false: f0 = 0 in this channel"),
    flag_key("lateral.model", true, "false: f0 = 0 in this channel"),
    number_key("surge.k_ff", 1.0, "-", "in [0, 1]: fraction of z2 fed forward"),
    number_key("heading.k_ff", 1.0, "-", "in [0, 1]: fraction of z3 fed forward"),
    number_key("lateral.k_ff", 1.0, "-", "in [0, 1]: fraction of z3 fed forward"),
    number_key("surge.ff_tau", 0.0, "s", "low-pass time constant on z2 before the feedforward"),
    number_key("heading.ff_tau", 0.0, "s", "low-pass time constant on z3 before the feedforward"),
    number_key("lateral.ff_tau", 0.0, "s", "low-pass time constant on z3 before the feedforward"),
};
inline constexpr auto kAdrcModelKeys =
    usvsim::blocks::concat_keys(usvsim::blocks::kAdrcKeys, kModelKeys);

class AdrcModelController {
 public:
  explicit AdrcModelController(std::string_view config_yaml) {
    Config cfg = Config::parse(config_yaml);
    const usvsim::blocks::KeyTable keys = config_keys();
    loops_.read(cfg, keys);
    use_model_ = keys.flag(cfg, "model");
    model_ch_[0] = keys.flag(cfg, "surge.model");
    model_ch_[1] = keys.flag(cfg, "heading.model");
    model_ch_[2] = keys.flag(cfg, "lateral.model");
    const Bounds unit = Bounds::closed(0.0, 1.0);
    ff_.surge.k_ff = keys.number(cfg, "surge.k_ff", unit);
    ff_.heading.k_ff = keys.number(cfg, "heading.k_ff", unit);
    ff_.lateral.k_ff = keys.number(cfg, "lateral.k_ff", unit);
    loops_.set_disturbance_filters(keys.number(cfg, "surge.ff_tau", Bounds::non_negative()),
                                   keys.number(cfg, "heading.ff_tau", Bounds::non_negative()),
                                   keys.number(cfg, "lateral.ff_tau", Bounds::non_negative()));
    cfg.finish();
  }
  // ABI 1.4: adrc's keys, then kModelKeys.
  static constexpr usvsim::blocks::KeyTable config_keys() {
    return usvsim::blocks::KeyTable(kAdrcModelKeys);
  }

  void reset(uint64_t /*seed: deterministic*/) { loops_.reset(); }

  void step(const usvsim_controller_input& in, usvsim_controller_output& out) {
    if (use_model_) {
      if (!loops_.started()) start_model(in);
      known(in);
    }
    loops_.step(in, out, ff_);
    usvsim::blocks::add_diagnostic(out, "surge.f0", ff_.surge.f0);
    usvsim::blocks::add_diagnostic(out, "heading.f0", ff_.heading.f0);
    usvsim::blocks::add_diagnostic(out, "lateral.f0", ff_.lateral.f0);
  }

 private:
  void start_model(const usvsim_controller_input& in) {
    using usvsim::blocks::InputError;
    if (!usvsim::blocks::has_model(in)) {
      throw InputError(
          "adrc_model: the host passes no 3-DOF manoeuvring model (needs ABI >= 1.2 and a "
          "vessel asset with a reference_model); set `model: false` to run it as plain adrc");
    }
    if (!usvsim::blocks::has_realised_forces(in)) {
      throw InputError("adrc_model: the host passes no realised forces (ABI >= 1.1 needed)");
    }
    usvsim::blocks::check_mass_properties(in.vessel);
    dyn_ = usvsim::blocks::KnownDynamics(in.model, in.vessel.mass);
    x_cg_ = usvsim::blocks::has_field(in.vessel, in.vessel.x_cg) ? in.vessel.x_cg : 0.0;
    b0m_u_ = dyn_.inv11();
    b0m_psi_ = dyn_.inv33();
    b0m_e_ = dyn_.inv22() - x_cg_ * dyn_.inv23();
    loops_.set_model_b0({.surge = b0m_u_, .heading = b0m_psi_, .lateral = b0m_e_});
  }

  // The known accelerations f0 of the three channels (see the file comment).
  void known(const usvsim_controller_input& in) {
    const double fx = in.fx_realised, fy = in.fy_realised, mz = in.mz_realised;
    const auto a = dyn_.nu_dot(in.u, in.v + x_cg_ * in.r, in.r, fx, fy, mz);
    ff_.surge.f0 = a[0] - b0m_u_ * fx;
    ff_.heading.f0 = a[2] - b0m_psi_ * mz;
    const double dpsi = in.psi - in.path_heading;
    const double c = std::cos(dpsi), s = std::sin(dpsi);
    const double along = in.u * c - in.v * s;
    // 1 - kappa e > 0 inside the path's radius of curvature; kept >= 0.1 (e at 90 % of the
    // radius) so that a far excursion cannot divide by zero.
    const double s_dot = along / std::max(1.0 - in.path_curvature * in.xte, 0.1);
    const double v_dot_ref = a[1] - x_cg_ * a[2];
    ff_.lateral.f0 =
        a[0] * s + v_dot_ref * c + along * (in.r - in.path_curvature * s_dot) - b0m_e_ * fy * c;
    if (!model_ch_[0]) ff_.surge.f0 = 0.0;
    if (!model_ch_[1]) ff_.heading.f0 = 0.0;
    if (!model_ch_[2]) ff_.lateral.f0 = 0.0;
  }

  usvsim::blocks::AdrcLoops loops_;
  usvsim::blocks::Feedforward ff_;
  bool use_model_ = true;
  bool model_ch_[3] = {true, true, true};  // surge, heading, lateral: f0 from the model
  usvsim::blocks::KnownDynamics dyn_;
  double x_cg_ = 0.0;
  double b0m_u_ = 0.0, b0m_psi_ = 0.0, b0m_e_ = 0.0;
};

}  // namespace

USVSIM_DEFINE_CONTROLLER(AdrcModelController, "adrc_model",
                         "model-assisted ADRC: ESO with the vessel's 3-DOF model as known "
                         "dynamics, scaled disturbance feedforward k_ff per channel")
