#include "usvsim/render/render_run.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <numbers>
#include <span>
#include <stdexcept>
#include <vector>

#include "usvsim/render/adapters.hpp"

namespace usvsim::render {

void apply_scenario_camera(const Model& model, CameraOptions& camera) {
  camera.mode = parse_camera(model.render.camera);
  const auto& p = model.render.fixed_camera_position;
  if (p.size() == 3) {
    camera.fixed_eye_N = Eigen::Vector3d(p[0], p[1], p[2]);
  } else {
    const double c = std::cos(model.start.psi), s = std::sin(model.start.psi);
    camera.fixed_eye_N = Eigen::Vector3d(model.start.x - 20.0 * c + 10.0 * s,
                                         model.start.y - 20.0 * s - 10.0 * c, -6.0);
  }
}

StaticScene scene_of(const Model& model) {
  StaticScene scene;
  scene.vessel = vessel_visual(model.vessel);
  if (model.map) scene.quays = quay_visuals(*model.map);
  if (model.route) scene.path_N = path_polyline(model.route->path);
  return scene;
}

namespace {

// What the frame loop draws from: a live simulation or a recorded history.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Moves to time t. False when the source ended before t - tolerance.
  virtual bool seek(double t, double tolerance) = 0;
  [[nodiscard]] virtual bool ended() const = 0;
  [[nodiscard]] virtual double time() const = 0;
  [[nodiscard]] virtual VesselPose pose() const = 0;
  [[nodiscard]] virtual std::span<const double> thrust() const = 0;  // empty at t = 0
  [[nodiscard]] virtual double xte() const = 0;                      // NaN when none
  [[nodiscard]] virtual double speed() const = 0;                    // m/s through the body
  [[nodiscard]] virtual const hydro::WaveField& waves() const = 0;
};

class SimulationSource final : public FrameSource {
 public:
  SimulationSource(std::shared_ptr<const Model> model, const RunOptions& run)
      : sim_(std::move(model), run) {}
  bool seek(double t, double tolerance) override {
    sim_.advance_to(t);
    return !(sim_.done() && sim_.time() < t - tolerance);
  }
  [[nodiscard]] bool ended() const override { return sim_.done(); }
  [[nodiscard]] double time() const override { return sim_.time(); }
  [[nodiscard]] VesselPose pose() const override {
    // The simulation fills its snapshot at construction, so this holds before the first step.
    const Snapshot& s = sim_.snapshot();
    VesselPose p;
    p.p_NB = {s.x, s.y, s.z};
    p.roll = s.roll;
    p.pitch = s.pitch;
    p.yaw = s.yaw;
    return p;
  }
  [[nodiscard]] std::span<const double> thrust() const override {
    if (sim_.time() > 0.0) return sim_.snapshot().thrust;
    return {};
  }
  [[nodiscard]] double xte() const override {
    const Snapshot& s = sim_.snapshot();
    return s.has_path ? s.xte : HudInfo::none;
  }
  [[nodiscard]] double speed() const override {
    return std::hypot(sim_.snapshot().u, sim_.snapshot().v);
  }
  [[nodiscard]] const hydro::WaveField& waves() const override { return sim_.waves(); }
  RunResult finish() { return sim_.finish(); }

 private:
  Simulation sim_;
};

class HistorySource final : public FrameSource {
 public:
  HistorySource(const Model& model, const PoseHistory& h) : model_(model), h_(h) {
    if (h.t.empty()) throw std::invalid_argument("render_history: the history is empty");
    thrust_.resize(h.thrust.empty() ? 0 : h.thrust.front().size());
  }
  bool seek(double t, double tolerance) override {
    if (t > h_.t.back() + tolerance) {
      seek_to(h_.t.back());
      ended_ = true;
      return false;
    }
    seek_to(std::max(h_.t.front(), std::min(t, h_.t.back())));
    ended_ = t >= h_.t.back();
    return true;
  }
  [[nodiscard]] bool ended() const override { return ended_; }
  [[nodiscard]] double time() const override { return t_; }
  [[nodiscard]] VesselPose pose() const override { return pose_; }
  [[nodiscard]] std::span<const double> thrust() const override {
    if (t_ > 0.0) return thrust_;
    return {};
  }
  [[nodiscard]] double xte() const override { return xte_; }
  [[nodiscard]] double speed() const override { return speed_; }
  [[nodiscard]] const hydro::WaveField& waves() const override { return model_.waves; }

