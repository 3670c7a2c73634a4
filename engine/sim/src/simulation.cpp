#include "usvsim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <concepts>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "usvsim/controller.hpp"
#include "usvsim/guidance.hpp"
#include "usvsim/hydro/rng.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/physics_world.hpp"
#include "usvsim/plugin_host.hpp"
#include "usvsim/sensors.hpp"
#include "usvsim/sim_state.hpp"
#include "usvsim/telemetry.hpp"

namespace usvsim {

namespace {

// Reference-point pose and body velocities, flattened for telemetry.
struct BodyTelemetry {
  double x, y, z, roll, pitch, yaw, u, v, w, p, q, r;
};

BodyTelemetry body_of(const PhysicsWorld& world) {
  const ReferenceState s = world.reference();
  return {s.p_NR_N.x(), s.p_NR_N.y(), s.p_NR_N.z(), s.rpy.x(),    s.rpy.y(),    s.rpy.z(),
          s.v_NR_B.x(), s.v_NR_B.y(), s.v_NR_B.z(), s.w_NB_B.x(), s.w_NB_B.y(), s.w_NB_B.z()};
}

}  // namespace

struct Simulation::Impl {
  std::shared_ptr<const Model> model;
  RunOptions opt;
  hydro::CurrentModel current;
  SimValues live;  // the run's values (sim_state.hpp): state() and restore() copy them whole
  std::unique_ptr<PhysicsWorld> world;
  std::unique_ptr<GuidanceLaw> guidance;
  std::shared_ptr<Controller> controller;  // the plugin, or RunOptions::controller
  TelemetryWriter telemetry;
  usvsim_controller_input in{};
  std::vector<double> row;
  double duration = 0.0, dt = 0.01;
  int64_t ctrl_every = 5, tel_every = 5;
  bool closed_loop = false;  // a controller (plugin or RunOptions::controller) runs
  bool tel_control = true;   // control columns: asked for, and a closed-loop run
  std::chrono::steady_clock::time_point wall0;
  std::array<bool, USVSIM_MAX_THRUSTERS> sat_buf{};
  std::array<double, USVSIM_MAX_THRUSTERS> thrust_buf{};

  Impl(std::shared_ptr<const Model> m, const RunOptions& o)
      : model(std::move(m)),
        opt(o),
        current(model->current),
        live{.loop = {},
             .wind = hydro::WindModel(model->wind, hydro::stream_seed(model->seed, "gusts")),
             .sensors = SensorModel(model->sensors, hydro::stream_seed(model->seed, "sensors"),
                                    model->timing.controller_period),
             .metrics = MetricsAccumulator(model->vessel.thrusters.size()),
             .capsize = CapsizeMonitor(model->vessel.capsize),
             .allocator = std::nullopt,
             .truth_tracker = std::nullopt} {
    wall0 = std::chrono::steady_clock::now();
    dt = model->timing.dt;
    duration = opt.duration.value_or(model->timing.duration);
    ctrl_every = model->timing.controller_every;
    tel_every = model->timing.telemetry_every;
    const size_t n_thr = model->vessel.thrusters.size();
    live.loop.cmd.assign(n_thr, 0.0);
    live.loop.snap.thrust_cmd.assign(n_thr, 0.0);
    live.loop.snap.thrust.assign(n_thr, 0.0);
    closed_loop = model->controller.has_value() || opt.controller != nullptr;
    if (opt.controller && (!model->route || model->thrust_program)) {
      throw std::invalid_argument(
          "a controller given to the Simulation needs a scenario with a mission and no "
          "thrust_program");
    }
    tel_control = model->channels.control && closed_loop;

    EnvironmentModels env;
    env.waves = &model->waves;
    env.current = &current;
    env.wind = &live.wind;
    env.fluid = model->fluid;
    InitialPose pose;
    pose.x_N = model->start.x;
    pose.y_N = model->start.y;
    pose.psi = model->start.psi;
    pose.u = model->start_speed;
    world = std::make_unique<PhysicsWorld>(model->physics, env, dt, pose);

    if (model->route) {
      live.truth_tracker.emplace(model->route->path, model->guidance.tracker);
      live.loop.snap.has_path = true;
    }
    if (closed_loop) {
      guidance = make_guidance(model->route->path, model->mission_speed, model->guidance);
      if (opt.controller) {
        controller = opt.controller;
      } else {
        controller = ControllerPlugin::load(model->controller->library.string(),
                                            model->controller->config_yaml);
      }
      controller->reset(hydro::stream_seed(model->seed, "controller"));
      // One allocator: the chosen mixer and the compensator; with mixer: none it only
      // compensates a plugin's direct thruster commands.
      const bool mixes = model->mixing.has_value();
      if (n_thr == 3 && (mixes || model->delay.enabled)) {
        live.allocator.emplace(model->mixing.value_or(MixerKind::Paper), model->mixer,
                               model->exact_mixer, model->delay, model->timing.controller_period);
      }
      in.vessel = model->controller_constants.vessel;
      in.model = model->controller_constants.model;
      in.struct_size = sizeof(usvsim_controller_input);
      in.period = model->timing.controller_period;
    }
    if (!opt.out_dir.empty()) {
      std::filesystem::create_directories(opt.out_dir);
      write_path_files(*model, opt.out_dir);
    }
    update_snapshot(body_of(*world));  // a viewer sees the start pose before the first step
  }

