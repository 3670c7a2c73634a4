#include "usvsim/verify.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "usvsim/hydro/maneuvering3dof.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/telemetry.hpp"

namespace usvsim {

namespace {

// The 3-DOF reference at the scenario's start, in its current.
void start_reference(const Model& model, hydro::ManeuveringModel3Dof& ref) {
  hydro::PlanarState s0;
  // The 3-DOF model's state is at the CG; the start pose is the reference point's.
  const double c0 = std::cos(model.start.psi), s0n = std::sin(model.start.psi);
  const Eigen::Vector3d r_cg = model.vessel.r_cg_B;
  s0.x = model.start.x + c0 * r_cg.x() - s0n * r_cg.y();
  s0.y = model.start.y + s0n * r_cg.x() + c0 * r_cg.y();
  s0.psi = model.start.psi;
  s0.u = model.start_speed;
  ref.reset(s0);
  hydro::CurrentModel current(model.current);
  const Eigen::Vector3d vc = current.velocity_N(0.0);
  ref.set_current_N(Eigen::Vector2d(vc.x(), vc.y()));
}

// DIR/verify.json: the result and the criteria it was judged by.
void write_verify_json(const VerifyResult& v, const std::filesystem::path& out_dir) {
  nlohmann::ordered_json j;
  j["scenario"] = v.scenario;
  j["vessel"] = v.vessel;
  j["position_rms_error_m"] = v.position_rms_error_m;
  j["max_position_error_m"] = v.max_position_error_m;
  j["heading_rms_error_deg"] = v.heading_rms_error_deg;
  j["yaw_rate_rms_error"] = v.yaw_rate_rms_error;
  j["distance_travelled_m"] = v.distance_travelled_m;
  j["tolerance"] = "position_rms_error_m <= 0.10 * distance_travelled_m";
  j["heading_tolerance"] = "heading_rms_error_deg <= 10";
  j["position_passed"] = v.position_passed;
  j["heading_passed"] = v.heading_passed;
  j["passed"] = v.passed;
  if (v.run_failed) j["failure_reason"] = v.failure_reason;
  write_file_checked(out_dir / "verify.json", j.dump(2) + '\n');  // throws naming the file
}

}  // namespace

VerifyResult verify(std::shared_ptr<const Model> model, const std::filesystem::path& out_dir) {
  if (!model->thrust_program) {
    throw ConfigError(
        {{model->file.string(), 0, 0, "verify needs an open-loop scenario with a thrust_program"}});
  }
  std::filesystem::create_directories(out_dir);
  RunOptions ro;
  ro.out_dir = out_dir;
  Simulation sim(model, ro);

  hydro::ManeuveringModel3Dof ref(model->vessel, model->fluid);
  start_reference(*model, ref);

  std::ofstream tracks(out_dir / "verify_tracks.csv");
  tracks << "t[s],x_6dof[m],y_6dof[m],psi_6dof[rad],r_6dof[rad/"
            "s],x_3dof[m],y_3dof[m],psi_3dof[rad],r_3dof[rad/s]\n";
  const double dt = model->timing.dt;
  std::vector<double> cmd(model->vessel.thrusters.size(), 0.0);
  double sum_e2 = 0.0, sum_h2 = 0.0, sum_r2 = 0.0, max_e = 0.0, dist = 0.0;
  long n = 0;
  double px = sim.snapshot().x, py = sim.snapshot().y;
  const long every = std::max(1L, std::lround(0.1 / dt));
  long k = 0;
  while (!sim.done()) {
    thrust_program_at(*model->thrust_program, ref.time(), cmd);
    ref.set_thruster_commands(cmd);
    sim.step();
    ref.step(dt);
    const Snapshot& a = sim.snapshot();
    const Eigen::Vector2d b = ref.reference_point_N();
    const double e = std::hypot(a.x - b.x(), a.y - b.y());
    const double eh = std::remainder(a.yaw - ref.state().psi, 2.0 * hydro::kPi);
    const double er = a.r - ref.state().r;
    sum_e2 += e * e;
    sum_h2 += eh * eh;
    sum_r2 += er * er;
    max_e = std::max(max_e, e);
    dist += std::hypot(a.x - px, a.y - py);
    px = a.x;
    py = a.y;
    ++n;
    if (++k % every == 0) {
      tracks << a.t << ',' << a.x << ',' << a.y << ',' << a.yaw << ',' << a.r << ',' << b.x() << ','
             << b.y() << ',' << ref.state().psi << ',' << ref.state().r << '\n';
    }
  }
  tracks.close();
  if (!tracks) {
    throw std::runtime_error("cannot write " + (out_dir / "verify_tracks.csv").string() + ": " +
                             std::strerror(errno));
  }
  const RunResult run = sim.finish();
  VerifyResult v;
  v.scenario = model->name;
  v.vessel = model->vessel.name;
  v.run_failed = run.failed;
  v.failure_reason = run.failure_reason;
  v.position_rms_error_m = n ? std::sqrt(sum_e2 / static_cast<double>(n)) : 0.0;
  v.max_position_error_m = max_e;
  v.heading_rms_error_deg = n ? std::sqrt(sum_h2 / static_cast<double>(n)) * hydro::kRadToDeg : 0.0;
  v.yaw_rate_rms_error = n ? std::sqrt(sum_r2 / static_cast<double>(n)) : 0.0;
  v.distance_travelled_m = dist;
  v.tolerance_fraction = 0.10;
  v.heading_tolerance_deg = 10.0;
  v.position_passed = dist > 0.0 && v.position_rms_error_m <= v.tolerance_fraction * dist;
  v.heading_passed = v.heading_rms_error_deg <= v.heading_tolerance_deg;
  v.passed = !run.failed && v.position_passed && v.heading_passed;
  write_verify_json(v, out_dir);
  return v;
}

}  // namespace usvsim