 private:
  void seek_to(double t) {
    // The sample interval [t_k, t_k+1] that holds t (the last one for t = t_back).
    const auto it = std::upper_bound(h_.t.begin(), h_.t.end(), t);
    const std::size_t k1 = std::min<std::size_t>(
        h_.t.size() - 1, static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - h_.t.begin())));
    const std::size_t k0 = k1 > 0 ? k1 - 1 : 0;
    const double span = h_.t[k1] - h_.t[k0];
    const double a = span > 0.0 ? std::clamp((t - h_.t[k0]) / span, 0.0, 1.0) : 0.0;
    const auto lin = [&](const std::vector<double>& v) { return v[k0] + a * (v[k1] - v[k0]); };
    const auto ang = [&](const std::vector<double>& v) {
      return v[k0] + a * std::remainder(v[k1] - v[k0], 2.0 * std::numbers::pi);
    };
    t_ = t;
    pose_.p_NB = {lin(h_.x), lin(h_.y), lin(h_.z)};
    pose_.roll = ang(h_.roll);
    pose_.pitch = ang(h_.pitch);
    pose_.yaw = ang(h_.yaw);
    speed_ = std::hypot(lin(h_.u), lin(h_.v));
    xte_ = h_.xte.empty() ? HudInfo::none : lin(h_.xte);
    for (std::size_t i = 0; i < thrust_.size(); ++i)
      thrust_[i] = h_.thrust[k0][i] + a * (h_.thrust[k1][i] - h_.thrust[k0][i]);
  }

  const Model& model_;
  const PoseHistory& h_;
  double t_ = 0.0, speed_ = 0.0, xte_ = HudInfo::none;
  VesselPose pose_;
  std::vector<double> thrust_;
  bool ended_ = false;
};

void check_options(const RenderRunOptions& opts, const char* who) {
  const std::string w = who;
  if (!(opts.fps > 0.0 && opts.fps <= 240.0))
    throw std::invalid_argument(w + ": fps must be in (0, 240]");
  if (!(opts.start >= 0.0)) throw std::invalid_argument(w + ": start must be >= 0");
  if (opts.duration && !(*opts.duration > 0.0))
    throw std::invalid_argument(w + ": duration must be > 0");
  // A day of simulated time at the highest frame rate: the frame count stays far inside a long.
  constexpr double kMaxFrames = 86400.0 * 240.0;
  if (opts.duration && !(*opts.duration * opts.fps <= kMaxFrames))
    throw std::invalid_argument(w + ": duration " + std::to_string(*opts.duration) + " s at " +
                                std::to_string(opts.fps) + " frames/s is more than " +
                                std::to_string(static_cast<long>(kMaxFrames)) + " frames");
  if (opts.mp4.empty() && opts.frames.empty())
    throw std::invalid_argument(w + ": nothing to write (no MP4 file, no frames folder)");
}

// The render options of a run: the scenario's camera, or the map view over the bounding box
// of the path, the quays and the start with a 10 % margin.
RenderOptions render_options(const Model& model, const StaticScene& scene,
                             const RenderRunOptions& opts) {
  RenderOptions ro = opts.render;
  if (opts.map_view) {
    ro.camera.mode = CameraMode::top;
    Eigen::AlignedBox2d box(Eigen::Vector2d(model.start.x, model.start.y));
    for (const auto& p : scene.path_N) box.extend(p);
    for (const auto& q : scene.quays)
      for (const auto& p : q.outline_N) box.extend(p);
    ro.camera.top_fixed_centre = true;
    ro.camera.top_centre_N = box.center();
    const double aspect = static_cast<double>(ro.width) / ro.height;
    const Eigen::Vector2d size = box.sizes();  // x north: image height; y east: width
    ro.camera.top_half_height = opts.map_view_half_height > 0.0
                                    ? opts.map_view_half_height
                                    : std::max(10.0, 0.55 * std::max(size.x(), size.y() / aspect));
  }
  return ro;
}

