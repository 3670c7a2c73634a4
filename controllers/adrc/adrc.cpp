// usvsim controller plugin "adrc": the study's trajectory-tracking controller (paper.tex,
// "Controller Design"): three ADRC loops in parallel after Han (2009), "From PID to
// Active Disturbance Rejection Control".
//
//  surge   (Fx): FIRST order on the surge speed u. The plant u' = b0 Fx + x2 has relative
//          degree one in speed, so the loop is the reduced ADRC: a TD smooths u_ref (v1, v2),
//          a second-order nonlinear ESO gives z1 ~ u and z2 ~ the total disturbance
//          (resistance, current, waves, model error), and
//              Fx = (v2 + kp (v1 - z1) - z2) / b0.
//          (The paper's scheme is second order throughout; closing a second-order loop on
//          along-track position would make the vessel chase a moving point on the path,
//          which the study does not do: its surge setpoint is a speed.)
//  heading (Mz): second order on psi. TD on psi_ref (taken on the branch nearest the TD's
//          own state, so it always turns the short way), third-order ESO on the unwrapped
//          measured psi, NLSEF u0 = -fhan(e1, c e2, r1, h1) with e1 = wrap(v1 - z1),
//          Mz = (u0 - z3) / b0.
//  lateral (Fy): second order on the cross-track error (setpoint lateral_ref, 0 for path
//          following); the loop's force acts along the path normal and is projected into
//          the body with the vessel heading and the path heading, Fy = F_lat cos(psi -
//          psi_path) (blocks::project_lateral_force). The ESO is fed the part of Fy that
//          acts along the path normal, Fy cos(psi - psi_path).
//
// Each loop's output is clamped to the force the thrusters can give in that channel alone
// (blocks::force_limits). The ESO must see the control that was actually applied (Han
// 2009): with a host of ABI 1.1 it is fed the realised generalised force (the thrusters'
// actual thrusts after mixer, saturation and lag, recomposed by the host: fx_realised,
// mz_realised, and fy_realised cos(psi - psi_path) for the lateral loop); with an older host,
// or realised_forces: false, the loop's own clamped command of the previous tick. The ESO
// update uses the newest measurement and that control, then the control law uses the fresh
// estimates.
//
// Configuration (the scenario's controller.config map; every key optional):
//
//  key             default                 unit         meaning
//  --------------  ----------------------  -----------  -----------------------------------
//  realised_forces true                    -            ESOs use the host's realised forces
//  surge.enabled   true                    -            false: Fx = 0
//  surge.r0        0.3                     m/s^3        TD: rate limit of du_ref/dt changes
//  surge.h0        controller period       s            TD filter factor
//  surge.wo        4.0                     rad/s        ESO bandwidth (both poles at -wo)
//  surge.beta1     2 wo                    1/s          ESO gain (overrides wo)
//  surge.beta2     wo^2 delta^(1-0.5)      (m/s)^.5/s^2 ESO gain (overrides wo)
//  surge.delta     0.05                    m/s          fal linear zone
//  surge.b0        1 / (m + A11)           1/kg         control gain (rigid + added mass)
//  surge.b0_scale  1.0                     -            multiplies b0 (the tuning searches it)
//  surge.kp        1.0                     1/s          speed-loop bandwidth
//  heading.enabled true                    -            false: Mz = 0
//  heading.r0      0.2                     rad/s^2      TD: acceleration limit of the profile
//  heading.h0      controller period       s            TD filter factor
//  heading.wo      3.0                     rad/s        ESO bandwidth (three poles at -wo)
//  heading.beta1   3 wo                    1/s          ESO gains (override wo)
//  heading.beta2   3 wo^2 delta^0.5        rad^.5/s^2
//  heading.beta3   wo^3 delta^0.75         rad^.75/s^3
//  heading.delta   0.05                    rad          fal linear zone
//  heading.b0      1 / (I_zz + A66)        1/(kg m^2)   control gain (rigid + added inertia)
//  heading.b0_scale 1.0                    -            multiplies b0
//  heading.c       1.0                     -            NLSEF damping factor
//  heading.r1      0.3                     rad/s^2      NLSEF acceleration bound
//  heading.h1      1.5                     s            NLSEF precision factor (~1/bandwidth)
//  lateral.enabled true                    -            false: Fy = 0
//  lateral.r0      0.05                    m/s^2        TD acceleration limit
//  lateral.h0      controller period       s            TD filter factor
//  lateral.wo      2.0                     rad/s        ESO bandwidth
//  lateral.beta1   3 wo                    1/s          ESO gains (override wo)
//  lateral.beta2   3 wo^2 delta^0.5        m^.5/s^2
//  lateral.beta3   wo^3 delta^0.75         m^.75/s^3
//  lateral.delta   0.05                    m            fal linear zone
//  lateral.b0      1 / (m + A22)           1/kg         control gain (rigid + added mass)
//  lateral.b0_scale 1.0                    -            multiplies b0
//  lateral.c       1.0                     -            NLSEF damping factor
//  lateral.r1      0.05                    m/s^2        NLSEF acceleration bound
//  lateral.h1      2.5                     s            NLSEF precision factor
//
// m, I_zz (about the CG) and the added masses A11, A22, A66 (ABI 1.1) are the vessel
// constants the host passes (V2500: 180 kg, 76.05 kg m^2; strip theory 24.4 kg, 110.6 kg,
// 49.9 kg m^2, so the default b0 are 4.89e-3, 7.92e-3 and 3.44e-3). A 1.0 host passes no
// added masses; the b0 then assume 10 % (surge), 80 % (sway, slender body rho pi T^2 L) and
// 50 % (yaw) of the rigid-body values. The default gains were chosen from the
// vessel's size and thruster limits (bandwidths well inside the 0.5 s stern / 0.25 s bow
// thruster lags and the force limits), not tuned on the full simulator.
//
// Diagnostics: surge.v1, surge.z1, surge.z2, heading.v1, heading.z1, heading.z2,
// heading.z3, lateral.v1, lateral.z1, lateral.z2, lateral.z3, lateral.f_path (the loop's
// force along the path normal before projection). Angles are wrapped to (-pi, pi].
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "usvsim/blocks/blocks.hpp"
#include "usvsim/controller_abi.h"

