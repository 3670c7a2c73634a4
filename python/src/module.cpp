// The compiled core of the Python package `usvsim` (python/usvsim/__init__.py wraps it):
// scenarios (load, compile), a Simulation with its state and in-memory telemetry, Python
// controllers behind usvsim::Controller, the batch runner and the smoothed path.
//
// The GIL is released while C++ runs: Simulation.step/run and bench. A Python controller
// takes it back for its own call (PyController::step), so a run with a plugin never holds it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "usvsim/bench.hpp"
#include "usvsim/controller.hpp"
#include "usvsim/model.hpp"
#include "usvsim/plugin_host.hpp"
#include "usvsim/scenario.hpp"
#include "usvsim/simulation.hpp"
#include "usvsim/yaml_reader.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

#include "py_controller.hpp"

namespace {

using usvsim_py::PyController;

using usvsim::ConfigError;

// Raises usvsim.ScenarioError (python/usvsim/_errors.py) with every diagnostic.
[[noreturn]] void raise_config_error(const ConfigError& e) {
  py::list diags;
  for (const auto& d : e.diagnostics())
    diags.append(py::make_tuple(d.file, d.line, d.col, d.message));
  py::object cls = py::module_::import("usvsim._errors").attr("ScenarioError");
  py::object exc = cls.attr("from_diagnostics")(diags);
  PyErr_SetObject(cls.ptr(), exc.ptr());
  throw py::error_already_set();
}

// A loaded scenario and its compiled model (reseeded for each other seed asked for).
struct Scenario {
  usvsim::ScenarioSpec spec;
  std::shared_ptr<const usvsim::Model> model;  // compiled with spec.seed