// The track before the first frame, at the frame rate, and the charts' history over it.
std::vector<Eigen::Vector2d> history_before(FrameSource& src, Renderer& renderer, double start,
                                            double dt_frame) {
  std::vector<Eigen::Vector2d> track;
  for (long k = 0; static_cast<double>(k) * dt_frame < start - 1e-9 && !src.ended(); ++k) {
    src.seek(static_cast<double>(k) * dt_frame, 0.5 * dt_frame);
    const VesselPose p = src.pose();
    track.emplace_back(p.p_NB.x(), p.p_NB.y());
    FrameInput in;
    in.t = src.time();
    in.pose = p;
    in.thrust = src.thrust();
    in.hud.cross_track_error = src.xte();
    renderer.record(in);  // nothing without charts
  }
  return track;
}

// The source ended before the first frame: no empty video is left behind, and the caller hears
// why.
[[noreturn]] void refuse_empty_clip(const RenderRunOptions& opts, double t_end) {
  std::error_code ec;
  if (!opts.mp4.empty()) std::filesystem::remove(opts.mp4, ec);
  throw std::runtime_error("nothing rendered: the run ended at t = " + std::to_string(t_end) +
                           " s, before the first frame at " + std::to_string(opts.start) +
                           " s (--start)");
}

// The frame loop, the same for both sources.
RenderRunResult render_frames(const Model& model, FrameSource& src, const RenderRunOptions& opts) {
  const StaticScene scene = scene_of(model);
  const RenderOptions ro = render_options(model, scene, opts);
  Renderer renderer(ro);
  renderer.set_scene(scene);
  // Video alone: GL's rows go to the encoder as read back and its thread converts them to
  // yuv420p while the next frames are drawn. On a GPU they are read one frame behind the
  // drawing (pixel buffer objects); on llvmpipe, whose reads wait for the frame all the same,
  // straight into the encoder's queue (one copy less). (Not the renderer's YUV pass: on
  // llvmpipe its texture fetches cost more than the conversion, tools/bench/render.cpp.) With
  // PNG frames too, each frame is read back (flipped, RGB) once for both.
  const bool pipelined = !opts.mp4.empty() && opts.frames.empty();
  const bool direct = pipelined && renderer.reads_wait_for_frame();
  std::optional<Mp4Encoder> enc;
  if (!opts.mp4.empty()) {
    Mp4Options mo = opts.mp4_options;
    if (pipelined) mo.input = Mp4Input::rgba_bottom_up;
    enc.emplace(opts.mp4, ro.width, ro.height, opts.fps, mo);
  }
  auto push = [&](const std::uint8_t* p) {  // direct: the frame just drawn; else p (or none)
    if (direct)
      enc->push_rgba_bottom_up(
          [&](std::uint8_t* s, std::size_t n) { renderer.read_rgba_into(s, n); });
    else if (p != nullptr)
      enc->push_rgba_bottom_up(p, renderer.rgba_bytes());
  };
  if (!opts.frames.empty()) std::filesystem::create_directories(opts.frames);

  const std::string& controller = model.controller_name;
  const double dt_frame = 1.0 / opts.fps;
  std::vector<Eigen::Vector2d> track = history_before(src, renderer, opts.start, dt_frame);

  RenderRunResult res;
  res.context = renderer.context().description();
  const auto wall0 = std::chrono::steady_clock::now();
  // A clip of duration D at f frames/s has N = round(D f) frames, frame k at start + k/f, so
  // the container lasts exactly N/f (as every video tool counts it); without a duration the
  // frames run to the end of the source. A clip shorter than one frame still has one.
  const long n_frames = opts.duration ? std::max(1L, std::lround(*opts.duration * opts.fps))
                                      : std::numeric_limits<long>::max();
  for (long k = 0; k < n_frames; ++k) {
    const double t = opts.start + static_cast<double>(k) * dt_frame;
    if (!src.seek(t, 0.5 * dt_frame)) break;  // the run ended before t
    FrameInput in;
    in.t = src.time();
    in.pose = src.pose();
    in.thrust = src.thrust();
    track.emplace_back(in.pose.p_NB.x(), in.pose.p_NB.y());
    in.track_N = track;
    in.waves = &src.waves();
    in.hud.speed = src.speed();
    in.hud.cross_track_error = src.xte();
    in.hud.controller = controller;
    in.hud.case_name = model.name;
    renderer.draw(in);
    if (pipelined) {
      push(direct ? nullptr : renderer.read_rgba_pipelined());
    } else {
      const RgbImage& img = renderer.read_rgb();
      if (enc) enc->push(img);
      if (!opts.frames.empty()) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%06ld.png", k);
        write_png(opts.frames / name, img, 1);
      }
    }
    if (res.frames == 0) res.first_t = in.t;
    res.last_t = in.t;
    ++res.frames;
    if (opts.progress) opts.progress(res.frames, in.t);
  }
  if (pipelined && !direct) push(renderer.read_rgba_drain());
  if (enc) enc->close();
  if (res.frames == 0) refuse_empty_clip(opts, src.time());
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

