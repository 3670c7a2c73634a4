// The three ADRC loops of the study's controller (paper.tex, "Controller Design"; Han 2009),
// shared by the plugins `adrc` and `adrc_model` (controllers/adrc/adrc.cpp documents the
// loops and every configuration key read here).
//
// AdrcLoops::step takes, per channel, the known part of the dynamics (Feedforward):
//   f0    the known acceleration other than b0 u in the ESO's model, z2' = z3 + f0 + b0 u
//         (second-order channels; the surge ESO: z1' = z2 + f0 + b0 u);
//   k_ff  the fraction of the estimated remaining disturbance that the control law cancels,
//         u = (u0 - f0 - k_ff z3_f) / b0, with z3_f = z3 or z3 through a first-order low-pass.
// With f0 = 0 and k_ff = 1 (Feedforward{}) the arithmetic is exactly plain ADRC's: adding
// 0.0 and multiplying by 1.0 are exact in IEEE 754, so `adrc` (which passes Feedforward{})
// and `adrc_model` with its model off and k_ff = 1 give bit-identical outputs
// (tests/unit/ctrl_adrc_model.cpp checks it).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "adrc.hpp"
#include "adrc_keys.hpp"
#include "config.hpp"
#include "config_keys.hpp"
#include "math.hpp"
#include "plugin.hpp"

namespace usvsim::blocks {

inline constexpr double kAuto = std::numeric_limits<double>::quiet_NaN();

inline double optional_or_auto(Config& cfg, const std::string& key, const Bounds& b) {
  const auto v = cfg.optional(key, b);
  return v ? *v : kAuto;
}

// Gains of one second-order (TD + ESO + NLSEF) channel; NaN = derive at the first step. read()
// sets every member: the defaults are those of the key table (adrc_keys.hpp).
struct SecondOrderGains {
  bool enabled = true;
  double r0 = 0.0, h0 = kAuto;
  double wo = 0.0, beta1 = kAuto, beta2 = kAuto, beta3 = kAuto, delta = 0.0, b0 = kAuto;
  double b0_scale = 0.0;
  double c = 0.0, r1 = 0.0, h1 = 0.0;
  double wf = 0.0;  // measurement prefilter bandwidth (used with `prefilter: true`)

  void read(Config& cfg, const std::string& ch, const KeyTable& keys) {
    enabled = keys.flag(cfg, ch + ".enabled");
    r0 = keys.number(cfg, ch + ".r0", Bounds::positive());
    h0 = optional_or_auto(cfg, ch + ".h0", Bounds::positive());
    wo = keys.number(cfg, ch + ".wo", Bounds::positive());
    beta1 = optional_or_auto(cfg, ch + ".beta1", Bounds::positive());
    beta2 = optional_or_auto(cfg, ch + ".beta2", Bounds::positive());
    beta3 = optional_or_auto(cfg, ch + ".beta3", Bounds::positive());
    delta = keys.number(cfg, ch + ".delta", Bounds::positive());
    b0 = optional_or_auto(cfg, ch + ".b0", Bounds::positive());
    b0_scale = keys.number(cfg, ch + ".b0_scale", Bounds::positive());
    c = keys.number(cfg, ch + ".c", Bounds::positive());
    r1 = keys.number(cfg, ch + ".r1", Bounds::positive());
    h1 = keys.number(cfg, ch + ".h1", Bounds::positive());
    wf = keys.number(cfg, ch + ".wf", Bounds::positive());
  }
};

struct SurgeGains {
  bool enabled = true;
  double r0 = 0.0, h0 = kAuto;
  double wo = 0.0, beta1 = kAuto, beta2 = kAuto, delta = 0.0, b0 = kAuto;
  double b0_scale = 0.0;
  double kp = 0.0;
  double wf = 0.0;