  std::shared_ptr<const usvsim::Model> model_for(uint64_t seed) const {
    if (seed == spec.seed) return model;
    return usvsim::reseed(*model, seed);  // the waves of that seed; the rest shared
  }
};

std::shared_ptr<Scenario> load(const fs::path& path, const std::vector<fs::path>& overlays) {
  auto sc = std::make_shared<Scenario>();
  try {
    sc->spec = usvsim::load_scenario(path, overlays);
    sc->model = usvsim::compile(sc->spec);
  } catch (const ConfigError& e) {
    raise_config_error(e);
  }
  return sc;
}

// A numpy view of `n` doubles at `p` that keeps `owner` alive; read-only.
py::array_t<double> view(const double* p, size_t n, const py::handle& owner) {
  py::array_t<double> a({static_cast<py::ssize_t>(n)}, {static_cast<py::ssize_t>(sizeof(double))},
                        p, owner);
  a.attr("flags").attr("writeable") = false;
  return a;
}

py::array_t<double> copy_of(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// One run, driven from Python. The state is copied into fixed buffers (after every call that
// steps, and when `state` is read), so that `state` hands out views that stay valid across
// reset().
class PySimulation {
 public:
  PySimulation(std::shared_ptr<Scenario> sc, std::optional<uint64_t> seed, py::object controller,
               std::optional<fs::path> out_dir, bool record)
      : sc_(std::move(sc)), record_(record) {
    if (!controller.is_none()) pyctrl_ = std::make_shared<PyController>(std::move(controller));
    if (out_dir) opt_.out_dir = *out_dir;
    opt_.controller = pyctrl_;
    const usvsim::ScenarioSpec& spec = sc_->spec;
    dt_ = spec.simulation.dt;
    tel_every_ = std::max<int64_t>(1, std::llround(1.0 / (spec.output.telemetry_rate * dt_)));
    const size_t n = sc_->model->vessel.thrusters.size();
    thrust_cmd_.assign(n, 0.0);
    thrust_.assign(n, 0.0);
    for (const auto& t : sc_->model->vessel.thrusters) thruster_names_.push_back(t.name);
    columns_ = {"t", "x", "y", "z", "roll", "pitch", "yaw", "u", "v", "w", "p", "q", "r"};
    for (const auto& t : thruster_names_) columns_.push_back("thrust_cmd_" + t);
    for (const auto& t : thruster_names_) columns_.push_back("thrust_" + t);
    for (const char* c : {"xte", "along_track", "psi_ref", "u_ref", "motor_Ah", "total_Ah"}) {
      columns_.emplace_back(c);
    }
    reset(seed);
  }

  void reset(std::optional<uint64_t> seed) {
    if (seed) seed_ = *seed;
    if (!seed_) seed_ = sc_->spec.seed;
    // The old run stays in place until the new one is built: a failed reset leaves a
    // usable object.
    try {
      auto model = sc_->model_for(*seed_);
      std::unique_ptr<usvsim::Simulation> fresh;
      {
        py::gil_scoped_release nogil;  // the constructor resets a Python controller (takes it)
        fresh = std::make_unique<usvsim::Simulation>(std::move(model), opt_);
      }
      sim_ = std::move(fresh);
    } catch (const ConfigError& e) {
      raise_config_error(e);
    } catch (const usvsim::PluginError&) {
      if (pyctrl_) pyctrl_->rethrow_pending();
      throw;
    }
    finished_ = false;
    steps_ = 0;
    tel_.assign(columns_.size(), {});
    if (record_) {
      const double rows = sc_->spec.simulation.duration * sc_->spec.output.telemetry_rate + 2.0;
      for (auto& c : tel_) c.reserve(static_cast<size_t>(std::min(rows, 1e7)));
    }
    sync();
    if (record_) record_row();
  }

  bool step(int64_t n) {
    if (n < 0) throw py::value_error("step(n): n must be >= 0");
    check_open();
    {
      py::gil_scoped_release nogil;
      for (int64_t i = 0; i < n && !sim_->done(); ++i) one_step();
    }
    after();
    return sim_->done();
  }

  bool run(std::optional<double> until) {
    check_open();
    if (until && !std::isfinite(*until)) throw py::value_error("run(until): must be finite");
    {
      py::gil_scoped_release nogil;
      if (until) {
        while (!sim_->done() && sim_->time() < *until - 0.5 * dt_) one_step();
      } else {
        while (!sim_->done()) one_step();
      }
    }
    after();
    return sim_->done();
  }

  py::dict result() {
    if (!finished_) {
      result_ = sim_->finish();
      finished_ = true;
    }
    const usvsim::RunResult& r = result_;
    py::dict d;
    usvsim::for_each_summary_field(r, [&](const char* name, const auto& v) {
      if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::vector<double>>) {
        d[name] = copy_of(v);
      } else {
        d[name] = v;
      }
    });
    d["failure_reason"] = r.failure_reason;
    return d;
  }

  py::dict telemetry() const {
    if (!record_) throw py::value_error("telemetry was not recorded (Simulation(record=False))");
    py::dict d;
    for (size_t i = 0; i < columns_.size(); ++i) d[py::str(columns_[i])] = copy_of(tel_[i]);
    return d;
  }

  // Reads the current snapshot (also from another thread while the run waits in a Python
  // controller: usvsim.envs).
  py::dict state(const py::object& self) {
    sync();
    py::dict d;
    d["t"] = t_;
    d["pose"] = view(pose_.data(), pose_.size(), self);
    d["velocity"] = view(vel_.data(), vel_.size(), self);
    d["thrust_cmd"] = view(thrust_cmd_.data(), thrust_cmd_.size(), self);
    d["thrust"] = view(thrust_.data(), thrust_.size(), self);
    d["xte"] = xte_;
    d["along_track"] = along_;
    d["motor_Ah"] = motor_Ah_;
    d["total_Ah"] = total_Ah_;
    return d;
  }

  [[nodiscard]] bool done() const { return sim_->done(); }
  [[nodiscard]] double time() const { return sim_->time(); }
  [[nodiscard]] double dt() const { return dt_; }
  [[nodiscard]] uint64_t seed() const { return *seed_; }
  [[nodiscard]] int64_t steps() const { return steps_; }
  [[nodiscard]] const std::vector<std::string>& thruster_names() const { return thruster_names_; }

 private:
  void check_open() const {
    if (finished_) throw py::value_error("the run is finished (result() was called): reset() it");
  }

  // Without the GIL. Records telemetry at the CSV's instants (telemetry.csv's rows).
  void one_step() {
    sim_->step();
    ++steps_;
    if (record_ && (steps_ % tel_every_ == 0 || sim_->done())) {
      sync();
      record_row();
    }
  }

  void after() {
    sync();
    if (pyctrl_) pyctrl_->rethrow_pending();
  }

  void sync() {
    const usvsim::Snapshot& s = sim_->snapshot();
    t_ = s.t;
    pose_ = {s.x, s.y, s.z, s.roll, s.pitch, s.yaw};
    vel_ = {s.u, s.v, s.w, s.p, s.q, s.r};
    for (size_t i = 0; i < thrust_.size() && i < s.thrust.size(); ++i) {
      thrust_cmd_[i] = s.thrust_cmd[i];
      thrust_[i] = s.thrust[i];
    }
    xte_ = s.xte;
    along_ = s.along_track;
    psi_ref_ = s.psi_ref;
    u_ref_ = s.u_ref;
    motor_Ah_ = s.motor_Ah;
    total_Ah_ = s.total_Ah;
  }

  void record_row() {
    size_t k = 0;
    tel_[k++].push_back(t_);
    for (double v : pose_) tel_[k++].push_back(v);
    for (double v : vel_) tel_[k++].push_back(v);
    for (double v : thrust_cmd_) tel_[k++].push_back(v);
    for (double v : thrust_) tel_[k++].push_back(v);
    for (double v : {xte_, along_, psi_ref_, u_ref_, motor_Ah_, total_Ah_}) tel_[k++].push_back(v);
  }

  std::shared_ptr<Scenario> sc_;
  std::shared_ptr<PyController> pyctrl_;
  usvsim::RunOptions opt_;
  std::optional<uint64_t> seed_;
  std::unique_ptr<usvsim::Simulation> sim_;
  usvsim::RunResult result_;
  bool finished_ = false, record_ = true;
  double dt_ = 0.01;
  int64_t tel_every_ = 5, steps_ = 0;
  std::vector<std::string> thruster_names_, columns_;
  std::vector<std::vector<double>> tel_;
  double t_ = 0.0, xte_ = 0.0, along_ = 0.0, psi_ref_ = 0.0, u_ref_ = 0.0, motor_Ah_ = 0.0,
         total_Ah_ = 0.0;
  std::array<double, 6> pose_{}, vel_{};
  std::vector<double> thrust_cmd_, thrust_;
};

py::list bench(const fs::path& suite_file, int jobs, std::optional<int> repeats,
               const std::string& filter, std::optional<double> duration, const fs::path& out_dir,
               bool keep_telemetry, bool progress, double timeout_s, bool write_outputs) {
  usvsim::SuiteSpec suite;
  try {
    suite = usvsim::load_suite(suite_file);
  } catch (const ConfigError& e) {
    raise_config_error(e);
  }
  usvsim::BenchOptions o;
  o.out_dir = out_dir;
  o.jobs = jobs;
  o.repeats = repeats;
  o.filter = filter;
  o.duration = duration;
  o.keep_telemetry = keep_telemetry;
  o.progress = progress;
  o.timeout_s = timeout_s;
  usvsim::BenchReport rep;
  {
    py::gil_scoped_release nogil;  // the runs are forked children: no Python in them
    rep = usvsim::run_bench(suite, o);
    if (write_outputs) usvsim::write_bench_outputs(suite, o, rep);
  }
  py::list rows;
  for (const auto& r : rep.runs) {
    const usvsim::RunMetrics& m = r.result.metrics;
    py::dict d;
    d["case"] = r.case_name;
    d["controller"] = r.controller_name;
    d["repetition"] = r.repetition;
    d["seed"] = r.seed;
    for (const auto& f : usvsim::kRunMetricFields) {
      if ((f.shown & usvsim::kNotInResults) == 0)
        d[py::str(f.name.data(), f.name.size())] = m.*f.member;
    }
    d["collisions"] = m.collisions;
    d["completed"] = r.result.completed;
    d["failed"] = r.result.failed;
    d["reason"] = r.result.failure_reason;
    d["run_dir"] = r.run_dir;
    rows.append(d);
  }
  return rows;
}

py::dict route(const Scenario& sc, double ds) {
  if (!sc.model->route) throw py::value_error("the scenario has no route (no mission)");
  if (!(ds > 0.0)) throw py::value_error("path(ds): ds must be > 0");
  const usvsim::Path& p = sc.model->route->path;
  const double L = p.length();
  const auto n = static_cast<size_t>(std::max(2.0, std::ceil(L / ds)));
  std::vector<double> s(n + 1), x(n + 1), y(n + 1), psi(n + 1);
  for (size_t i = 0; i <= n; ++i) {
    s[i] = L * static_cast<double>(i) / static_cast<double>(n);
    const usvsim::Pose2N q = p.pose_at(s[i]);
    x[i] = q.x;
    y[i] = q.y;
    psi[i] = q.psi;
  }
  py::dict d;
  d["s"] = copy_of(s);
  d["x"] = copy_of(x);
  d["y"] = copy_of(y);
  d["psi"] = copy_of(psi);
  d["length"] = L;
  return d;
}

}  // namespace

