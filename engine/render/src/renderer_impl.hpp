// The renderer's internals, shared by its source files (internal header):
//   renderer.cpp    options, setup, set_scene, draw() in order, camera queries
//   gl_program.cpp  shader programs, dynamic buffers, MSAA resolve
//   ocean.cpp       the clipmap ocean: levels, holes, seams, heights and slopes, drawing
//   scene_draw.cpp  path and track, hull, fittings, quays, sky, thruster jets
//   overlay.cpp     HUD text, strip chart, minimap
//   readback.cpp    RGB, depth, pipelined RGBA and YUV 4:2:0 read-back
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gl_api.hpp"
#include "usvsim/hydro/waves.hpp"
#include "usvsim/render/camera.hpp"
#include "usvsim/render/renderer.hpp"

namespace usvsim::render {

inline constexpr float kPathColour[3] = {1.0f, 0.82f, 0.10f};
inline constexpr float kTrackColour[3] = {1.0f, 0.28f, 0.25f};
inline constexpr float kHullColour[3] = {0.95f, 0.45f, 0.12f};      // deck
inline constexpr float kTopsidesColour[3] = {0.80f, 0.82f, 0.84f};  // waterline to deck
inline constexpr float kBottomColour[3] = {0.50f, 0.10f, 0.10f};    // antifouling below z_B = 0
inline constexpr float kQuayColour[3] = {0.62f, 0.60f, 0.56f};
inline constexpr float kJetColour[3] = {0.35f, 0.95f, 1.0f};
// Fittings by Fitting::Kind: superstructure, mast, antenna, pod.
inline constexpr float kFittingColour[4][3] = {
    {0.86f, 0.87f, 0.88f}, {0.25f, 0.26f, 0.28f}, {0.97f, 0.97f, 0.95f}, {0.18f, 0.19f, 0.20f}};

GLuint build_program(const GlApi& gl, const char* name, const char* vs, const char* gs,
                     const char* fs, bool common_fs);

// Uniform locations of one program (-1 where a program lacks one; glUniform ignores -1).
struct Program {
  GLuint id = 0;
  GLint vp = -1, inv_vp = -1, eye_pos = -1, sun = -1, eye = -1, view_dir = -1, ortho = -1, fog = -1;
  GLint origin = -1, spacing = -1, nx = -1, use_xy = -1, model = -1, colour = -1, colour_below = -1,
        split_z = -1, viewport = -1, width = -1, font = -1, min_light = -1, deck_z = -1,
        colour_deck = -1, pattern = -1, source = -1, size = -1;
  void locate(const GlApi& gl);
};

inline constexpr int kOceanBlock = 4;  // cells a side of the ocean's culling blocks

struct OceanLevel {
  double spacing = 1.0;
  int cells = 0;
  int n = 0;  // vertices per side
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei index_count = 0;
  std::vector<float> eta;    // (n + 2)^2: one extra ring for central differences
  std::vector<float> verts;  // n^2 * (eta, eta_x, eta_y)
  std::vector<std::uint32_t> indices;
  // The seam (levels > 0): the ring of this level's cells around the finer level, drawn as a
  // strip that joins the finer level's border vertices (every one, at its spacing) to this
  // level's vertices one cell further out, with the very same positions and heights: no
  // T-junctions, so no sub-pixel cracks along the seam. (eta, eta_x, eta_y, x, y) per vertex.
  GLuint seam_vao = 0, seam_vbo = 0;
  std::vector<float> seam;
  double x0 = 0.0, y0 = 0.0;
  int hole_i = -1, hole_j = -1;  // cell index of the finer level's region (-1: none yet)
  int hole = 0;                  // its size in cells (0: none, the finest level)
  // Blocks of kOceanBlock x kOceanBlock cells, row by row: whether the block can be in view
  // (draw_ocean); the index buffer holds the triangles of those, outside the hole.
  std::vector<char> shown;
  bool indexed = false;   // the index buffer matches hole_i, hole_j, hole and shown
  bool analytic = false;  // the last fill took the analytic slopes (see fill_level)
};

// A growable dynamic vertex buffer (orphaned and re-allocated only when it must grow).
struct DynBuffer {
  GLuint vao = 0, vbo = 0;
  std::size_t capacity = 0;  // bytes
};

// What every program of one frame shares (set by use()).
struct FrameUniforms {
  Eigen::Matrix4f vp = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f inv_vp = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();  // the vessel's body -> NED
  Eigen::Vector3f sun = Eigen::Vector3f::Zero(), eye = Eigen::Vector3f::Zero(),
                  fwd = Eigen::Vector3f::UnitX();
  int ortho = 0;
  float fog = 0.0f;
};

struct Renderer::Impl {
  std::unique_ptr<GlContext> ctx;
  const GlApi* gl = nullptr;
  RenderOptions opts;
  int w = 0, h = 0, samples = 0;
  GLuint fbo_ms = 0, rb_ms_colour = 0, rb_ms_depth = 0;
  GLuint fbo = 0, tex_colour = 0, rb_depth = 0;  // the colour is a texture (the YUV pass reads it)
  bool resolved = true;
  bool drawn = false;