  void fail(const std::string& why) {
    live.loop.failed = true;
    live.loop.done = true;
    live.loop.reason = why;
  }

  // Controller tick: sensors -> guidance -> plugin -> allocation -> thruster commands.
  void control(const BodyTelemetry& b, double t) {
    if (model->thrust_program) {
      thrust_program_at(*model->thrust_program, t, live.loop.cmd);
      return;
    }
    PlanarState truth{b.x, b.y, b.yaw, b.u, b.v, b.r};
    const PlanarState meas = live.sensors.measure(truth);
    GuidanceInput gi;
    gi.x_N = meas.x_N;
    gi.y_N = meas.y_N;
    gi.psi = meas.psi;
    const double c = std::cos(meas.psi), s = std::sin(meas.psi);
    gi.v_N = c * meas.u - s * meas.v;
    gi.v_E = s * meas.u + c * meas.v;
    gi.dt = live.loop.tick == 0 ? 0.0 : model->timing.controller_period;  // s since the last update
    const GuidanceOutput& g = guidance->update(gi);
    in.step_index = static_cast<uint32_t>(live.loop.tick / ctrl_every);
    in.t = t;
    in.x_N = meas.x_N;
    in.y_N = meas.y_N;
    in.psi = meas.psi;
    in.u = meas.u;
    in.v = meas.v;
    in.r = meas.r;
    in.psi_ref = g.psi_ref;
    in.u_ref = g.u_ref;
    in.lateral_ref = g.lateral_offset_ref;
    in.xte = g.track.xte;
    in.path_heading = g.track.path_heading;
    in.path_curvature = g.track.curvature;
    in.along_track = g.track.s;
    in.path_length = model->route->path.length();
    // ABI 1.1: what the thrusters deliver now (after mixer, compensator, saturation and lag).
    const auto& bank = world->thrusters();
    const size_t n_real = std::min<size_t>(live.loop.cmd.size(), USVSIM_MAX_THRUSTERS);
    for (size_t i = 0; i < n_real; ++i) in.thrust_realised[i] = bank.thrust(i);
    const auto w =
        recompose_exact(model->thruster_axes, std::span<const double>(in.thrust_realised, n_real));
    in.n_realised = static_cast<uint32_t>(n_real);
    in.fx_realised = w[0];
    in.fy_realised = w[1];
    in.mz_realised = w[2];
    in.input_flags = USVSIM_IN_REALISED | model->controller_constants.input_flags;
    controller->step(in, live.loop.out);  // throws PluginError on error or non-finite output
    if (live.loop.diag_names.empty() && live.loop.out.n_diagnostics > 0) {
      for (uint32_t i = 0; i < live.loop.out.n_diagnostics && i < USVSIM_MAX_DIAGNOSTICS; ++i) {
        live.loop.diag_names.emplace_back(live.loop.out.diag[i].name);
      }
    }
    live.loop.snap.psi_ref = g.psi_ref;
    live.loop.snap.u_ref = g.u_ref;
    if (live.loop.out.flags & USVSIM_OUT_THRUSTERS) {
      std::array<double, 3> th{};
      for (size_t i = 0; i < live.loop.cmd.size(); ++i) {
        live.loop.cmd[i] = i < live.loop.out.n_thrusters ? live.loop.out.thrust[i] : 0.0;
        if (i < 3) th[i] = live.loop.cmd[i];
      }
      if (live.allocator && live.loop.cmd.size() == 3) {
        const auto comp = live.allocator->compensate(th);
        for (size_t i = 0; i < 3; ++i) live.loop.cmd[i] = comp[i];
      }
      live.loop.fx = live.loop.fy = live.loop.mz = 0.0;
    } else {
      live.loop.fx = live.loop.out.fx;
      live.loop.fy = live.loop.out.fy;
      live.loop.mz = live.loop.out.mz;
      if (live.allocator && model->mixing) {
        const auto th = live.allocator->allocate(live.loop.fx, live.loop.fy, live.loop.mz);
        for (size_t i = 0; i < 3 && i < live.loop.cmd.size(); ++i) live.loop.cmd[i] = th[i];
      }
    }
  }