namespace {

using usvsim::blocks::Bounds;
using usvsim::blocks::Config;
using usvsim::blocks::ConfigError;

constexpr double kAuto = std::numeric_limits<double>::quiet_NaN();

double opt(Config& cfg, const std::string& key, const Bounds& b) {
  const auto v = cfg.optional(key, b);
  return v ? *v : kAuto;
}

// Gains of one second-order (TD + ESO + NLSEF) channel; NaN = derive at the first step.
struct SecondOrderGains {
  bool enabled = true;
  double r0 = 0.0, h0 = kAuto;
  double wo = 0.0, beta1 = kAuto, beta2 = kAuto, beta3 = kAuto, delta = 0.0, b0 = kAuto;
  double b0_scale = 1.0;
  double c = 0.0, r1 = 0.0, h1 = 0.0;

  void read(Config& cfg, const std::string& ch, const SecondOrderGains& def) {
    *this = def;
    enabled = cfg.flag(ch + ".enabled", def.enabled);
    r0 = cfg.number(ch + ".r0", def.r0, Bounds::positive());
    h0 = opt(cfg, ch + ".h0", Bounds::positive());
    wo = cfg.number(ch + ".wo", def.wo, Bounds::positive());
    beta1 = opt(cfg, ch + ".beta1", Bounds::positive());
    beta2 = opt(cfg, ch + ".beta2", Bounds::positive());
    beta3 = opt(cfg, ch + ".beta3", Bounds::positive());
    delta = cfg.number(ch + ".delta", def.delta, Bounds::positive());
    b0 = opt(cfg, ch + ".b0", Bounds::positive());
    b0_scale = cfg.number(ch + ".b0_scale", def.b0_scale, Bounds::positive());
    c = cfg.number(ch + ".c", def.c, Bounds::positive());
    r1 = cfg.number(ch + ".r1", def.r1, Bounds::positive());
    h1 = cfg.number(ch + ".h1", def.h1, Bounds::positive());
  }
};

struct SurgeGains {
  bool enabled = true;
  double r0 = 0.3, h0 = kAuto;
  double wo = 4.0, beta1 = kAuto, beta2 = kAuto, delta = 0.05, b0 = kAuto;
  double b0_scale = 1.0;
  double kp = 1.0;