  void read(Config& cfg, const KeyTable& keys) {
    enabled = keys.flag(cfg, "surge.enabled");
    r0 = keys.number(cfg, "surge.r0", Bounds::positive());
    h0 = optional_or_auto(cfg, "surge.h0", Bounds::positive());
    wo = keys.number(cfg, "surge.wo", Bounds::positive());
    beta1 = optional_or_auto(cfg, "surge.beta1", Bounds::positive());
    beta2 = optional_or_auto(cfg, "surge.beta2", Bounds::positive());
    delta = keys.number(cfg, "surge.delta", Bounds::positive());
    b0 = optional_or_auto(cfg, "surge.b0", Bounds::positive());
    b0_scale = keys.number(cfg, "surge.b0_scale", Bounds::positive());
    kp = keys.number(cfg, "surge.kp", Bounds::positive());
    wf = keys.number(cfg, "surge.wf", Bounds::positive());
  }
};

// The documented defaults of a second-order channel ("heading" or "lateral"): those of the key
// table, with h0, beta* and b0 derived at the first step.
inline SecondOrderGains second_order_defaults(const std::string& ch) {
  Config none = Config::parse("{}");
  SecondOrderGains g;
  g.read(none, ch, KeyTable(kAdrcKeys));
  return g;
}
inline SecondOrderGains heading_defaults() { return second_order_defaults("heading"); }
inline SecondOrderGains lateral_defaults() { return second_order_defaults("lateral"); }

// Explicit Euler keeps the ESO's linear zone stable and non-oscillatory for wo h < 1
// (poles of I + h A at 1 - wo h); refuse gains beyond that.
inline void check_discrete(const char* channel, double beta1, double order, double h) {
  if (beta1 * h >= order) {
    throw ConfigError(std::string(channel) + ": ESO beta1 * period = " + std::to_string(beta1 * h) +
                      " >= " + std::to_string(static_cast<int>(order)) +
                      " (wo * period >= 1): the discrete observer would ring or diverge; lower "
                      "wo/beta1 or the controller period");
  }
}

// First-order low-pass (backward Euler, exact DC gain 1) on a disturbance estimate; a time
// constant of 0 passes the input through unchanged.
class DisturbanceFilter {
 public:
  void configure(double tau, double h) noexcept { a_ = tau > 0.0 ? h / (tau + h) : 1.0; }
  void reset(double x) noexcept { y_ = x; }
  double update(double x) noexcept {
    if (a_ == 1.0) return y_ = x;
    y_ += a_ * (x - y_);
    return y_;
  }

 private:
  double a_ = 1.0;
  double y_ = 0.0;
};

// The known dynamics and the disturbance feedforward of one channel (see the file comment).
struct ChannelFeedforward {
  double f0 = 0.0;    // known acceleration (units of y per s^2; surge: m/s^2)
  double k_ff = 1.0;  // fraction of the (filtered) ESO disturbance estimate cancelled
};
struct Feedforward {
  ChannelFeedforward surge, heading, lateral;
};

// TD + third-order ESO + NLSEF.
class SecondOrderChannel {
 public:
  void configure(const SecondOrderGains& g, double h, double b0_default, const char* name) {
    const double b0 = (std::isnan(g.b0) ? b0_default : g.b0) * g.b0_scale;
    auto p = EsoParams::from_bandwidth(g.wo, b0, g.delta, h);
    if (!std::isnan(g.beta1)) p.beta1 = g.beta1;
    if (!std::isnan(g.beta2)) p.beta2 = g.beta2;
    if (!std::isnan(g.beta3)) p.beta3 = g.beta3;
    check_discrete(name, p.beta1, 3.0, h);
    eso_ = ExtendedStateObserver(p);
    td_ = TrackingDifferentiator(g.r0, std::isnan(g.h0) ? h : g.h0, h);
    nlsef_ = Nlsef(g.c, g.r1, g.h1);
    b0_ = b0;
    yf_ = MeasurementPrefilter(g.wf, h);
    wf_ = MeasurementPrefilter(g.wf, h);
  }
  // Measurement prefilter (see AdrcLoops::set_prefilter); call before the first step.
  void set_prefilter(bool on, bool lag_comp) noexcept {
    prefilter_ = on;
    lag_comp_ = lag_comp;
  }
  void set_disturbance_filter(double tau, double h) noexcept { z3_filter_.configure(tau, h); }
  void start(double y, double ydot) {
    td_.reset(y, 0.0);
    eso_.reset(y, ydot, 0.0);
    yf_.reset(y, ydot);
    wf_.reset(0.0, 0.0);
    z3_filter_.reset(0.0);
    z3_ff_ = 0.0;
    u_applied_ = 0.0;
  }
  // One tick: ESO with the newest measurement y, the last applied control and the known
  // dynamics ff.f0, TD towards ref, control law. With wrap, the position error is wrapped to
  // (-pi, pi] and the TD takes the reference on the branch nearest its state. Returns the
  // clamped control.
  double update(double ref, double y, bool wrap, double lo, double hi,
                const ChannelFeedforward& ff = {}) {
    double z1 = 0.0, z2 = 0.0;
    if (prefilter_) {
      // The ESO sees the filtered plant: y_f = F y, known input w_f = F (b0 u + f0).
      yf_.update(y);
      wf_.update(b0_ * u_applied_ + ff.f0);
      eso_.update(yf_.value(), 0.0, wf_.value());
      z1 = eso_.z1();
      z2 = eso_.z2();
      if (lag_comp_) {
        // y = F^-1 y_f = y_f + 2 y_f' / wf + y_f'' / wf^2, with the ESO's y_f ~ z1, y_f' ~ z2,
        // y_f'' = w_f + z3 and y_f''' ~ w_f' (the disturbance held constant, as the ESO holds
        // it).
        const double w = yf_.wf();
        const double acc = wf_.value() + eso_.z3();
        z1 = eso_.z1() + 2.0 * eso_.z2() / w + acc / (w * w);
        z2 = eso_.z2() + 2.0 * acc / w + wf_.rate() / (w * w);
      }
    } else {
      eso_.update(y, u_applied_, ff.f0);
      z1 = eso_.z1();
      z2 = eso_.z2();
    }
    y_hat_ = z1;
    ydot_hat_ = z2;
    const double v = wrap ? td_.v1() + wrap_angle(ref - td_.v1()) : ref;
    td_.update(v);
    double e1 = td_.v1() - z1;
    if (wrap) e1 = wrap_angle(e1);
    const double e2 = td_.v2() - z2;
    const double u0 = nlsef_(e1, e2);
    z3_ff_ = z3_filter_.update(eso_.z3());
    return clamp((u0 - ff.f0 - ff.k_ff * z3_ff_) / b0_, lo, hi);
  }
  // The control (in the ESO's model units) that acts until the next tick.
  void set_applied(double u) { u_applied_ = u; }
  [[nodiscard]] const ExtendedStateObserver& eso() const { return eso_; }
  [[nodiscard]] const TrackingDifferentiator& td() const { return td_; }
  [[nodiscard]] double b0() const { return b0_; }
  [[nodiscard]] double z3_feedforward() const { return z3_ff_; }
  // The output and rate estimates the last control law used: the ESO's z1, z2, or with the
  // prefilter and its lag compensation F^-1 applied to them.
  [[nodiscard]] double y_hat() const { return y_hat_; }
  [[nodiscard]] double ydot_hat() const { return ydot_hat_; }