  // The telemetry channel table: every column once, its name beside its value, in the groups
  // of output.channels; the header (ColumnNames) and every row (RowValues) come from it. A name
  // that must be built is given as a function, called only for the header, so that a row
  // allocates nothing.
  template <class Sink>
  void channels(const BodyTelemetry& b, Sink& col) const {
    for (const auto& [name, v] : {std::pair<const char*, double>{"t[s]", world->time()},
                                  {"x[m]", b.x},
                                  {"y[m]", b.y},
                                  {"z[m]", b.z},
                                  {"roll[rad]", b.roll},
                                  {"pitch[rad]", b.pitch},
                                  {"yaw[rad]", b.yaw},
                                  {"u[m/s]", b.u},
                                  {"v[m/s]", b.v},
                                  {"w[m/s]", b.w},
                                  {"p[rad/s]", b.p},
                                  {"q[rad/s]", b.q},
                                  {"r[rad/s]", b.r}}) {
      col(name, v);
    }
    const size_t n = live.loop.cmd.size();
    const auto& vt = model->vessel.thrusters;
    if (model->channels.thrusters) {
      const auto& th = world->thrusters();
      for (size_t i = 0; i < n; ++i)
        col([&] { return "thrust_cmd_" + vt[i].name + "[N]"; }, live.loop.cmd[i]);
      for (size_t i = 0; i < n; ++i)
        col([&] { return "thrust_" + vt[i].name + "[N]"; }, th.thrust(i));
      for (size_t i = 0; i < n; ++i)
        col([&] { return "current_" + vt[i].name + "[A]"; }, th.current(i));
      col("motor_charge[Ah]", th.charge_used().motor_Ah);  // motors only (summary: motor_Ah)
      col("total_charge[Ah]", th.charge_used().total_Ah);  // + hotel load (summary: total_Ah)
    }
    if (tel_control) {
      col("xte[m]", live.loop.snap.xte);
      col("along_track[m]", live.loop.snap.along_track);
      col("psi_ref[rad]", live.loop.snap.psi_ref);
      col("u_ref[m/s]", live.loop.snap.u_ref);
      col("fx_cmd[N]", live.loop.fx);
      col("fy_cmd[N]", live.loop.fy);
      col("mz_cmd[N m]", live.loop.mz);
      for (size_t i = 0; i < live.loop.diag_names.size(); ++i) {
        col([&] { return live.loop.diag_names[i] + "[-]"; },
            i < live.loop.out.n_diagnostics ? live.loop.out.diag[i].value : 0.0);
      }
    }
    if (model->channels.environment) {
      col("wave_eta[m]",
          model->waves.empty() ? 0.0 : model->waves.elevation(b.x, b.y, world->time()));
      const Eigen::Vector3d c = current.velocity_N(0.0);
      const Eigen::Vector3d w = live.wind.velocity_N();
      col("current_N[m/s]", c.x() + 0.0);  // + 0.0: no "-0" in the CSV
      col("current_E[m/s]", c.y() + 0.0);
      col("wind_N[m/s]", w.x() + 0.0);
      col("wind_E[m/s]", w.y() + 0.0);
    }
    if (model->channels.forces) {  // each force term's wrench about the CG in B (force_terms.hpp)
      const auto terms = PhysicsWorld::force_term_names();
      for (size_t i = 0; i < terms.size(); ++i) {
        const hydro::Wrench& f = world->force_term(i);
        static constexpr const char* kAxes[] = {"_Fx_B[N]",   "_Fy_B[N]",   "_Fz_B[N]",
                                                "_Mx_B[N m]", "_My_B[N m]", "_Mz_B[N m]"};
        for (int a = 0; a < 6; ++a) {
          col([&] { return std::string(terms[i]) + kAxes[a]; },
              a < 3 ? f.F_B[a] + 0.0 : f.M_B[a - 3] + 0.0);
        }
      }
    }
  }