  Program sky, ocean, lit, line, hud, yuv;
  GLuint empty_vao = 0;
  std::vector<OceanLevel> levels;           // finest first
  std::vector<hydro::WaveSample> wave_row;  // one row of analytic samples (fill_level)
  double wave_k_max = 0.0;                  // rad/m, the frame's shortest wave (draw_ocean)
  // The frame's drawn heights (eta, m, over every level's vertices) and whether the ocean was
  // drawn this frame: what sky_first_row() needs.
  float drawn_eta_lo = 0.0f, drawn_eta_hi = 0.0f;
  bool ocean_drawn = false;
  GLuint hull_vao = 0, hull_vbo = 0, hull_ibo = 0;
  GLsizei hull_count = 0;
  float hull_deck_z = 0.0f;  // body z of the hull's highest point (z down)
  GLuint quay_vao = 0, quay_vbo = 0, quay_ibo = 0;
  GLsizei quay_count = 0;
  GLuint fit_vao = 0, fit_vbo = 0, fit_ibo = 0;
  GLsizei fit_count = 0;
  GLsizei fit_first[5] = {0, 0, 0, 0, 0};  // index range of each Fitting::Kind
  DynBuffer path, track, jets, hud_buf;
  GLsizei path_count = 0;
  std::vector<Eigen::Vector2d> path_pts;  // the path, at most 1 m between points
  GLuint font_tex = 0;
  std::vector<float> scratch;  // reused for dynamic uploads
  std::vector<ThrusterVisual> thrusters;
  // Chart history: a ring of samples at least kChartStep apart (so any fps fits the window).
  struct ChartSample {
    double t = 0.0;
    float xte = 0.0f;
    float thrust[3] = {0.0f, 0.0f, 0.0f};  // thrust / limit, first three thrusters
  };
  static constexpr std::size_t kChartCap = 2048;
  std::vector<ChartSample> chart = std::vector<ChartSample>(kChartCap);
  std::size_t chart_head = 0, chart_n = 0;
  Eigen::AlignedBox2d path_box;

  CameraRig rig;
  CameraView view;
  FrameUniforms fu;
  Eigen::Matrix4d inv_vp = Eigen::Matrix4d::Identity();
  RgbImage rgb;
  std::vector<std::uint8_t> rgba;
  // Pipelined read-back: two pixel buffer objects, the frame just drawn read into one while
  // the other (the frame before) is mapped for the caller. pbo_yuv: what they hold (and are
  // sized for), RGBA or YUV 4:2:0; switching drops a pending frame.
  GLuint pbo[2] = {0, 0};
  bool pbo_yuv = false;
  int pbo_next = 0;                 // the one the next read-back goes into
  bool pbo_pending = false;         // the other one holds a frame not yet returned
  int pbo_mapped = -1;              // the one mapped for the caller, or -1
  GLuint fbo_yuv = 0, tex_yuv = 0;  // the YUV pass' target: w/4 x 3h/2 RGBA8 (made on demand)

  explicit Impl(const RenderOptions& o) : opts(o), rig(o.camera) {}

  // gl_program.cpp
  void use(const Program& p) const;  // binds p and sets the frame's shared uniforms
  void upload(DynBuffer& b, const void* data, std::size_t bytes) const;
  void make_dyn(DynBuffer& b, std::initializer_list<std::pair<int, int>> attribs, int stride);
  void make_framebuffers();
  void make_programs();
  void resolve();

  // ocean.cpp
  void make_level(OceanLevel& lv, double spacing, int cells);
  void set_hole(OceanLevel& lv, int hi, int hj, int hole);
  void set_shown(OceanLevel& lv);
  void set_indices(OceanLevel& lv);
  void fill_level(OceanLevel& lv, const FrameInput& in, const OceanLevel* parent);
  void fill_seam(OceanLevel& lv, const OceanLevel& child);
  void draw_ocean(const FrameInput& in);

  // scene_draw.cpp
  void draw_lines(const FrameInput& in);
  void draw_objects();
  double hidden_below_z() const;  // NED z below which the ocean hides its square
  int sky_first_row() const;      // rows below it are the ocean's for certain
  void draw_sky();
  void draw_jets(const FrameInput& in);

  // overlay.cpp
  void record(const FrameInput& in, double window);
  void draw_overlay(const FrameInput& in);
  void overlay_text(const char* str, std::size_t len, float x, float y, int s);
  void overlay_hud(const FrameInput& in, int s);
  void overlay_chart(const FrameInput& in, int s);
  void overlay_minimap(const FrameInput& in, int s);

  // readback.cpp
  std::size_t rgba_bytes() const {
    return 4 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  }
  std::size_t yuv_bytes() const { return rgba_bytes() * 3 / 8; }
  bool yuv_supported() const { return w % 8 == 0 && h % 4 == 0; }
  void unmap();
  const std::uint8_t* map(int i);  // maps the frame in pbo[i] (waits for its read-back)
  const std::uint8_t* read_pipelined(bool yuv);
  const std::uint8_t* drain(bool yuv);
  void draw_yuv();  // the colour buffer to YUV 4:2:0 in fbo_yuv
};

}  // namespace usvsim::render