  void read(Config& cfg) {
    enabled = cfg.flag("surge.enabled", enabled);
    r0 = cfg.number("surge.r0", r0, Bounds::positive());
    h0 = opt(cfg, "surge.h0", Bounds::positive());
    wo = cfg.number("surge.wo", wo, Bounds::positive());
    beta1 = opt(cfg, "surge.beta1", Bounds::positive());
    beta2 = opt(cfg, "surge.beta2", Bounds::positive());
    delta = cfg.number("surge.delta", delta, Bounds::positive());
    b0 = opt(cfg, "surge.b0", Bounds::positive());
    b0_scale = cfg.number("surge.b0_scale", b0_scale, Bounds::positive());
    kp = cfg.number("surge.kp", kp, Bounds::positive());
  }
};

SecondOrderGains heading_defaults() {
  SecondOrderGains g;
  g.r0 = 0.2;
  g.wo = 3.0;
  g.delta = 0.05;
  g.c = 1.0;
  g.r1 = 0.3;
  g.h1 = 1.5;
  return g;
}

SecondOrderGains lateral_defaults() {
  SecondOrderGains g;
  g.r0 = 0.05;
  g.wo = 2.0;
  g.delta = 0.05;
  g.c = 1.0;
  g.r1 = 0.05;
  g.h1 = 2.5;
  return g;
}

// Explicit Euler keeps the ESO's linear zone stable and non-oscillatory for wo h < 1
// (poles of I + h A at 1 - wo h); refuse gains beyond that.
void check_discrete(const char* channel, double beta1, double order, double h) {
  if (beta1 * h >= order) {
    throw ConfigError(std::string(channel) + ": ESO beta1 * period = " + std::to_string(beta1 * h) +
                      " >= " + std::to_string(static_cast<int>(order)) +
                      " (wo * period >= 1): the discrete observer would ring or diverge; lower "
                      "wo/beta1 or the controller period");
  }
}

// TD + third-order ESO + NLSEF.
class SecondOrderChannel {
 public:
  void configure(const SecondOrderGains& g, double h, double b0_default, const char* name) {
    const double b0 = (std::isnan(g.b0) ? b0_default : g.b0) * g.b0_scale;
    auto p = usvsim::blocks::EsoParams::from_bandwidth(g.wo, b0, g.delta, h);
    if (!std::isnan(g.beta1)) p.beta1 = g.beta1;
    if (!std::isnan(g.beta2)) p.beta2 = g.beta2;
    if (!std::isnan(g.beta3)) p.beta3 = g.beta3;
    check_discrete(name, p.beta1, 3.0, h);
    eso_ = usvsim::blocks::ExtendedStateObserver(p);
    td_ = usvsim::blocks::TrackingDifferentiator(g.r0, std::isnan(g.h0) ? h : g.h0, h);
    nlsef_ = usvsim::blocks::Nlsef(g.c, g.r1, g.h1);
    b0_ = b0;
  }
  void start(double y, double ydot) {
    td_.reset(y, 0.0);
    eso_.reset(y, ydot, 0.0);
    u_applied_ = 0.0;
  }
  // One tick: ESO with the newest measurement y and the last applied control, TD towards
  // ref, control law. With wrap, the position error is wrapped to (-pi, pi] and the TD
  // takes the reference on the branch nearest its state. Returns the clamped control.
  double update(double ref, double y, bool wrap, double lo, double hi) {
    eso_.update(y, u_applied_);
    const double v = wrap ? td_.v1() + usvsim::blocks::wrap_angle(ref - td_.v1()) : ref;
    td_.update(v);
    double e1 = td_.v1() - eso_.z1();
    if (wrap) e1 = usvsim::blocks::wrap_angle(e1);
    const double e2 = td_.v2() - eso_.z2();
    const double u0 = nlsef_(e1, e2);
    return usvsim::blocks::clamp((u0 - eso_.z3()) / b0_, lo, hi);
  }
  // The control (in the ESO's model units) that acts until the next tick.
  void set_applied(double u) { u_applied_ = u; }
  [[nodiscard]] const usvsim::blocks::ExtendedStateObserver& eso() const { return eso_; }
  [[nodiscard]] const usvsim::blocks::TrackingDifferentiator& td() const { return td_; }

 private:
  usvsim::blocks::TrackingDifferentiator td_;
  usvsim::blocks::ExtendedStateObserver eso_;
  usvsim::blocks::Nlsef nlsef_;
  double b0_ = 1.0;
  double u_applied_ = 0.0;
};

class AdrcController {
 public:
  explicit AdrcController(std::string_view config_yaml) {
    Config cfg = Config::parse(config_yaml);
    use_realised_ = cfg.flag("realised_forces", use_realised_);
    surge_gains_.read(cfg);
    heading_gains_.read(cfg, "heading", heading_defaults());
    lateral_gains_.read(cfg, "lateral", lateral_defaults());
    cfg.finish();
  }

  void reset(uint64_t /*seed: the controller is deterministic*/) { started_ = false; }