  struct ColumnNames {
    std::vector<std::string> names;
    void operator()(const char* name, double /*value*/) { names.emplace_back(name); }
    template <std::invocable Name>
    void operator()(Name&& name, double /*value*/) {
      names.push_back(name());
    }
  };
  struct RowValues {
    double* k;
    void operator()(const char* /*name*/, double v) { *k++ = v; }
    template <std::invocable Name>
    void operator()(Name&& /*name*/, double v) {
      *k++ = v;
    }
  };

  void open_telemetry(const BodyTelemetry& b) {
    ColumnNames header;
    channels(b, header);
    telemetry.open(opt.out_dir / "telemetry.csv", header.names);
    row.assign(header.names.size(), 0.0);
  }

  void write_row(const BodyTelemetry& b) {
    if (opt.out_dir.empty() || !opt.write_telemetry) return;
    if (!telemetry.is_open()) open_telemetry(b);
    RowValues values{row.data()};
    channels(b, values);
    telemetry.row(row.data());
  }

  void update_snapshot(const BodyTelemetry& b) {
    Snapshot& sn = live.loop.snap;
    sn.t = world->time();
    sn.x = b.x, sn.y = b.y, sn.z = b.z;
    sn.roll = b.roll, sn.pitch = b.pitch, sn.yaw = b.yaw;
    sn.u = b.u, sn.v = b.v, sn.w = b.w, sn.p = b.p, sn.q = b.q, sn.r = b.r;
    const auto& th = world->thrusters();
    for (size_t i = 0; i < live.loop.cmd.size(); ++i) {
      sn.thrust_cmd[i] = live.loop.cmd[i];
      sn.thrust[i] = th.thrust(i);
    }
    sn.motor_Ah = th.charge_used().motor_Ah;
    sn.total_Ah = th.charge_used().total_Ah;
  }

  void step() {
    if (live.loop.done) return;
    try {
      const double t = world->time();
      BodyTelemetry b = body_of(*world);
      if (live.loop.tick % ctrl_every == 0) {
        control(b, t);
        world->set_thruster_commands(live.loop.cmd);
      }
      if (live.loop.tick == 0) {
        update_snapshot(b);
        write_row(b);
      }
      world->step();
      if (live.loop.tick % ctrl_every == ctrl_every - 1)
        live.wind.step(dt * static_cast<double>(ctrl_every));
      ++live.loop.tick;
      b = body_of(*world);
      // Metrics on the true state.
      bool on_path = false;
      if (live.truth_tracker) {
        const TrackPoint& tp = live.truth_tracker->update(b.x, b.y);
        live.loop.snap.xte = tp.xte;
        live.loop.snap.along_track = tp.s;
        on_path = tp.s >= 0.0 && !tp.finished;
        if (tp.finished && !live.loop.completed && closed_loop) {
          live.loop.completed = true;
          live.loop.completion_time = world->time();
          if (model->timing.stop_at_path_end) live.loop.done = true;
        }
      }
      const auto& th = world->thrusters();
      const size_t n = std::min(live.loop.cmd.size(), sat_buf.size());
      for (size_t i = 0; i < n; ++i) {
        sat_buf[i] = th.saturated(i);
        thrust_buf[i] = th.thrust(i);
      }
      live.metrics.add(dt, live.loop.snap.xte, on_path,
                       std::span<const double>(thrust_buf.data(), n),
                       std::span<const bool>(sat_buf.data(), n));
      update_snapshot(b);
      if (auto why = live.capsize.update(world->time(), b.roll, b.pitch)) fail(*why);
      if (live.loop.tick % tel_every == 0 || live.loop.done) write_row(b);
      if (world->time() >= duration - 0.5 * dt) {
        live.loop.done = true;
        if (model->thrust_program) {
          live.loop.completed = true;
          live.loop.completion_time = world->time();
        }
      }
    } catch (const PluginError& e) {
      fail(e.what());
    } catch (const PhysicsError& e) {
      fail(e.what());
    } catch (const std::exception& e) {
      fail(std::string("error: ") + e.what());
    }
  }