namespace {

// The ABI structs a Python controller reads (VesselConstants, ControllerInput).
void bind_abi_types(py::module_& m) {
  py::class_<usvsim_vessel_constants>(m, "VesselConstants")
      .def_readonly("n_thrusters", &usvsim_vessel_constants::n_thrusters)
      .def_readonly("mass", &usvsim_vessel_constants::mass)
      .def_readonly("inertia_zz", &usvsim_vessel_constants::inertia_zz)
      .def_readonly("length", &usvsim_vessel_constants::length)
      .def_readonly("x_bow_thruster", &usvsim_vessel_constants::x_bow_thruster)
      .def_readonly("y_stern_thruster", &usvsim_vessel_constants::y_stern_thruster)
      .def_readonly("alpha_stern", &usvsim_vessel_constants::alpha_stern)
      .def_property_readonly(
          "thrust_max",
          [](const usvsim_vessel_constants& c) {
            return copy_of(std::vector<double>(
                c.thrust_max,
                c.thrust_max + std::min<uint32_t>(c.n_thrusters, USVSIM_MAX_THRUSTERS)));
          })
      .def_property_readonly(
          "thrust_min",
          [](const usvsim_vessel_constants& c) {
            return copy_of(std::vector<double>(
                c.thrust_min,
                c.thrust_min + std::min<uint32_t>(c.n_thrusters, USVSIM_MAX_THRUSTERS)));
          })
      .def_readonly("x_cg", &usvsim_vessel_constants::x_cg)
      .def_readonly("added_mass_surge", &usvsim_vessel_constants::added_mass_surge)
      .def_readonly("added_mass_sway", &usvsim_vessel_constants::added_mass_sway)
      .def_readonly("added_inertia_yaw", &usvsim_vessel_constants::added_inertia_yaw);

  using In = usvsim_controller_input;
  py::class_<In>(m, "ControllerInput")
      .def_readonly("step_index", &In::step_index)
      .def_readonly("t", &In::t)
      .def_readonly("period", &In::period)
      .def_readonly("x_N", &In::x_N)
      .def_readonly("y_N", &In::y_N)
      .def_readonly("psi", &In::psi)
      .def_readonly("u", &In::u)
      .def_readonly("v", &In::v)
      .def_readonly("r", &In::r)
      .def_readonly("psi_ref", &In::psi_ref)
      .def_readonly("u_ref", &In::u_ref)
      .def_readonly("lateral_ref", &In::lateral_ref)
      .def_readonly("xte", &In::xte)
      .def_readonly("path_heading", &In::path_heading)
      .def_readonly("path_curvature", &In::path_curvature)
      .def_readonly("along_track", &In::along_track)
      .def_readonly("path_length", &In::path_length)
      .def_readonly("vessel", &In::vessel)
      .def_readonly("input_flags", &In::input_flags)
      .def_readonly("n_realised", &In::n_realised)
      .def_readonly("fx_realised", &In::fx_realised)
      .def_readonly("fy_realised", &In::fy_realised)
      .def_readonly("mz_realised", &In::mz_realised)
      .def_property_readonly(
          "thrust_realised",
          [](const In& in) {
            return copy_of(std::vector<double>(
                in.thrust_realised,
                in.thrust_realised + std::min<uint32_t>(in.n_realised, USVSIM_MAX_THRUSTERS)));
          })
      .def("__repr__", [](const In& in) {
        return "ControllerInput(t=" + std::to_string(in.t) + ", xte=" + std::to_string(in.xte) +
               ", psi=" + std::to_string(in.psi) + ", u=" + std::to_string(in.u) + ")";
      });
}

// Scenario, _Simulation and the module functions.
void bind_runs(py::module_& m) {
  py::class_<Scenario, std::shared_ptr<Scenario>>(m, "Scenario")
      .def_property_readonly("file", [](const Scenario& s) { return s.spec.file; })
      .def_property_readonly("name", [](const Scenario& s) { return s.spec.name; })
      .def_property_readonly("description", [](const Scenario& s) { return s.spec.description; })
      .def_property_readonly("seed", [](const Scenario& s) { return s.spec.seed; })
      .def_property_readonly("vessel", [](const Scenario& s) { return s.spec.vessel; })
      .def_property_readonly("dt", [](const Scenario& s) { return s.spec.simulation.dt; })
      .def_property_readonly("duration",
                             [](const Scenario& s) { return s.spec.simulation.duration; })
      .def_property_readonly("telemetry_rate",
                             [](const Scenario& s) { return s.spec.output.telemetry_rate; })
      .def_property_readonly("controller_period",
                             [](const Scenario& s) { return s.spec.simulation.controller_period; })
      .def_property_readonly("controller",
                             [](const Scenario& s) -> std::optional<std::string> {
                               if (!s.spec.controller) return std::nullopt;
                               return s.spec.controller->plugin;
                             })
      .def_property_readonly("controller_config",
                             [](const Scenario& s) -> std::optional<std::string> {
                               if (!s.spec.controller) return std::nullopt;
                               return s.spec.controller->config_yaml;
                             })
      .def_property_readonly("has_mission",
                             [](const Scenario& s) { return s.spec.mission.has_value(); })
      .def_property_readonly("thruster_names",
                             [](const Scenario& s) {
                               std::vector<std::string> n;
                               for (const auto& t : s.model->vessel.thrusters) n.push_back(t.name);
                               return n;
                             })
      .def_property_readonly("warnings", [](const Scenario& s) { return s.model->warnings; })
      .def("__repr__", [](const Scenario& s) {
        return "<usvsim.Scenario '" + s.spec.name + "' from " + s.spec.file.string() + ">";
      });

  m.def("_load", &load, py::arg("path"), py::arg("overlays"));

  py::class_<PySimulation>(m, "_Simulation")
      .def(py::init<std::shared_ptr<Scenario>, std::optional<uint64_t>, py::object,
                    std::optional<fs::path>, bool>(),
           py::arg("scenario"), py::arg("seed"), py::arg("controller"), py::arg("out_dir"),
           py::arg("record"))
      .def("reset", &PySimulation::reset, py::arg("seed") = py::none())
      .def("step", &PySimulation::step, py::arg("n") = 1)
      .def("run", &PySimulation::run, py::arg("until") = py::none())
      .def("result", &PySimulation::result)
      .def("telemetry", &PySimulation::telemetry)
      .def_property_readonly("state",
                             [](py::object self) { return self.cast<PySimulation&>().state(self); })
      .def_property_readonly("done", &PySimulation::done)
      .def_property_readonly("time", &PySimulation::time)
      .def_property_readonly("dt", &PySimulation::dt)
      .def_property_readonly("seed", &PySimulation::seed)
      .def_property_readonly("steps", &PySimulation::steps)
      .def_property_readonly("thruster_names", &PySimulation::thruster_names);

  m.def("_bench", &bench, py::arg("suite"), py::arg("jobs"), py::arg("repeats"), py::arg("filter"),
        py::arg("duration"), py::arg("out_dir"), py::arg("keep_telemetry"), py::arg("progress"),
        py::arg("timeout_s"), py::arg("write_outputs"));
  m.def("_route", &route, py::arg("scenario"), py::arg("ds"));
  m.def("plugin_search_path", &usvsim::plugin_search_path);
  // The results.csv metric columns, in order (usvsim/metrics.hpp's table): bench()'s columns.
  py::list metric_names;
  for (const auto& f : usvsim::kRunMetricFields) {
    if ((f.shown & usvsim::kNotInResults) == 0)
      metric_names.append(py::str(f.name.data(), f.name.size()));
  }
  m.attr("RESULT_METRICS") = py::tuple(metric_names);
  m.attr("ABI_VERSION") = usvsim::abi_version_string(USVSIM_CONTROLLER_ABI_VERSION);
}

}  // namespace

PYBIND11_MODULE(_usvsim, m) {
  m.doc() = "usvsim compiled core (use the `usvsim` package)";
  bind_abi_types(m);
  bind_runs(m);
}