// Splits a CSV line (RFC 4180 quoting, as csv_field writes it).
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

RenderRunResult render_run(std::shared_ptr<const Model> model, const RenderRunOptions& opts) {
  if (!model) throw std::invalid_argument("render_run: no model");
  check_options(opts, "render_run");
  SimulationSource src(model, opts.run);
  RenderRunResult res = render_frames(*model, src, opts);
  res.run = src.finish();
  return res;
}

RenderRunResult render_history(std::shared_ptr<const Model> model, const PoseHistory& history,
                               const RenderRunOptions& opts) {
  if (!model) throw std::invalid_argument("render_history: no model");
  check_options(opts, "render_history");
  HistorySource src(*model, history);
  RenderRunResult res = render_frames(*model, src, opts);
  res.run.scenario = model->name;
  res.run.controller = model->controller_name;
  res.run.seed = model->seed;
  res.run.sim_time_s = history.t.back();
  return res;
}

PoseHistory read_pose_history(const std::filesystem::path& file, const Model& model) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the telemetry");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(file.string() + ": empty telemetry");
  const std::vector<std::string> header = split_csv(line);
  auto column = [&](const std::string& name, bool required) -> long {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<long>(i);
    if (required) throw std::runtime_error(file.string() + ":1: no column " + name);
    return -1;
  };
  const long ct = column("t[s]", true), cx = column("x[m]", true), cy = column("y[m]", true),
             cz = column("z[m]", true), cr = column("roll[rad]", true),
             cp = column("pitch[rad]", true), cw = column("yaw[rad]", true),
             cu = column("u[m/s]", true), cv = column("v[m/s]", true),
             cxte = column("xte[m]", false);
  std::vector<long> cthr;
  for (const auto& th : model.vessel.thrusters)
    cthr.push_back(column("thrust_" + th.name + "[N]", false));
  const bool have_thrust =
      !cthr.empty() && std::all_of(cthr.begin(), cthr.end(), [](long c) { return c >= 0; });
  PoseHistory h;
  long lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv(line);
    if (f.size() != header.size()) {
      throw std::runtime_error(file.string() + ":" + std::to_string(lineno) + ": " +
                               std::to_string(f.size()) + " fields, the header has " +
                               std::to_string(header.size()));
    }
    auto num = [&](long c) {
      const std::string& s = f[static_cast<std::size_t>(c)];
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) {
        throw std::runtime_error(file.string() + ":" + std::to_string(lineno) + ": column " +
                                 header[static_cast<std::size_t>(c)] + ": not a number: '" + s +
                                 "'");
      }
      return v;
    };
    const double t = num(ct);
    if (!h.t.empty() && !(t > h.t.back())) {
      throw std::runtime_error(file.string() + ":" + std::to_string(lineno) +
                               ": time does not increase");
    }
    h.t.push_back(t);
    h.x.push_back(num(cx));
    h.y.push_back(num(cy));
    h.z.push_back(num(cz));
    h.roll.push_back(num(cr));
    h.pitch.push_back(num(cp));
    h.yaw.push_back(num(cw));
    h.u.push_back(num(cu));
    h.v.push_back(num(cv));
    if (cxte >= 0) h.xte.push_back(num(cxte));
    if (have_thrust) {
      std::vector<double> row;
      for (long c : cthr) row.push_back(num(c));
      h.thrust.push_back(std::move(row));
    }
  }
  if (h.t.empty()) throw std::runtime_error(file.string() + ": no samples");
  return h;
}

}  // namespace usvsim::render
