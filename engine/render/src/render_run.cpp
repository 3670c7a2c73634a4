#include "usvsim/render/render_run.hpp"

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "usvsim/render/adapters.hpp"

namespace usvsim::render {

void apply_scenario_camera(const Model& model, CameraOptions& camera) {
  camera.mode = parse_camera(model.spec.render.camera);
  const auto& p = model.spec.render.fixed_camera_position;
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

RenderRunResult render_run(std::shared_ptr<const Model> model, const RenderRunOptions& opts) {
  if (!model) throw std::invalid_argument("render_run: no model");
  if (!(opts.fps > 0.0 && opts.fps <= 240.0))
    throw std::invalid_argument("render_run: fps must be in (0, 240]");
  if (!(opts.start >= 0.0)) throw std::invalid_argument("render_run: start must be >= 0");
  if (opts.duration && !(*opts.duration > 0.0))
    throw std::invalid_argument("render_run: duration must be > 0");
  if (opts.mp4.empty() && opts.frames.empty())
    throw std::invalid_argument("render_run: nothing to write (no MP4 file, no frames folder)");

  RenderOptions ro = opts.render;
  const StaticScene scene = scene_of(*model);
  if (opts.map_view) {  // the bounding box of the path, the quays and the start, 10 % margin
    ro.camera.mode = CameraMode::top;
    Eigen::AlignedBox2d box(Eigen::Vector2d(model->start.x, model->start.y));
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

  Renderer renderer(ro);
  renderer.set_scene(scene);
  std::optional<Mp4Encoder> enc;
  if (!opts.mp4.empty()) enc.emplace(opts.mp4, ro.width, ro.height, opts.fps, opts.mp4_options);
  if (!opts.frames.empty()) std::filesystem::create_directories(opts.frames);

  Simulation sim(model, opts.run);
  const ScenarioSpec& spec = model->spec;
  const std::string controller = spec.controller ? spec.controller->plugin : "open-loop";
  const double dt_frame = 1.0 / opts.fps;
  // The vessel's pose now (the simulation fills its snapshot at construction, so this holds
  // before the first step too).
  auto pose_now = [&]() {
    VesselPose p;
    const Snapshot& s = sim.snapshot();
    p.p_NB = {s.x, s.y, s.z};
    p.roll = s.roll;
    p.pitch = s.pitch;
    p.yaw = s.yaw;
    return p;
  };
  std::vector<Eigen::Vector2d> track;
  for (long k = 0; static_cast<double>(k) * dt_frame < opts.start - 1e-9 && !sim.done(); ++k) {
    sim.advance_to(static_cast<double>(k) * dt_frame);  // the track before the first frame
    const VesselPose p = pose_now();
    track.emplace_back(p.p_NB.x(), p.p_NB.y());
    if (ro.charts) {  // and the charts' history
      const Snapshot& s = sim.snapshot();
      FrameInput in;
      in.t = sim.time();
      in.pose = p;
      if (sim.time() > 0.0) in.thrust = s.thrust;
      if (s.has_path) in.hud.cross_track_error = s.xte;
      renderer.record(in);
    }
  }

  RenderRunResult res;
  res.context = renderer.context().description();
  const auto wall0 = std::chrono::steady_clock::now();
  // A clip of duration D at f frames/s has N = round(D f) frames, frame k at start + k/f, so
  // the container lasts exactly N/f (as every video tool counts it); without a duration the
  // frames run to the end of the simulation. A clip shorter than one frame still has one.
  const long n_frames = opts.duration ? std::max(1L, std::lround(*opts.duration * opts.fps))
                                      : std::numeric_limits<long>::max();
  for (long k = 0; k < n_frames; ++k) {
    const double rel = static_cast<double>(k) * dt_frame;
    const double t = opts.start + rel;
    sim.advance_to(t);
    if (sim.done() && sim.time() < t - 0.5 * dt_frame) break;  // the run ended before t
    const Snapshot& s = sim.snapshot();
    FrameInput in;
    in.t = sim.time();
    in.pose = pose_now();
    if (sim.time() > 0.0) in.thrust = s.thrust;
    track.emplace_back(in.pose.p_NB.x(), in.pose.p_NB.y());
    in.track_N = track;
    in.waves = &sim.waves();
    in.hud.speed = std::hypot(s.u, s.v);
    if (s.has_path) in.hud.cross_track_error = s.xte;
    in.hud.controller = controller;
    in.hud.case_name = spec.name;
    renderer.draw(in);
    const RgbImage& img = renderer.read_rgb();
    if (enc) enc->push(img);
    if (!opts.frames.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06ld.png", k);
      write_png(opts.frames / name, img, 1);
    }
    if (res.frames == 0) res.first_t = in.t;
    res.last_t = in.t;
    ++res.frames;
    if (opts.progress) opts.progress(res.frames, in.t);
  }
  if (enc) enc->close();
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  res.run = sim.finish();
  return res;
}

}  // namespace usvsim::render
