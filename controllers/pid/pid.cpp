// usvsim controller plugin "pid": the study's baseline. One PID loop per channel, with the
// same inputs and outputs as "adrc":
//   surge   (Fx):    e = u_ref - u
//   heading (Mz):    e = wrap(psi_ref - psi)
//   lateral (F_lat): e = lateral_ref - xte, force along the path normal, projected into the
//                    body like the ADRC's, Fy = F_lat cos(psi - psi_path).
//
// Each loop (Astrom & Murray 2008, "Feedback Systems", sec. 10.4-10.5):
//   P = kp e
//   D: derivative on the measurement (no kick when the setpoint jumps), low-pass filtered
//      with time constant tf, discretised by backward Euler:
//        D_k = (tf D_{k-1} - kd (y_k - y_{k-1})) / (tf + h)
//   u = clamp(P + I + D, lo, hi) against the channel's thruster-limited force range
//      (blocks::force_limits),
//   I: forward Euler with back-calculation anti-windup (tracking time constant tt):
//        I_{k+1} = I_k + h (ki e + (u - (P + I + D)) / tt).
//
// Configuration (the scenario's controller.config map; every key optional): kPidKeys below,
// which the plugin exports (ABI 1.4) and reads its defaults from (`usvsim plugins --config
// pid` prints it): per channel surge, heading, lateral the keys enabled, kp, ki, kd, tf
// (derivative filter time constant) and tt (anti-windup tracking time constant).
//
// The defaults put each loop at about the bandwidth of the matching "adrc" default loop
// (surge ~1 rad/s with the 200 kg effective mass, heading ~0.67 rad/s with ~150 kg m^2,
// lateral ~0.4 rad/s with ~320 kg) so that both start from the same effort; they are not
// tuned on the full simulator.
//
// Diagnostics: surge.e, surge.i, heading.e, heading.i, lateral.e, lateral.i,
// lateral.f_path.
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "usvsim/blocks/blocks.hpp"
#include "usvsim/controller_abi.h"

namespace {

using usvsim::blocks::Bounds;
using usvsim::blocks::Config;

// The keys and their defaults, in the order tools/tune.py searches them (heading, lateral,
// surge; P, D, I, then the filter and anti-windup time constants).
inline constexpr std::array kPidKeys = {
    usvsim::blocks::flag_key("heading.enabled", true, "false: Mz = 0"),
    usvsim::blocks::number_key("heading.kp", 70.0, "N m/rad", "proportional gain"),
    usvsim::blocks::number_key("heading.kd", 180.0, "N m s/rad", "derivative gain"),
    usvsim::blocks::number_key("heading.ki", 8.0, "N m/(rad s)", "integral gain"),
    usvsim::blocks::number_key("heading.tf", 0.2, "s", "derivative filter time constant"),
    usvsim::blocks::number_key("heading.tt", 3.0, "s", "anti-windup tracking time constant"),
    usvsim::blocks::flag_key("lateral.enabled", true, "false: Fy = 0"),
    usvsim::blocks::number_key("lateral.kp", 30.0, "N/m", "proportional gain"),
    usvsim::blocks::number_key("lateral.kd", 200.0, "N s/m", "derivative gain"),
    usvsim::blocks::number_key("lateral.ki", 2.0, "N/(m s)", "integral gain"),
    usvsim::blocks::number_key("lateral.tf", 0.3, "s", "derivative filter time constant"),
    usvsim::blocks::number_key("lateral.tt", 5.0, "s", "anti-windup tracking time constant"),
    usvsim::blocks::flag_key("surge.enabled", true, "false: Fx = 0"),
    usvsim::blocks::number_key("surge.kp", 200.0, "N/(m/s)", "proportional gain"),
    usvsim::blocks::number_key("surge.ki", 50.0, "N/m", "integral gain"),
    usvsim::blocks::number_key("surge.kd", 0.0, "N/(m/s^2)", "derivative gain"),
    usvsim::blocks::number_key("surge.tf", 0.2, "s", "derivative filter time constant"),
    usvsim::blocks::number_key("surge.tt", 2.0, "s", "anti-windup tracking time constant"),
};

// One channel's gains; read() sets every member, the defaults from kPidKeys.
struct PidGains {
  bool enabled = true;
  double kp = 0.0, ki = 0.0, kd = 0.0, tf = 1.0, tt = 1.0;

