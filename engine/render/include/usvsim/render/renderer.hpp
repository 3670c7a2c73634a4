// The headless renderer: one GL context, one framebuffer, the scene's meshes.
//
//   Renderer r(opts);
//   r.set_scene(scene);
//   for (int k = 0; k < n; ++k) {
//     sim.advance_to(start + k / fps);
//     r.draw(frame_input);
//     encoder.push(r.read_rgb());
//   }
//
// A Renderer is bound to the thread that created it (its GL context is current there).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "usvsim/render/gl_context.hpp"
#include "usvsim/render/image.hpp"
#include "usvsim/render/scene.hpp"

namespace usvsim::render {

enum class CameraMode { chase, top, fixed };
std::string_view to_string(CameraMode m);
CameraMode parse_camera(std::string_view name);  // "chase", "top", "fixed"; else invalid_argument

struct CameraOptions {
  CameraMode mode = CameraMode::chase;
  double fov_y_deg = 50.0;  // perspective cameras (chase, fixed)
  // chase: eye `chase_distance` behind the vessel along its (smoothed) heading and
  // `chase_height` above the mean water level, looking at a point `chase_look_ahead` ahead of
  // the vessel on the mean water level. Heading smoothing: first-order lag, time constant s.
  double chase_distance = 7.0;
  double chase_height = 3.0;
  double chase_look_ahead = 3.0;
  double chase_heading_tau = 1.5;
  // top: orthographic, north up, east right, `top_half_height` metres from the image centre
  // to its top edge; centred on the vessel, or on top_centre_N with top_fixed_centre.
  double top_half_height = 12.0;
  bool top_fixed_centre = false;
  Eigen::Vector2d top_centre_N = Eigen::Vector2d::Zero();
  // fixed: eye at fixed_eye_N (NED, so z < 0 is above the water) looking at the vessel.
  Eigen::Vector3d fixed_eye_N{-20.0, -20.0, -8.0};
};

// The ocean: `levels` nested square grids of `cells` x `cells` around the camera target, the
// finest with base_spacing, each next one twice as coarse (the finer one cut out of it), then
// haze to the horizon. Defaults: 0.5 m cells over the 16 m around the target, 32 x 32 per
// level, 7 levels: 1 km across. cells: a multiple of 4 in [16, 512]; levels in [1, 12].
struct OceanOptions {
  double base_spacing = 0.5;  // m
  int cells = 32;
  int levels = 7;
};

struct RenderOptions {
  int width = 1280;
  int height = 720;
  Backend backend = Backend::automatic;
  // MSAA samples (0 or 1: none). Off by default: on llvmpipe 4x multisampling triples the
  // cost of a frame.
  int samples = 0;
  CameraOptions camera;
  OceanOptions ocean;
  bool hud = true;
  // Charts (the `full` overlay): a strip chart of the cross-track error and each thruster's
  // thrust / limit over the last `chart_window_s`, bottom left, and a minimap of the path,
  // the track and the vessel, bottom right. The history comes from the frames drawn.
  bool charts = false;
  double chart_window_s = 60.0;
  double jet_length = 0.6;     // m, length of a thruster jet at rated thrust
  float line_width_px = 0.0f;  // path and track lines; 0: height / 300, at least 1.5
};

class Renderer {
 public:
  // Creates the GL context (throws ContextError) and the framebuffer; throws
  // std::invalid_argument for bad options (the message names the field).
  explicit Renderer(const RenderOptions& opts);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Builds the static meshes. Throws std::invalid_argument for a hull with fewer than two
  // sections, an empty section or a quay with fewer than three points.
  void set_scene(const StaticScene& scene);

  // Draws one frame. Throws std::invalid_argument when thrust is neither empty nor one value
  // per thruster, and std::runtime_error on a GL error.
  void draw(const FrameInput& in);

  // Adds the charts' sample of `in` without drawing (the history before the first frame);
  // draw() records its own. Nothing without RenderOptions::charts.
  void record(const FrameInput& in);

  // The last frame as RGB, top row first. The reference stays valid until the next call.
  const RgbImage& read_rgb();

  // Pipelined read-back for video: starts copying the frame just drawn into a pixel buffer
  // object (without waiting for it) and returns the frame drawn before it, or nullptr on the
  // first call. After the last frame, read_rgba_drain() returns the frame still pending (then
  // nullptr). Frames come in the order drawn, as GL reads them: rgba_bytes() bytes of RGBA,
  // bottom row first (Mp4Input::rgba_bottom_up). The pointer stays valid until the next call
  // of draw(), read_rgb(), read_depth(), read_rgba_pipelined() or read_rgba_drain().
  const std::uint8_t* read_rgba_pipelined();
  const std::uint8_t* read_rgba_drain();
  std::size_t rgba_bytes() const;

  // The last frame as read_rgba_pipelined() gives it (GL's RGBA rows, bottom row first),
  // read synchronously straight into dst, rgba_bytes() bytes (else std::invalid_argument):
  // one copy, no pixel buffer object. For video where reads_wait_for_frame(): there a read
  // into a buffer object waits for the frame all the same and the pipelined path only adds
  // the copy out of the buffer (Mp4Encoder::push_rgba_bottom_up takes a fill function).
  void read_rgba_into(std::uint8_t* dst, std::size_t bytes);
  // Whether the context rasterises on the CPU (Mesa's llvmpipe or softpipe): a read, into a
  // buffer object or not, then waits for the frame (llvmpipe rasterises each flush at once).
  bool reads_wait_for_frame() const;

  // The same pipelined read-back converted to YUV 4:2:0 on the GL side (a shader pass): the
  // bytes ffmpeg's rawvideo yuv420p takes (Mp4Input::yuv420p), yuv420p_bytes() = 1.5 bytes a
  // pixel, top row first: the Y plane, then U, then V (ITU-R BT.601, limited range; chroma the
  // mean of each 2 x 2 block). Needs a width divisible by 8 and a height divisible by 4
  // (yuv420p_supported(); else std::invalid_argument). Mixing it with read_rgba_pipelined()
  // drops the frame pending in the other format.
  const std::uint8_t* read_yuv420p_pipelined();
  const std::uint8_t* read_yuv420p_drain();
  std::size_t yuv420p_bytes() const;
  bool yuv420p_supported() const;

  // The last frame's depth buffer (window depth in [0, 1], 1 = nothing drawn but sky), top
  // row first, width * height values.
  std::vector<float> read_depth();

  // Inverse of the last frame's camera: the NED point at pixel coordinates (px, py) (x right,
  // y down, a pixel's centre at +0.5) and window depth. std::nullopt for depth >= 1 (sky).
  std::optional<Eigen::Vector3d> unproject_N(double px, double py, float depth) const;
  // The last frame's camera: pixel coordinates (x right, y down) of a NED point and its window
  // depth; std::nullopt behind the camera.
  std::optional<Eigen::Vector3d> project_N(const Eigen::Vector3d& p_N) const;

  // The spacing of the ocean grid (m) at the horizontal point p_N in the last frame (the
  // finest level there; the next coarser one in a level's outermost ring of cells, whose
  // border it shares), or NaN outside the ocean grid. The drawn surface is linear
  // between grid vertices, so its height error is about h^2/4 times the surface curvature.
  double ocean_spacing_at(const Eigen::Vector2d& p_N) const;

  const RenderOptions& options() const { return opts_; }
  const GlContext& context() const;

 private:
  struct Impl;
  RenderOptions opts_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace usvsim::render
