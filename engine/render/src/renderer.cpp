#include "usvsim/render/renderer.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>

#include <span>
#include "renderer_impl.hpp"
#include "usvsim/hydro/fields.hpp"
#include "usvsim/render/font.hpp"
#include "usvsim/render/frames.hpp"
#include "usvsim/render/mesh.hpp"

namespace usvsim::render {

namespace {
constexpr hydro::EnumName<CameraMode> kCameraModeNames[] = {
    {CameraMode::chase, "chase"}, {CameraMode::top, "top"}, {CameraMode::fixed, "fixed"}};
}  // namespace

// Found by argument-dependent lookup (usvsim/hydro/fields.hpp).
constexpr std::span<const hydro::EnumName<CameraMode>> enum_names(CameraMode) {
  return kCameraModeNames;
}

std::string_view to_string(CameraMode m) { return hydro::enum_name(m); }

CameraMode parse_camera(std::string_view name) {
  if (const auto m = hydro::parse_enum_name<CameraMode>(name)) return *m;
  throw std::invalid_argument("unknown camera '" + std::string(name) + "' (expected " +
                              hydro::enum_choices<CameraMode>(", ") + ")");
}

namespace {

// Sun: azimuth 150 deg (from north, clockwise), elevation 35 deg.
Eigen::Vector3d sun_direction_N() {
  const double az = 150.0 * std::numbers::pi / 180.0, el = 35.0 * std::numbers::pi / 180.0;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), -std::sin(el)};
}

void validate(const RenderOptions& opts) {
  auto bad = [](const std::string& what) {
    throw std::invalid_argument("render options: " + what);
  };
  if (opts.width < 16 || opts.height < 16)
    bad("size " + std::to_string(opts.width) + "x" + std::to_string(opts.height) +
        " is too small (at least 16x16)");
  if (opts.samples < 0 || opts.samples > 16) bad("samples must be 0..16");
  const OceanOptions& oc = opts.ocean;
  if (!(oc.base_spacing > 0.0) || oc.base_spacing > 100.0)
    bad("ocean.base_spacing must be in (0, 100] m");
  if (oc.cells < 16 || oc.cells > 512 || oc.cells % 4 != 0)
    bad("ocean.cells must be a multiple of 4 in [16, 512]");
  if (oc.levels < 1 || oc.levels > 12) bad("ocean.levels must be in [1, 12]");
  if (!(opts.camera.fov_y_deg > 1.0 && opts.camera.fov_y_deg < 170.0))
    bad("camera fov_y_deg must be in (1, 170)");
  if (!(opts.camera.top_half_height > 0.0)) bad("camera top_half_height must be > 0");
}

void upload_mesh(const GlApi& gl, const Mesh& m, GLuint& vao, GLuint& vbo, GLuint& ibo,
                 GLsizei& count) {
  if (vao == 0) {
    gl.GenVertexArrays(1, &vao);
    gl.GenBuffers(1, &vbo);
    gl.GenBuffers(1, &ibo);
  }
  gl.BindVertexArray(vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
  gl.BufferData(GL_ARRAY_BUFFER,
                static_cast<GLsizeiptr>(m.positions.size() * sizeof(Eigen::Vector3f)),
                m.positions.data(), GL_STATIC_DRAW);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)), m.indices.data(),
                GL_STATIC_DRAW);
  gl.BindVertexArray(0);
  count = static_cast<GLsizei>(m.indices.size());
}

// The fittings' boxes, grouped by kind (first[k] .. first[k + 1]: the index range of kind k).
Mesh fittings_mesh(const std::vector<Fitting>& fittings, GLsizei first[5]) {
  Mesh out;
  for (int kind = 0; kind < 4; ++kind) {
    first[kind] = static_cast<GLsizei>(out.indices.size());
    for (std::size_t i = 0; i < fittings.size(); ++i) {
      const Fitting& f = fittings[i];
      if (static_cast<int>(f.kind) != kind) continue;
      if (!f.centre_B.allFinite() || !(f.half_extent_B.minCoeff() > 0.0) ||
          !f.half_extent_B.allFinite())
        throw std::invalid_argument("fitting " + std::to_string(i) +
                                    ": centre must be finite and half extents > 0");
      append_box(out, f.centre_B, f.half_extent_B);
    }
  }
  first[4] = static_cast<GLsizei>(out.indices.size());
  return out;
}

Mesh quays_mesh(const std::vector<QuayVisual>& quays) {
  Mesh all;
  for (std::size_t i = 0; i < quays.size(); ++i) {
    Mesh q;
    try {
      q = build_quay_mesh(quays[i]);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("quay " + std::to_string(i) + ": " + e.what());
    }
    const auto base = static_cast<std::uint32_t>(all.positions.size());
    all.positions.insert(all.positions.end(), q.positions.begin(), q.positions.end());
    for (std::uint32_t k : q.indices) all.indices.push_back(base + k);
  }
  return all;
}