  void read(Config& cfg, const usvsim::blocks::KeyTable& keys, const std::string& ch) {
    enabled = keys.flag(cfg, ch + ".enabled");
    kp = keys.number(cfg, ch + ".kp", Bounds::non_negative());
    ki = keys.number(cfg, ch + ".ki", Bounds::non_negative());
    kd = keys.number(cfg, ch + ".kd", Bounds::non_negative());
    tf = keys.number(cfg, ch + ".tf", Bounds::positive());
    tt = keys.number(cfg, ch + ".tt", Bounds::positive());
  }
};

class Pid {
 public:
  void configure(const PidGains& g) { g_ = g; }
  void reset() {
    i_ = 0.0;
    d_ = 0.0;
  }
  // e: control error; dy: change of the measured output since the last tick; h: period.
  double update(double e, double dy, double h, double lo, double hi) {
    d_ = (g_.tf * d_ - g_.kd * dy) / (g_.tf + h);
    const double u_raw = g_.kp * e + i_ + d_;
    const double u = usvsim::blocks::clamp(u_raw, lo, hi);
    i_ += h * (g_.ki * e + (u - u_raw) / g_.tt);
    return u;
  }
  [[nodiscard]] double integral() const { return i_; }

 private:
  PidGains g_;
  double i_ = 0.0;
  double d_ = 0.0;
};

class PidController {
 public:
  explicit PidController(std::string_view config_yaml) {
    Config cfg = Config::parse(config_yaml);
    surge_g_.read(cfg, config_keys(), "surge");
    heading_g_.read(cfg, config_keys(), "heading");
    lateral_g_.read(cfg, config_keys(), "lateral");
    cfg.finish();
    surge_.configure(surge_g_);
    heading_.configure(heading_g_);
    lateral_.configure(lateral_g_);
  }

  // ABI 1.4: the keys and their defaults.
  static constexpr usvsim::blocks::KeyTable config_keys() {
    return usvsim::blocks::KeyTable(kPidKeys);
  }

  void reset(uint64_t /*seed: deterministic*/) { started_ = false; }

  void step(const usvsim_controller_input& in, usvsim_controller_output& out) {
    if (!started_) {
      limits_ = usvsim::blocks::force_limits(in.vessel);
      surge_.reset();
      heading_.reset();
      lateral_.reset();
      u_prev_ = in.u;
      psi_prev_ = in.psi;
      xte_prev_ = in.xte;
      started_ = true;
    }
    const double h = in.period;
    using usvsim::blocks::wrap_angle;

    const double e_u = in.u_ref - in.u;
    double fx = surge_.update(e_u, in.u - u_prev_, h, limits_.fx_min, limits_.fx_max);
    if (!surge_g_.enabled) fx = 0.0;

    const double e_psi = wrap_angle(in.psi_ref - in.psi);
    double mz =
        heading_.update(e_psi, wrap_angle(in.psi - psi_prev_), h, -limits_.mz_max, limits_.mz_max);
    if (!heading_g_.enabled) mz = 0.0;

    const double e_lat = in.lateral_ref - in.xte;
    double f_path = lateral_.update(e_lat, in.xte - xte_prev_, h, limits_.fy_min, limits_.fy_max);
    if (!lateral_g_.enabled) f_path = 0.0;
    const double fy = usvsim::blocks::project_lateral_force(f_path, in.psi, in.path_heading).fy;

    u_prev_ = in.u;
    psi_prev_ = in.psi;
    xte_prev_ = in.xte;

    usvsim::blocks::set_force_output(out, fx, fy, mz);
    using usvsim::blocks::add_diagnostic;
    add_diagnostic(out, "surge.e", e_u);
    add_diagnostic(out, "surge.i", surge_.integral());
    add_diagnostic(out, "heading.e", e_psi);
    add_diagnostic(out, "heading.i", heading_.integral());
    add_diagnostic(out, "lateral.e", e_lat);
    add_diagnostic(out, "lateral.i", lateral_.integral());
    add_diagnostic(out, "lateral.f_path", f_path);
  }

 private:
  PidGains surge_g_, heading_g_, lateral_g_;
  Pid surge_, heading_, lateral_;
  usvsim::blocks::ForceLimits limits_;
  bool started_ = false;
  double u_prev_ = 0.0, psi_prev_ = 0.0, xte_prev_ = 0.0;
};

}  // namespace

USVSIM_DEFINE_CONTROLLER(PidController, "pid",
                         "PID baseline: one PID per channel (surge speed, heading, lateral offset) "
                         "with back-calculation anti-windup and a filtered derivative")