 private:
  TrackingDifferentiator td_;
  ExtendedStateObserver eso_;
  Nlsef nlsef_;
  DisturbanceFilter z3_filter_;
  MeasurementPrefilter yf_, wf_;  // on the measurement and on the ESO's known input
  bool prefilter_ = false, lag_comp_ = true;
  double b0_ = 1.0;
  double z3_ff_ = 0.0;
  double u_applied_ = 0.0;
  double y_hat_ = 0.0, ydot_hat_ = 0.0;
};

// Unscaled control gains b0 of the three channels (1/kg, 1/(kg m^2), 1/kg); NaN where the
// default of plain ADRC applies (rigid body + the added masses of the vessel constants).
struct ChannelB0 {
  double surge = kAuto, heading = kAuto, lateral = kAuto;
};

// Surge (first order on speed), heading and lateral loops of the study's ADRC.
class AdrcLoops {
 public:
  // Reads every key documented in controllers/adrc/adrc.cpp, the defaults from `keys` (which
  // holds kAdrcKeys; the caller calls cfg.finish()).
  void read(Config& cfg, const KeyTable& keys) {
    use_realised_ = keys.flag(cfg, "realised_forces");
    prefilter_ = keys.flag(cfg, "prefilter");
    lag_comp_ = keys.flag(cfg, "prefilter_lag_comp");
    surge_gains_.read(cfg, keys);
    heading_gains_.read(cfg, "heading", keys);
    lateral_gains_.read(cfg, "lateral", keys);
  }
  // Time constants (s) of the low-pass on each channel's disturbance estimate before the
  // feedforward (0: none). Call before the first step.
  void set_disturbance_filters(double surge_tau, double heading_tau, double lateral_tau) {
    ff_tau_[0] = surge_tau;
    ff_tau_[1] = heading_tau;
    ff_tau_[2] = lateral_tau;
  }
  // Model-derived b0 (before b0_scale) replacing the defaults; call before the first step.
  void set_model_b0(const ChannelB0& b0) { model_b0_ = b0; }

