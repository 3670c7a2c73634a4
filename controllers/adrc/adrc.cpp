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
// Configuration (the scenario's controller.config map; every key optional). The keys with a
// constant default, their defaults, units and meaning are the key table kAdrcKeys
// (controllers/blocks/include/usvsim/blocks/adrc_keys.hpp), which the plugin exports (ABI 1.4)
// and reads its defaults from; `usvsim plugins --config adrc` prints it:
//
//  realised_forces, prefilter, prefilter_lag_comp                             (flags)
//  surge.   enabled, kp, wo, r0, delta, b0_scale, wf
//  heading. enabled, wo, r1, h1, c, r0, delta, b0_scale, wf
//  lateral. enabled, wo, r1, h1, c, r0, delta, b0_scale, wf
//
// Keys whose default is derived at run time (not in the table):
//
//  key             default                 unit         meaning
//  --------------  ----------------------  -----------  -----------------------------------
//  surge.h0        controller period       s            TD filter factor
//  surge.beta1     2 wo                    1/s          ESO gain (overrides wo)
//  surge.beta2     wo^2 delta^(1-0.5)      (m/s)^.5/s^2 ESO gain (overrides wo)
//  surge.b0        1 / (m + A11)           1/kg         control gain (rigid + added mass)
//  heading.h0      controller period       s            TD filter factor
//  heading.beta1   3 wo                    1/s          ESO gains (override wo)
//  heading.beta2   3 wo^2 delta^0.5        rad^.5/s^2
//  heading.beta3   wo^3 delta^0.75         rad^.75/s^3
//  heading.b0      1 / (I_zz + A66)        1/(kg m^2)   control gain (rigid + added inertia)
//  lateral.h0      controller period       s            TD filter factor
//  lateral.beta1   3 wo                    1/s          ESO gains (override wo)
//  lateral.beta2   3 wo^2 delta^0.5        m^.5/s^2
//  lateral.beta3   wo^3 delta^0.75         m^.75/s^3
//  lateral.b0      1 / (m + A22)           1/kg         control gain (rigid + added mass)
//
// The measurement prefilter (prefilter: true; off by default, and with it off every output is
// bit for bit what it was before the option existed) is the structural answer to the ESO's
// noise amplification (docs/TUNING.md): per channel the critically damped low-pass
// F = wf^2 / (s + wf)^2 (blocks::MeasurementPrefilter, Tustin) on the measured y and, the
// same filter, on the ESO's known input b0 u + f0, so that the ESO observes the filtered
// plant without model mismatch and its disturbance estimate (z3; surge z2) is F x, with the
// sensor noise cut by F above wf. With prefilter_lag_comp the control law does not use the
// lagging filtered states: it undoes F on them with the ESO's own model, y = y_f + 2 y_f'/wf
// + y_f''/wf^2 (y_f'' = w_f + z3, y_f''' ~ w_f'), so the filter's lag stays on the
// disturbance estimate only. Without it, the control law sees z1, z2 of the filtered plant,
// with F's phase lag -2 atan(w/wf) at the loop's crossover w.
//
// m, I_zz (about the CG) and the added masses A11, A22, A66 (ABI 1.1) are the vessel
// constants the host passes (V2500: 180 kg, 76.05 kg m^2; strip theory 24.4 kg, 110.6 kg,
// 49.9 kg m^2, so the default b0 are 4.89e-3, 7.92e-3 and 3.44e-3). A 1.0 host passes no
// added masses; the b0 then assume 10 % (surge), 80 % (sway, slender body rho pi T^2 L) and
// 50 % (yaw) of the rigid-body values.
//
// Diagnostics: surge.v1, surge.z1, surge.z2, heading.v1, heading.z1, heading.z2,
// heading.z3, lateral.v1, lateral.z1, lateral.z2, lateral.z3, lateral.f_path (the loop's
// force along the path normal before projection). Angles are wrapped to (-pi, pi].
#include <cstdint>
#include <string_view>

#include "usvsim/blocks/blocks.hpp"
#include "usvsim/controller_abi.h"

namespace {

// The loops live in usvsim/blocks/adrc_loops.hpp (shared with adrc_model); plain ADRC gives
// them no known dynamics and cancels the whole disturbance estimate (Feedforward{}).
class AdrcController {
 public:
  explicit AdrcController(std::string_view config_yaml) {
    usvsim::blocks::Config cfg = usvsim::blocks::Config::parse(config_yaml);
    loops_.read(cfg, config_keys());
    cfg.finish();
  }
  // ABI 1.4: the keys with a constant default (adrc_keys.hpp).
  static constexpr usvsim::blocks::KeyTable config_keys() {
    return usvsim::blocks::KeyTable(usvsim::blocks::kAdrcKeys);
  }
  void reset(uint64_t /*seed: the controller is deterministic*/) { loops_.reset(); }
  void step(const usvsim_controller_input& in, usvsim_controller_output& out) {
    loops_.step(in, out);
  }

 private:
  usvsim::blocks::AdrcLoops loops_;
};

}  // namespace

USVSIM_DEFINE_CONTROLLER(AdrcController, "adrc",
                         "ADRC (Han 2009): TD + nonlinear ESO + NLSEF per channel (surge speed, "
                         "heading, lateral offset)")