  void step(const usvsim_controller_input& in, usvsim_controller_output& out) {
    if (!started_) start(in);
    if (std::abs(in.period - h_) > 1e-9 * h_) {
      throw usvsim::blocks::InputError("controller period changed from " + std::to_string(h_) +
                                       " s to " + std::to_string(in.period) + " s without reset");
    }
    const double dpsi_path = in.psi - in.path_heading;
    // The control that acted until now: the realised forces when the host gives them.
    if (use_realised_ && usvsim::blocks::has_realised_forces(in)) {
      fx_applied_ = in.fx_realised;
      heading_.set_applied(in.mz_realised);
      lateral_.set_applied(in.fy_realised * std::cos(dpsi_path));
      realised_ = true;
    } else {
      realised_ = false;
    }

    // Surge: first-order ADRC on speed.
    double fx = 0.0;
    surge_eso_.update(in.u, fx_applied_);
    surge_td_.update(in.u_ref);
    if (surge_gains_.enabled) {
      const double u0 = surge_td_.v2() + surge_gains_.kp * (surge_td_.v1() - surge_eso_.z1());
      fx =
          usvsim::blocks::clamp((u0 - surge_eso_.z2()) / surge_b0_, limits_.fx_min, limits_.fx_max);
    }
    if (!realised_) fx_applied_ = fx;

    // Heading: second-order ADRC on the unwrapped heading.
    const double psi_c = psi_unwrap_.update(in.psi);
    double mz = heading_.update(in.psi_ref, psi_c, true, -limits_.mz_max, limits_.mz_max);
    if (!heading_gains_.enabled) mz = 0.0;
    if (!realised_) heading_.set_applied(mz);

    // Lateral: second-order ADRC on the cross-track error, force along the path normal.
    double f_path = lateral_.update(in.lateral_ref, in.xte, false, limits_.fy_min, limits_.fy_max);
    if (!lateral_gains_.enabled) f_path = 0.0;
    const double fy = usvsim::blocks::project_lateral_force(f_path, in.psi, in.path_heading).fy;
    if (!realised_) lateral_.set_applied(fy * std::cos(dpsi_path));

    out.flags = USVSIM_OUT_FORCES;
    out.fx = fx;
    out.fy = fy;
    out.mz = mz;
    out.n_thrusters = 0;
    out.n_diagnostics = 0;
    using usvsim::blocks::add_diagnostic;
    using usvsim::blocks::wrap_angle;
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

 private:
  // Resolves the derived defaults with the period and vessel constants of the first tick and
  // starts every filter at the measured state.
  void start(const usvsim_controller_input& in) {
    usvsim::blocks::check_mass_properties(in.vessel);
    limits_ = usvsim::blocks::force_limits(in.vessel);
    h_ = in.period;
    const double m = in.vessel.mass;
    const double izz = in.vessel.inertia_zz;
    const usvsim::blocks::AddedMass am = usvsim::blocks::added_mass(in.vessel);
    const double m11 = am.known ? m + am.surge : 1.1 * m;
    const double m22 = am.known ? m + am.sway : 1.8 * m;
    const double m66 = am.known ? izz + am.yaw : 1.5 * izz;

    surge_b0_ = (std::isnan(surge_gains_.b0) ? 1.0 / m11 : surge_gains_.b0) * surge_gains_.b0_scale;
    auto sp = usvsim::blocks::Eso2Params::from_bandwidth(surge_gains_.wo, surge_b0_,
                                                         surge_gains_.delta, h_);
    if (!std::isnan(surge_gains_.beta1)) sp.beta1 = surge_gains_.beta1;
    if (!std::isnan(surge_gains_.beta2)) sp.beta2 = surge_gains_.beta2;
    check_discrete("surge", sp.beta1, 2.0, h_);
    surge_eso_ = usvsim::blocks::ExtendedStateObserver2(sp);
    surge_td_ = usvsim::blocks::TrackingDifferentiator(
        surge_gains_.r0, std::isnan(surge_gains_.h0) ? h_ : surge_gains_.h0, h_);
    heading_.configure(heading_gains_, h_, 1.0 / m66, "heading");
    lateral_.configure(lateral_gains_, h_, 1.0 / m22, "lateral");

    // Initial state: every TD at the measurement (a smooth start from where the vessel is),
    // every ESO at the measured output and its measured rate.
    surge_td_.reset(in.u, 0.0);
    surge_eso_.reset(in.u, 0.0);
    fx_applied_ = 0.0;
    psi_unwrap_.reset();  // restarts at the wrapped heading on the first update
    heading_.start(in.psi, in.r);
    const double dpsi = in.psi - in.path_heading;
    lateral_.start(in.xte, in.u * std::sin(dpsi) + in.v * std::cos(dpsi));
    started_ = true;
  }

  bool use_realised_ = true;
  bool realised_ = false;  // this tick's ESOs were fed the realised forces
  SurgeGains surge_gains_;
  SecondOrderGains heading_gains_;
  SecondOrderGains lateral_gains_;

  bool started_ = false;
  double h_ = 0.0;
  usvsim::blocks::ForceLimits limits_;
  double surge_b0_ = 1.0;
  usvsim::blocks::TrackingDifferentiator surge_td_;
  usvsim::blocks::ExtendedStateObserver2 surge_eso_;
  double fx_applied_ = 0.0;
  usvsim::blocks::AngleUnwrapper psi_unwrap_;
  SecondOrderChannel heading_;
  SecondOrderChannel lateral_;
};

}  // namespace

USVSIM_DEFINE_CONTROLLER(AdrcController, "adrc",
                         "ADRC (Han 2009): TD + nonlinear ESO + NLSEF per channel (surge speed, "
                         "heading, lateral offset)")