  void reset() { started_ = false; }
  [[nodiscard]] bool started() const { return started_; }

  void step(const usvsim_controller_input& in, usvsim_controller_output& out,
            const Feedforward& ff = {}) {
    if (!started_) start(in);
    if (std::abs(in.period - h_) > 1e-9 * h_) {
      throw InputError("controller period changed from " + std::to_string(h_) + " s to " +
                       std::to_string(in.period) + " s without reset");
    }
    const double dpsi_path = in.psi - in.path_heading;
    // The control that acted until now: the realised forces when the host gives them.
    if (use_realised_ && has_realised_forces(in)) {
      fx_applied_ = in.fx_realised;
      heading_.set_applied(in.mz_realised);
      lateral_.set_applied(in.fy_realised * std::cos(dpsi_path));
      realised_ = true;
    } else {
      realised_ = false;
    }

    // Surge: first-order ADRC on speed.
    double fx = 0.0;
    double z1_u = 0.0;
    if (prefilter_) {
      // As in SecondOrderChannel::update: the ESO on the filtered plant, u_f' = w_f + x2_f, and
      // u = F^-1 u_f = u_f + 2 u_f' / wf + u_f'' / wf^2 with u_f'' ~ w_f'.
      surge_yf_.update(in.u);
      surge_wf_.update(surge_b0_ * fx_applied_ + ff.surge.f0);
      surge_eso_.update(surge_yf_.value(), 0.0, surge_wf_.value());
      z1_u = surge_eso_.z1();
      if (lag_comp_) {
        const double w = surge_yf_.wf();
        z1_u += 2.0 * (surge_wf_.value() + surge_eso_.z2()) / w + surge_wf_.rate() / (w * w);
      }
    } else {
      surge_eso_.update(in.u, fx_applied_, ff.surge.f0);
      z1_u = surge_eso_.z1();
    }
    surge_td_.update(in.u_ref);
    surge_z2_ff_ = surge_filter_.update(surge_eso_.z2());
    if (surge_gains_.enabled) {
      const double u0 = surge_td_.v2() + surge_gains_.kp * (surge_td_.v1() - z1_u);
      fx = clamp((u0 - ff.surge.f0 - ff.surge.k_ff * surge_z2_ff_) / surge_b0_, limits_.fx_min,
                 limits_.fx_max);
    }
    if (!realised_) fx_applied_ = fx;

    // Heading: second-order ADRC on the unwrapped heading.
    const double psi_c = psi_unwrap_.update(in.psi);
    double mz =
        heading_.update(in.psi_ref, psi_c, true, -limits_.mz_max, limits_.mz_max, ff.heading);
    if (!heading_gains_.enabled) mz = 0.0;
    if (!realised_) heading_.set_applied(mz);

    // Lateral: second-order ADRC on the cross-track error, force along the path normal.
    double f_path =
        lateral_.update(in.lateral_ref, in.xte, false, limits_.fy_min, limits_.fy_max, ff.lateral);
    if (!lateral_gains_.enabled) f_path = 0.0;
    const double fy = project_lateral_force(f_path, in.psi, in.path_heading).fy;
    if (!realised_) lateral_.set_applied(fy * std::cos(dpsi_path));

    set_force_output(out, fx, fy, mz);
    add_diagnostic(out, "surge.v1", surge_td_.v1());
    add_diagnostic(out, "surge.z1", surge_eso_.z1());
    add_diagnostic(out, "surge.z2", surge_eso_.z2());
    add_diagnostic(out, "heading.v1", wrap_angle(heading_.td().v1()));
    add_diagnostic(out, "heading.z1", wrap_angle(heading_.eso().z1()));
    add_diagnostic(out, "heading.z2", heading_.eso().z2());
    add_diagnostic(out, "heading.z3", heading_.eso().z3());
    add_diagnostic(out, "lateral.v1", lateral_.td().v1());
    add_diagnostic(out, "lateral.z1", lateral_.eso().z1());
    add_diagnostic(out, "lateral.z2", lateral_.eso().z2());
    add_diagnostic(out, "lateral.z3", lateral_.eso().z3());
    add_diagnostic(out, "lateral.f_path", f_path);
  }

  [[nodiscard]] double surge_b0() const { return surge_b0_; }
  [[nodiscard]] const SecondOrderChannel& heading() const { return heading_; }
  [[nodiscard]] const SecondOrderChannel& lateral() const { return lateral_; }
  [[nodiscard]] const ExtendedStateObserver2& surge_eso() const { return surge_eso_; }

