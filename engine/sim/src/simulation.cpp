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

bool wants(const OutputSpec& o, const char* channel) {
  return std::find(o.channels.begin(), o.channels.end(), "all") != o.channels.end() ||
         std::find(o.channels.begin(), o.channels.end(), channel) != o.channels.end();
}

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
  hydro::WindModel wind;
  std::unique_ptr<PhysicsWorld> world;
  std::unique_ptr<GuidanceLaw> guidance;
  std::unique_ptr<PathTracker> truth_tracker;  // XTE of the TRUE position, for the metrics
  std::shared_ptr<Controller> controller;      // the plugin, or RunOptions::controller
  std::unique_ptr<Allocator> allocator;
  SensorModel sensors;
  MetricsAccumulator metrics;
  TelemetryWriter telemetry;
  usvsim_controller_input in{};
  uint32_t in_flags_model = 0u;  // USVSIM_IN_MODEL when the asset has a 3-DOF model
  std::vector<double> row;
  double duration = 0.0, dt = 0.01;
  int64_t ctrl_every = 5, tel_every = 5;
  bool mixes_forces = false;  // allocation.mixer is paper or exact
  bool closed_loop = false;   // a controller (plugin or RunOptions::controller) runs
  bool tel_thrusters = true, tel_control = true, tel_env = true;
  bool tel_forces = false;  // only when output.channels names `forces` (not part of `all`)
  SimLoopState loop;        // the step loop's values (sim_state.hpp)
  std::chrono::steady_clock::time_point wall0;
  CapsizeMonitor capsize;

  Impl(std::shared_ptr<const Model> m, const RunOptions& o)
      : model(std::move(m)),
        opt(o),
        current(model->current),
        wind(model->wind, hydro::stream_seed(model->spec.seed, "gusts")),
        sensors(model->spec.sensors, hydro::stream_seed(model->spec.seed, "sensors"),
                model->spec.simulation.controller_period),
        metrics(model->vessel.thrusters.size()),
        capsize(model->vessel.capsize) {
    const ScenarioSpec& spec = model->spec;
    wall0 = std::chrono::steady_clock::now();
    dt = spec.simulation.dt;
    duration = opt.duration.value_or(spec.simulation.duration);
    ctrl_every = std::max<int64_t>(1, std::llround(spec.simulation.controller_period / dt));
    tel_every = std::max<int64_t>(1, std::llround(1.0 / (spec.output.telemetry_rate * dt)));
    const size_t n_thr = model->vessel.thrusters.size();
    loop.cmd.assign(n_thr, 0.0);
    loop.snap.thrust_cmd.assign(n_thr, 0.0);
    loop.snap.thrust.assign(n_thr, 0.0);
    tel_thrusters = wants(spec.output, "thrusters");
    closed_loop = spec.controller.has_value() || opt.controller != nullptr;
    if (opt.controller && (!model->route || spec.thrust_program)) {
      throw std::invalid_argument(
          "a controller given to the Simulation needs a scenario with a mission and no "
          "thrust_program");
    }
    tel_control = wants(spec.output, "control") && closed_loop;
    tel_env = wants(spec.output, "environment");
    tel_forces = std::find(spec.output.channels.begin(), spec.output.channels.end(), "forces") !=
                 spec.output.channels.end();

    EnvironmentModels env;
    env.waves = &model->waves;
    env.current = &current;
    env.wind = &wind;
    env.fluid = fluid_properties(spec.environment);
    QuayList quays;
    if (model->map) {
      for (const auto& q : model->map->quays) quays.push_back(q.vertices_N);
    }
    InitialPose pose;
    pose.x_N = model->start.x;
    pose.y_N = model->start.y;
    pose.psi = model->start.psi;
    pose.u = model->start_speed;
    world = std::make_unique<PhysicsWorld>(model->vessel, env, quays, dt, pose);

    if (model->route) {
      truth_tracker = std::make_unique<PathTracker>(model->route->path, model->guidance.tracker);
      loop.snap.has_path = true;
    }
    if (closed_loop) {
      guidance = make_guidance(model->route->path, model->mission_speed, model->guidance);
      if (opt.controller) {
        controller = opt.controller;
      } else {
        controller = ControllerPlugin::load(spec.controller->plugin, spec.controller->config_yaml);
      }
      controller->reset(hydro::stream_seed(spec.seed, "controller"));
      // One allocator: the chosen mixer and the compensator; with mixer: none it only
      // compensates a plugin's direct thruster commands.
      const bool mixes = spec.allocation.mixer != MixerChoice::None;
      if (n_thr == 3 && (mixes || model->delay.enabled)) {
        const MixerKind kind =
            spec.allocation.mixer == MixerChoice::Exact ? MixerKind::Exact : MixerKind::Paper;
        allocator = std::make_unique<Allocator>(kind, model->mixer, model->exact_mixer,
                                                model->delay, spec.simulation.controller_period);
      }
      mixes_forces = mixes;
      fill_constants();
    }
    if (!opt.out_dir.empty()) {
      std::filesystem::create_directories(opt.out_dir);
      write_path_files(*model, opt.out_dir);
    }
    update_snapshot(body_of(*world));  // a viewer sees the start pose before the first step
  }

  void fill_constants() {
    const auto& v = model->vessel;
    usvsim_vessel_constants& c = in.vessel;
    c.struct_size = sizeof(usvsim_vessel_constants);
    c.n_thrusters =
        static_cast<uint32_t>(std::min<size_t>(v.thrusters.size(), USVSIM_MAX_THRUSTERS));
    c.mass = v.mass;
    c.inertia_zz = v.inertia_cg_B(2, 2);  // about the CG, as controller_abi.h documents
    c.x_cg = v.r_cg_B.x();
    c.added_mass_surge = v.hydrostatics.added_mass[0];
    c.added_mass_sway = v.hydrostatics.added_mass[1];
    c.added_inertia_yaw = v.hydrostatics.added_mass[5];
    c.length = v.length_oa;
    c.x_bow_thruster = model->mixer.x_bt;
    c.y_stern_thruster = model->mixer.y_st;
    c.alpha_stern = model->mixer.alpha;
    for (uint32_t i = 0; i < c.n_thrusters; ++i) {
      c.thrust_max[i] = v.thrusters[i].max_thrust;
      c.thrust_min[i] = v.thrusters[i].min_thrust;
    }
    in.struct_size = sizeof(usvsim_controller_input);
    in.period = model->spec.simulation.controller_period;
    // ABI 1.2: the 3-DOF model `verify` uses, in the scenario's water.
    in_flags_model = fill_maneuvering_model(v, fluid_properties(model->spec.environment), in.model)
                         ? USVSIM_IN_MODEL
                         : 0u;
  }

  void fail(const std::string& why) {
    loop.failed = true;
    loop.done = true;
    loop.reason = why;
  }

  // Controller tick: sensors -> guidance -> plugin -> allocation -> thruster commands.
  void control(const BodyTelemetry& b, double t) {
    const ScenarioSpec& spec = model->spec;
    if (spec.thrust_program) {
      thrust_program_at(*spec.thrust_program, t, loop.cmd);
      return;
    }
    PlanarState truth{b.x, b.y, b.yaw, b.u, b.v, b.r};
    const PlanarState meas = sensors.measure(truth);
    GuidanceInput gi;
    gi.x_N = meas.x_N;
    gi.y_N = meas.y_N;
    gi.psi = meas.psi;
    const double c = std::cos(meas.psi), s = std::sin(meas.psi);
    gi.v_N = c * meas.u - s * meas.v;
    gi.v_E = s * meas.u + c * meas.v;
    gi.dt = loop.tick == 0 ? 0.0 : spec.simulation.controller_period;  // s since the last update
    const GuidanceOutput& g = guidance->update(gi);
    in.step_index = static_cast<uint32_t>(loop.tick / ctrl_every);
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
    const size_t n_real = std::min<size_t>(loop.cmd.size(), USVSIM_MAX_THRUSTERS);
    for (size_t i = 0; i < n_real; ++i) in.thrust_realised[i] = bank.thrust(i);
    const auto w =
        recompose_exact(model->thruster_axes, std::span<const double>(in.thrust_realised, n_real));
    in.n_realised = static_cast<uint32_t>(n_real);
    in.fx_realised = w[0];
    in.fy_realised = w[1];
    in.mz_realised = w[2];
    in.input_flags = USVSIM_IN_REALISED | in_flags_model;
    controller->step(in, loop.out);  // throws PluginError on error or non-finite output
    if (loop.diag_names.empty() && loop.out.n_diagnostics > 0) {
      for (uint32_t i = 0; i < loop.out.n_diagnostics && i < USVSIM_MAX_DIAGNOSTICS; ++i) {
        loop.diag_names.emplace_back(loop.out.diag[i].name);
      }
    }
    loop.snap.psi_ref = g.psi_ref;
    loop.snap.u_ref = g.u_ref;
    if (loop.out.flags & USVSIM_OUT_THRUSTERS) {
      std::array<double, 3> th{};
      for (size_t i = 0; i < loop.cmd.size(); ++i) {
        loop.cmd[i] = i < loop.out.n_thrusters ? loop.out.thrust[i] : 0.0;
        if (i < 3) th[i] = loop.cmd[i];
      }
      if (allocator && loop.cmd.size() == 3) {
        const auto comp = allocator->compensate(th);
        for (size_t i = 0; i < 3; ++i) loop.cmd[i] = comp[i];
      }
      loop.fx = loop.fy = loop.mz = 0.0;
    } else {
      loop.fx = loop.out.fx;
      loop.fy = loop.out.fy;
      loop.mz = loop.out.mz;
      if (allocator && mixes_forces) {
        const auto th = allocator->allocate(loop.fx, loop.fy, loop.mz);
        for (size_t i = 0; i < 3 && i < loop.cmd.size(); ++i) loop.cmd[i] = th[i];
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
    const size_t n = loop.cmd.size();
    const auto& vt = model->vessel.thrusters;
    if (tel_thrusters) {
      const auto& th = world->thrusters();
      for (size_t i = 0; i < n; ++i)
        col([&] { return "thrust_cmd_" + vt[i].name + "[N]"; }, loop.cmd[i]);
      for (size_t i = 0; i < n; ++i)
        col([&] { return "thrust_" + vt[i].name + "[N]"; }, th.thrust(i));
      for (size_t i = 0; i < n; ++i)
        col([&] { return "current_" + vt[i].name + "[A]"; }, th.current(i));
      col("motor_charge[Ah]", th.charge_used().motor_Ah);  // motors only (summary: motor_Ah)
      col("total_charge[Ah]", th.charge_used().total_Ah);  // + hotel load (summary: total_Ah)
    }
    if (tel_control) {
      col("xte[m]", loop.snap.xte);
      col("along_track[m]", loop.snap.along_track);
      col("psi_ref[rad]", loop.snap.psi_ref);
      col("u_ref[m/s]", loop.snap.u_ref);
      col("fx_cmd[N]", loop.fx);
      col("fy_cmd[N]", loop.fy);
      col("mz_cmd[N m]", loop.mz);
      for (size_t i = 0; i < loop.diag_names.size(); ++i) {
        col([&] { return loop.diag_names[i] + "[-]"; },
            i < loop.out.n_diagnostics ? loop.out.diag[i].value : 0.0);
      }
    }
    if (tel_env) {
      col("wave_eta[m]",
          model->waves.empty() ? 0.0 : model->waves.elevation(b.x, b.y, world->time()));
      const Eigen::Vector3d c = current.velocity_N(0.0);
      const Eigen::Vector3d w = wind.velocity_N();
      col("current_N[m/s]", c.x() + 0.0);  // + 0.0: no "-0" in the CSV
      col("current_E[m/s]", c.y() + 0.0);
      col("wind_N[m/s]", w.x() + 0.0);
      col("wind_E[m/s]", w.y() + 0.0);
    }
    if (tel_forces) {  // each force term's wrench about the CG in B (force_terms.hpp)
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
    loop.snap.t = world->time();
    loop.snap.x = b.x, loop.snap.y = b.y, loop.snap.z = b.z;
    loop.snap.roll = b.roll, loop.snap.pitch = b.pitch, loop.snap.yaw = b.yaw;
    loop.snap.u = b.u, loop.snap.v = b.v, loop.snap.w = b.w, loop.snap.p = b.p, loop.snap.q = b.q,
    loop.snap.r = b.r;
    const auto& th = world->thrusters();
    for (size_t i = 0; i < loop.cmd.size(); ++i) {
      loop.snap.thrust_cmd[i] = loop.cmd[i];
      loop.snap.thrust[i] = th.thrust(i);
    }
    loop.snap.motor_Ah = th.charge_used().motor_Ah;
    loop.snap.total_Ah = th.charge_used().total_Ah;
  }

  void step() {
    if (loop.done) return;
    try {
      const double t = world->time();
      BodyTelemetry b = body_of(*world);
      if (loop.tick % ctrl_every == 0) {
        control(b, t);
        world->set_thruster_commands(loop.cmd);
      }
      if (loop.tick == 0) {
        update_snapshot(b);
        write_row(b);
      }
      world->step();
      if (loop.tick % ctrl_every == ctrl_every - 1) wind.step(dt * static_cast<double>(ctrl_every));
      ++loop.tick;
      b = body_of(*world);
      // Metrics on the true state.
      bool on_path = false;
      if (truth_tracker) {
        const TrackPoint& tp = truth_tracker->update(b.x, b.y);
        loop.snap.xte = tp.xte;
        loop.snap.along_track = tp.s;
        on_path = tp.s >= 0.0 && !tp.finished;
        if (tp.finished && !loop.completed && closed_loop) {
          loop.completed = true;
          loop.completion_time = world->time();
          if (spec().simulation.stop_at_path_end) loop.done = true;
        }
      }
      const auto& th = world->thrusters();
      const size_t n = std::min(loop.cmd.size(), sat_buf.size());
      for (size_t i = 0; i < n; ++i) {
        sat_buf[i] = th.saturated(i);
        thrust_buf[i] = th.thrust(i);
      }
      metrics.add(dt, loop.snap.xte, on_path, std::span<const double>(thrust_buf.data(), n),
                  std::span<const bool>(sat_buf.data(), n));
      update_snapshot(b);
      if (auto why = capsize.update(world->time(), b.roll, b.pitch)) fail(*why);
      if (loop.tick % tel_every == 0 || loop.done) write_row(b);
      if (world->time() >= duration - 0.5 * dt) {
        loop.done = true;
        if (spec().thrust_program) {
          loop.completed = true;
          loop.completion_time = world->time();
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
    SimState s{
        .model = model.get(),
        .loop = loop,
        .physics = world->save(),
        .wind = wind,
        .sensors = sensors,
        .metrics = metrics,
        .capsize = capsize,
        .allocator = allocator ? std::optional<Allocator>(*allocator) : std::nullopt,
        .truth_tracker = truth_tracker ? std::optional<PathTracker>(*truth_tracker) : std::nullopt,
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
        static_cast<bool>(allocator) != s.allocator.has_value() ||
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
    loop = s.loop;
    wind = s.wind;
    sensors = s.sensors;
    metrics = s.metrics;
    capsize = s.capsize;
    if (allocator) *allocator = *s.allocator;
    if (truth_tracker) *truth_tracker = *s.truth_tracker;
    if (guidance) guidance = s.guidance->clone();
  }

  const ScenarioSpec& spec() const { return model->spec; }
  std::array<bool, USVSIM_MAX_THRUSTERS> sat_buf{};
  std::array<double, USVSIM_MAX_THRUSTERS> thrust_buf{};

  RunResult finish() {
    RunResult r;
    r.scenario = spec().name;
    r.controller = opt.controller      ? opt.controller->name()
                   : spec().controller ? spec().controller->plugin
                                       : "open-loop";
    r.seed = spec().seed;
    r.sim_time_s = world ? world->time() : 0.0;
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    r.real_time_factor = r.wall_time_s > 0.0 ? r.sim_time_s / r.wall_time_s : 0.0;
    r.completed = loop.completed && !loop.failed;
    r.failed = loop.failed;
    r.failure_reason = loop.reason;
    if (!loop.completed) loop.completion_time = r.sim_time_s;
    r.metrics = metrics.result(loop.completion_time, world ? world->collisions() : 0, r.completed,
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
  while (!impl_->loop.done && impl_->world->time() < t - 0.5 * impl_->dt) impl_->step();
}
bool Simulation::done() const { return impl_->loop.done; }
double Simulation::time() const { return impl_->world->time(); }
const Snapshot& Simulation::snapshot() const { return impl_->loop.snap; }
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
    r.scenario = sim->model().spec.name;
    r.controller =
        sim->model().spec.controller ? sim->model().spec.controller->plugin : "open-loop";
    r.seed = sim->model().spec.seed;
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