  SimState save() const {
    SimState s{.model = model.get(),
               .values = live,
               .physics = world->save(),
               .guidance = guidance ? guidance->clone() : nullptr,
               .controller = controller ? controller->save_state() : nullptr,
               .controller_saved = true,
               .controller_name = controller ? controller->name() : std::string()};
    s.controller_saved = !controller || s.controller != nullptr;
    return s;
  }

  void restore(const SimState& s) {
    if (s.model != model.get()) {
      throw std::invalid_argument(
          "Simulation::restore: the state was saved from a run of another Model (build both "
          "Simulations from the same shared_ptr<const Model>)");
    }
    if (static_cast<bool>(controller) != !s.controller_name.empty() ||
        (controller && controller->name() != s.controller_name) ||
        live.allocator.has_value() != s.values.allocator.has_value() ||
        static_cast<bool>(guidance) != static_cast<bool>(s.guidance)) {
      throw std::invalid_argument(
          "Simulation::restore: the state was saved from a run with another controller (" +
          (s.controller_name.empty() ? std::string("none") : s.controller_name) + ")");
    }
    if (controller) {
      if (!s.controller_saved) {
        throw std::runtime_error("Simulation::restore: controller '" + s.controller_name +
                                 "' could not save its state (a plugin needs the ABI 1.3 "
                                 "copy_state, controller_abi.h), so this state cannot be "
                                 "restored");
      }
      controller->load_state(*s.controller);
    }
    world->restore(s.physics);
    live = s.values;
    if (guidance) guidance = s.guidance->clone();
  }

  RunResult finish() {
    RunResult r;
    r.scenario = model->name;
    r.controller = opt.controller ? opt.controller->name() : model->controller_name;
    r.seed = model->seed;
    r.sim_time_s = world ? world->time() : 0.0;
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    r.real_time_factor = r.wall_time_s > 0.0 ? r.sim_time_s / r.wall_time_s : 0.0;
    r.completed = live.loop.completed && !live.loop.failed;
    r.failed = live.loop.failed;
    r.failure_reason = live.loop.reason;
    if (!live.loop.completed) live.loop.completion_time = r.sim_time_s;
    r.metrics =
        live.metrics.result(live.loop.completion_time, world ? world->collisions() : 0, r.completed,
                            world ? world->thrusters().charge_used() : hydro::ChargeUsed{});
    telemetry.close();
    if (!opt.out_dir.empty()) write_summary_json(r, opt.out_dir / "summary.json");
    return r;
  }
};

Simulation::Simulation(std::shared_ptr<const Model> model, const RunOptions& options)
    : impl_(std::make_unique<Impl>(std::move(model), options)) {}
Simulation::~Simulation() = default;
void Simulation::step() { impl_->step(); }
void Simulation::advance_to(double t) {
  while (!impl_->live.loop.done && impl_->world->time() < t - 0.5 * impl_->dt) impl_->step();
}
bool Simulation::done() const { return impl_->live.loop.done; }
double Simulation::time() const { return impl_->world->time(); }
const Snapshot& Simulation::snapshot() const { return impl_->live.loop.snap; }
const Model& Simulation::model() const { return *impl_->model; }
const hydro::WaveField& Simulation::waves() const { return impl_->model->waves; }
const Path* Simulation::path() const {
  return impl_->model->route ? &impl_->model->route->path : nullptr;
}
RunResult Simulation::finish() { return impl_->finish(); }
SimState Simulation::state() const { return impl_->save(); }
void Simulation::restore(const SimState& s) { impl_->restore(s); }

RunResult run(std::shared_ptr<const Model> model, const RunOptions& options,
              volatile double* sim_time) {
  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(std::move(model), options);
  } catch (const std::exception& e) {
    RunResult r;
    r.failed = true;
    r.failure_reason = e.what();
    return r;
  }
  while (!sim->done()) {
    if (sim_time != nullptr) *sim_time = sim->time();
    sim->step();
  }
  if (sim_time != nullptr) *sim_time = sim->time();
  try {
    return sim->finish();
  } catch (const std::exception& e) {  // closing the telemetry or writing summary.json
    RunResult r;
    r.scenario = sim->model().name;
    r.controller = sim->model().controller_name;
    r.seed = sim->model().seed;
    r.sim_time_s = sim->time();
    r.failed = true;
    r.failure_reason = e.what();
    if (!options.out_dir.empty()) {
      try {
        write_summary_json(r, options.out_dir / "summary.json");
      } catch (const std::exception&) {
      }
    }
    return r;
  }
}

}  // namespace usvsim