 private:
  // Resolves the derived defaults with the period and vessel constants of the first tick and
  // starts every filter at the measured state.
  void start(const usvsim_controller_input& in) {
    check_mass_properties(in.vessel);
    limits_ = force_limits(in.vessel);
    h_ = in.period;
    const double m = in.vessel.mass;
    const double izz = in.vessel.inertia_zz;
    const AddedMass am = added_mass(in.vessel);
    const double m11 = am.known ? m + am.surge : 1.1 * m;
    const double m22 = am.known ? m + am.sway : 1.8 * m;
    const double m66 = am.known ? izz + am.yaw : 1.5 * izz;
    const double b0s = std::isnan(model_b0_.surge) ? 1.0 / m11 : model_b0_.surge;
    const double b0h = std::isnan(model_b0_.heading) ? 1.0 / m66 : model_b0_.heading;
    const double b0l = std::isnan(model_b0_.lateral) ? 1.0 / m22 : model_b0_.lateral;

    surge_b0_ = (std::isnan(surge_gains_.b0) ? b0s : surge_gains_.b0) * surge_gains_.b0_scale;
    auto sp = Eso2Params::from_bandwidth(surge_gains_.wo, surge_b0_, surge_gains_.delta, h_);
    if (!std::isnan(surge_gains_.beta1)) sp.beta1 = surge_gains_.beta1;
    if (!std::isnan(surge_gains_.beta2)) sp.beta2 = surge_gains_.beta2;
    check_discrete("surge", sp.beta1, 2.0, h_);
    surge_eso_ = ExtendedStateObserver2(sp);
    surge_td_ = TrackingDifferentiator(surge_gains_.r0,
                                       std::isnan(surge_gains_.h0) ? h_ : surge_gains_.h0, h_);
    heading_.configure(heading_gains_, h_, b0h, "heading");
    lateral_.configure(lateral_gains_, h_, b0l, "lateral");
    heading_.set_prefilter(prefilter_, lag_comp_);
    lateral_.set_prefilter(prefilter_, lag_comp_);
    surge_yf_ = MeasurementPrefilter(surge_gains_.wf, h_);
    surge_wf_ = MeasurementPrefilter(surge_gains_.wf, h_);
    surge_filter_.configure(ff_tau_[0], h_);
    heading_.set_disturbance_filter(ff_tau_[1], h_);
    lateral_.set_disturbance_filter(ff_tau_[2], h_);

    // Initial state: every TD at the measurement (a smooth start from where the vessel is),
    // every ESO at the measured output and its measured rate.
    surge_td_.reset(in.u, 0.0);
    surge_eso_.reset(in.u, 0.0);
    surge_yf_.reset(in.u, 0.0);
    surge_wf_.reset(0.0, 0.0);
    surge_filter_.reset(0.0);
    surge_z2_ff_ = 0.0;
    fx_applied_ = 0.0;
    psi_unwrap_.reset();  // restarts at the wrapped heading on the first update
    heading_.start(in.psi, in.r);
    const double dpsi = in.psi - in.path_heading;
    lateral_.start(in.xte, in.u * std::sin(dpsi) + in.v * std::cos(dpsi));
    started_ = true;
  }

  // read() sets these three from the key table (realised_forces, prefilter, prefilter_lag_comp).
  bool use_realised_ = true;
  bool prefilter_ = false;  // measurement prefilter on every ESO
  bool lag_comp_ = true;    // with the prefilter: its lag compensated on the state estimates
  bool realised_ = false;   // this tick's ESOs were fed the realised forces
  SurgeGains surge_gains_;
  SecondOrderGains heading_gains_;
  SecondOrderGains lateral_gains_;
  ChannelB0 model_b0_;
  double ff_tau_[3] = {0.0, 0.0, 0.0};

  bool started_ = false;
  double h_ = 0.0;
  ForceLimits limits_;
  double surge_b0_ = 1.0;
  TrackingDifferentiator surge_td_;
  ExtendedStateObserver2 surge_eso_;
  DisturbanceFilter surge_filter_;
  MeasurementPrefilter surge_yf_, surge_wf_;
  double surge_z2_ff_ = 0.0;
  double fx_applied_ = 0.0;
  AngleUnwrapper psi_unwrap_;
  SecondOrderChannel heading_;
  SecondOrderChannel lateral_;
};

}  // namespace usvsim::blocks