// The path, densified (at most 1 m between points) so that it can follow the waves.
std::vector<Eigen::Vector2d> densified_path(const std::vector<Eigen::Vector2d>& path_N) {
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < path_N.size(); ++i) {
    const Eigen::Vector2d& p = path_N[i];
    if (!p.allFinite())
      throw std::invalid_argument("path point " + std::to_string(i) + " is not finite");
    if (i > 0) {
      const Eigen::Vector2d& q = path_N[i - 1];
      const int n = static_cast<int>(std::ceil((p - q).norm() / 1.0));
      for (int k = 1; k < n; ++k) out.push_back(q + (p - q) * (static_cast<double>(k) / n));
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace

Renderer::Renderer(const RenderOptions& opts) : opts_(opts) {
  validate(opts);
  impl_ = std::make_unique<Impl>(opts);
  Impl& d = *impl_;
  d.ctx = GlContext::create(opts.backend, opts.width, opts.height);
  d.gl = &d.ctx->gl();
  const GlApi& gl = *d.gl;
  d.w = opts.width;
  d.h = opts.height;
  GLint max_rb = 0, max_samples = 0, max_vp[2] = {0, 0};
  gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
  gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, max_vp);
  const std::string who = std::string(to_string(d.ctx->backend()));
  if (d.w > max_rb || d.h > max_rb || d.w > max_vp[0] || d.h > max_vp[1])
    throw ContextError(who + ": frame size " + std::to_string(d.w) + "x" + std::to_string(d.h) +
                       " exceeds the implementation's limit (" + std::to_string(max_rb) + ")");
  d.samples = opts.samples > 1 ? std::min(opts.samples, static_cast<int>(max_samples)) : 0;
  d.make_framebuffers();
  d.make_programs();

  const OceanOptions& oc = opts.ocean;
  d.levels.resize(static_cast<std::size_t>(oc.levels));
  for (int l = 0; l < oc.levels; ++l)
    d.make_level(d.levels[static_cast<std::size_t>(l)], oc.base_spacing * std::ldexp(1.0, l),
                 oc.cells);

  d.make_dyn(d.path, {{3, 0}}, 3 * sizeof(float));
  d.make_dyn(d.track, {{3, 0}}, 3 * sizeof(float));
  d.make_dyn(d.jets, {{3, 0}}, 3 * sizeof(float));
  d.make_dyn(d.hud_buf, {{4, 0}, {4, 0}}, 8 * sizeof(float));

  const std::vector<std::uint8_t> atlas = font::atlas();
  gl.GenTextures(1, &d.font_tex);
  gl.BindTexture(GL_TEXTURE_2D, d.font_tex);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, font::kAtlasW, font::kAtlasH, 0, GL_RED, GL_UNSIGNED_BYTE,
                atlas.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

  d.rgb = RgbImage(d.w, d.h);
  d.rgba.resize(4 * static_cast<std::size_t>(d.w) * static_cast<std::size_t>(d.h));
  gl.check("renderer setup");
}

Renderer::~Renderer() {
  if (!impl_ || !impl_->ctx) return;
  // Deleting the context frees its objects; make sure it is the current one first.
  try {
    impl_->ctx->make_current();
  } catch (...) {
  }
}

const GlContext& Renderer::context() const { return *impl_->ctx; }

void Renderer::set_scene(const StaticScene& scene) {
  Impl& d = *impl_;
  const GlApi& gl = *d.gl;
  const Mesh quays = quays_mesh(scene.quays);
  Mesh hull;
  if (!scene.vessel.hull.empty()) hull = build_hull_mesh(scene.vessel.hull);
  for (std::size_t i = 0; i < scene.vessel.thrusters.size(); ++i) {
    const auto& t = scene.vessel.thrusters[i];
    if (!(t.max_forward > 0.0) || !(t.max_reverse > 0.0) || !(t.dir_B.norm() > 1e-9))
      throw std::invalid_argument("thruster " + std::to_string(i) +
                                  ": max_forward, max_reverse must be > 0 and dir_B non-zero");
  }
  const Mesh fittings = fittings_mesh(scene.vessel.fittings, d.fit_first);
  d.path_pts = densified_path(scene.path_N);
  d.thrusters = scene.vessel.thrusters;
  upload_mesh(gl, hull, d.hull_vao, d.hull_vbo, d.hull_ibo, d.hull_count);
  d.hull_deck_z = 0.0f;
  for (const auto& p : hull.positions) d.hull_deck_z = std::min(d.hull_deck_z, p.z());
  upload_mesh(gl, fittings, d.fit_vao, d.fit_vbo, d.fit_ibo, d.fit_count);
  upload_mesh(gl, quays, d.quay_vao, d.quay_vbo, d.quay_ibo, d.quay_count);
  d.path_count = static_cast<GLsizei>(d.path_pts.size());
  d.path_box.setEmpty();
  for (const auto& p : d.path_pts) d.path_box.extend(p);
  d.chart_n = 0;
  gl.check("set_scene");
}

// One frame: the ocean, the path and track on it, the hull, fittings and quays, the sky where
// nothing else was drawn, the thruster jets, the overlays.
void Renderer::draw(const FrameInput& in) {
  Impl& d = *impl_;
  const GlApi& gl = *d.gl;
  d.unmap();
  if (!in.thrust.empty() && in.thrust.size() != d.thrusters.size())
    throw std::invalid_argument("FrameInput.thrust has " + std::to_string(in.thrust.size()) +
                                " values, the scene " + std::to_string(d.thrusters.size()) +
                                " thrusters");
  const VesselPose& pose = in.pose;
  for (double x : {pose.p_NB.x(), pose.p_NB.y(), pose.p_NB.z(), pose.roll, pose.pitch, pose.yaw}) {
    if (!std::isfinite(x)) throw std::invalid_argument("FrameInput.pose is not finite");
  }

  const double aspect = static_cast<double>(d.w) / static_cast<double>(d.h);
  d.view = d.rig.update(pose, in.t, aspect);
  d.inv_vp = d.view.view_proj.inverse();
  FrameUniforms& fu = d.fu;
  fu.vp = d.view.view_proj.cast<float>();
  fu.inv_vp = d.inv_vp.cast<float>();
  fu.sun = sun_direction_N().cast<float>();
  fu.eye = d.view.eye_N.cast<float>();
  fu.fwd = d.view.forward_N().cast<float>();
  fu.ortho = d.view.orthographic ? 1 : 0;
  const double ocean_half = 0.5 * d.levels.back().cells * d.levels.back().spacing;
  fu.fog = static_cast<float>(fu.ortho != 0 ? 0.0 : 0.45 * ocean_half);
  Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
  model.block<3, 3>(0, 0) = rotation_ned_from_body(pose.roll, pose.pitch, pose.yaw);
  model.block<3, 1>(0, 3) = pose.p_NB;
  fu.model = model.cast<float>();

  gl.BindFramebuffer(GL_FRAMEBUFFER, d.fbo_ms != 0 ? d.fbo_ms : d.fbo);
  gl.Viewport(0, 0, d.w, d.h);
  gl.ClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  gl.ClearDepth(1.0);
  gl.DepthMask(GL_TRUE);
  gl.Clear(GL_DEPTH_BUFFER_BIT);  // every pixel gets a colour: the scene, then the sky
  gl.Disable(GL_BLEND);
  gl.Disable(GL_CULL_FACE);
  d.ocean_drawn = false;
  d.draw_ocean(in);
  d.draw_lines(in);
  d.draw_objects();
  d.draw_sky();
  d.draw_jets(in);
  d.draw_overlay(in);
  gl.BindVertexArray(0);
  gl.check("Renderer::draw");
  d.resolved = d.fbo_ms == 0;
  d.drawn = true;
}

std::optional<Eigen::Vector3d> Renderer::unproject_N(double px, double py, float depth) const {
  const Impl& d = *impl_;
  if (!(depth < 1.0f) || !(depth >= 0.0f)) return std::nullopt;
  const Eigen::Vector4d ndc(2.0 * px / d.w - 1.0, 1.0 - 2.0 * py / d.h,
                            2.0 * static_cast<double>(depth) - 1.0, 1.0);
  const Eigen::Vector4d p = d.inv_vp * ndc;
  if (std::abs(p.w()) < 1e-300) return std::nullopt;
  return Eigen::Vector3d(p.head<3>() / p.w());
}

std::optional<Eigen::Vector3d> Renderer::project_N(const Eigen::Vector3d& p_N) const {
  const Impl& d = *impl_;
  const Eigen::Vector4d c = d.view.view_proj * Eigen::Vector4d(p_N.x(), p_N.y(), p_N.z(), 1.0);
  if (!(c.w() > 1e-12)) return std::nullopt;
  const Eigen::Vector3d ndc = c.head<3>() / c.w();
  return Eigen::Vector3d((ndc.x() + 1.0) * 0.5 * d.w, (1.0 - ndc.y()) * 0.5 * d.h,
                         0.5 * (ndc.z() + 1.0));
}

}  // namespace usvsim::render
