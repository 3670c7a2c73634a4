// The scene proper: path and track on the water, hull, fittings and quays, the sky, jets.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "renderer_impl.hpp"

namespace usvsim::render {

namespace {

// Appends the triangles of an arrow from `from` along `dir` (length len) in model frame.
void append_arrow(std::vector<float>& out, const Eigen::Vector3d& from, const Eigen::Vector3d& dir,
                  double len) {
  const Eigen::Vector3d a = dir.normalized();
  const Eigen::Vector3d u = a.unitOrthogonal();
  const Eigen::Vector3d v = a.cross(u);
  const double shaft = 0.02 + 0.03 * len, head = 2.5 * shaft;
  const double l_shaft = 0.65 * len;
  auto put = [&](const Eigen::Vector3d& p) {
    out.insert(out.end(),
               {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
  };
  const Eigen::Vector3d corner[4] = {u + v, -u + v, -u - v, u - v};
  const Eigen::Vector3d tip = from + len * a;
  const Eigen::Vector3d mid = from + l_shaft * a;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d p0 = from + shaft * corner[k], p1 = from + shaft * corner[(k + 1) % 4];
    const Eigen::Vector3d q0 = mid + shaft * corner[k], q1 = mid + shaft * corner[(k + 1) % 4];
    put(p0);
    put(p1);
    put(q1);
    put(p0);
    put(q1);
    put(q0);
    const Eigen::Vector3d h0 = mid + head * corner[k], h1 = mid + head * corner[(k + 1) % 4];
    put(h0);
    put(h1);
    put(tip);
    put(mid);
    put(h1);
    put(h0);
  }
}

}  // namespace

void Renderer::Impl::draw_lines(const FrameInput& in) {
  const GlApi& g = *gl;
  // 3. Path and track over the water: always drawn over the sea (depth test ALWAYS) but
  // writing their depth (the mean water level), so the hull and quays drawn next cover them
  // where they are in front, and the sky does not.
  g.Enable(GL_DEPTH_TEST);
  g.DepthFunc(GL_ALWAYS);
  use(line);
  const float lw = w > 0 && opts.line_width_px > 0.0f
                       ? opts.line_width_px
                       : std::max(1.5f, static_cast<float>(h) / 300.0f);
  g.Uniform2f(line.viewport, static_cast<float>(w), static_cast<float>(h));
  g.Uniform1f(line.width, lw);
  // The lines lie 3 cm above the water surface (so that a vessel in a trough does not sit
  // under a line at the mean level).
  auto put_on_water = [&](const Eigen::Vector2d& p) {
    float eta = 0.0f;
    if (in.heights != nullptr && *in.heights)
      (*in.heights)(p.x(), p.y(), 1.0, 1.0, 1, 1, in.t, &eta);
    else if (in.waves != nullptr && !in.waves->empty())
      eta = static_cast<float>(in.waves->elevation(p.x(), p.y(), in.t));
    if (!std::isfinite(eta)) eta = 0.0f;
    scratch.insert(scratch.end(),
                   {static_cast<float>(p.x()), static_cast<float>(p.y()), -eta - 0.03f});
  };
  if (path_count >= 2) {
    scratch.clear();
    for (const auto& p : path_pts) put_on_water(p);
    upload(path, scratch.data(), scratch.size() * sizeof(float));
    g.Uniform3f(line.colour, kPathColour[0], kPathColour[1], kPathColour[2]);
    g.BindVertexArray(path.vao);
    g.DrawArrays(GL_LINE_STRIP, 0, path_count);
  }
  if (in.track_N.size() >= 2) {
    // Thinned to points 0.25 m apart (and the last one): the track comes at the frame rate.
    scratch.clear();
    Eigen::Vector2d last = in.track_N.front();
    put_on_water(last);
    for (std::size_t i = 1; i < in.track_N.size(); ++i) {
      const Eigen::Vector2d& p = in.track_N[i];
      if (!p.allFinite()) continue;
      if ((p - last).squaredNorm() >= 0.0625 || i + 1 == in.track_N.size()) {
        put_on_water(p);
        last = p;
      }
    }
    upload(track, scratch.data(), scratch.size() * sizeof(float));
    g.Uniform3f(line.colour, kTrackColour[0], kTrackColour[1], kTrackColour[2]);
    g.BindVertexArray(track.vao);
    g.DrawArrays(GL_LINE_STRIP, 0, static_cast<GLsizei>(scratch.size() / 3));
  }
}

void Renderer::Impl::draw_objects() {
  const GlApi& g = *gl;
  // 4. Hull and quays.
  g.Enable(GL_DEPTH_TEST);
  g.DepthFunc(GL_LESS);
  use(lit);
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  g.Uniform1f(lit.min_light, 0.0f);
  g.Uniform1i(lit.pattern, 0);
  g.Uniform1f(lit.deck_z, -1e30f);  // only the hull has a deck
  if (hull_count > 0) {
    g.UniformMatrix4fv(lit.model, 1, GL_FALSE, fu.model.data());
    g.Uniform3f(lit.colour, kTopsidesColour[0], kTopsidesColour[1], kTopsidesColour[2]);
    g.Uniform3f(lit.colour_deck, kHullColour[0], kHullColour[1], kHullColour[2]);
    g.Uniform1f(lit.deck_z, hull_deck_z + 0.01f);  // the deck and a 1 cm sheer strake
    g.Uniform3f(lit.colour_below, kBottomColour[0], kBottomColour[1], kBottomColour[2]);
    g.Uniform1f(lit.split_z, 0.0f);
    g.BindVertexArray(hull_vao);
    g.DrawElements(GL_TRIANGLES, hull_count, GL_UNSIGNED_INT, nullptr);
    g.Uniform1f(lit.deck_z, -1e30f);
  }
  if (fit_count > 0) {
    g.UniformMatrix4fv(lit.model, 1, GL_FALSE, fu.model.data());
    g.Uniform1f(lit.split_z, 1e30f);
    g.BindVertexArray(fit_vao);
    for (int kind = 0; kind < 4; ++kind) {
      const GLsizei n = fit_first[kind + 1] - fit_first[kind];
      if (n == 0) continue;
      const float* c = kFittingColour[kind];
      g.Uniform3f(lit.colour, c[0], c[1], c[2]);
      g.DrawElements(GL_TRIANGLES, n, GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(static_cast<std::uintptr_t>(
                         fit_first[kind] * static_cast<GLsizei>(sizeof(std::uint32_t)))));
    }
  }
  if (quay_count > 0) {
    g.UniformMatrix4fv(lit.model, 1, GL_FALSE, identity.data());
    g.Uniform3f(lit.colour, kQuayColour[0], kQuayColour[1], kQuayColour[2]);
    g.Uniform3f(lit.colour_below, kQuayColour[0] * 0.6f, kQuayColour[1] * 0.6f,
                kQuayColour[2] * 0.55f);
    g.Uniform1f(lit.split_z, 0.0f);
    g.Uniform1i(lit.pattern, 1);  // concrete blocks on the walls, slabs on the top
    g.BindVertexArray(quay_vao);
    g.DrawElements(GL_TRIANGLES, quay_count, GL_UNSIGNED_INT, nullptr);
    g.Uniform1i(lit.pattern, 0);
  }
}

// Where the ocean hides everything: a ray from the near plane to a point Q below the lowest
// drawn trough (z_N > -eta_lo), both inside the ocean's outer square, crosses the drawn
// surface (a continuous height field over the square, linear between vertices within
// [eta_lo, eta_hi]) before Q if the near plane's corners lie inside the square and above the
// highest crest: the ocean covers Q. Returns that z_N = -eta_lo, or 1e30 where this cannot be
// shown.
double Renderer::Impl::hidden_below_z() const {
  if (!ocean_drawn) return 1e30;
  const OceanLevel& outer = levels.back();
  const double ext = outer.cells * outer.spacing, margin = 1e-3 * ext;
  for (double x : {-1.0, 1.0}) {
    for (double y : {-1.0, 1.0}) {
      const Eigen::Vector4d c = inv_vp * Eigen::Vector4d(x, y, -1.0, 1.0);
      const Eigen::Vector3d n = c.head<3>() / c.w();
      if (!n.allFinite() ||
          !(n.x() > outer.x0 + margin && n.x() < outer.x0 + ext - margin &&
            n.y() > outer.y0 + margin && n.y() < outer.y0 + ext - margin) ||
          !(n.z() < -static_cast<double>(drawn_eta_hi) - 1e-3))
        return 1e30;
    }
  }
  return -static_cast<double>(drawn_eta_lo);
}

// The sky is drawn last, where the depth is still 1; on llvmpipe even a pixel it fails there
// costs the depth test of its block, and most of the frame is ocean. The rows below the one
// returned are the ocean's for certain, so the sky's draw is scissored to the rows above: a
// pixel whose ray from the near plane reaches z_N = hidden_below_z() at a point P inside the
// ocean's outer square, in front of the far plane, is the ocean's. Those pixels form a convex
// region (the square on that plane, seen in perspective), so the rows whose two ends are
// covered are. Returns 0 (all rows) where this cannot be shown.
int Renderer::Impl::sky_first_row() const {
  const double z_lo = hidden_below_z();
  if (!(z_lo < 1e30)) return 0;
  const OceanLevel& outer = levels.back();
  const double ext = outer.cells * outer.spacing, margin = 1e-3 * ext;
  auto at = [&](double x, double y, double z) {
    const Eigen::Vector4d p = inv_vp * Eigen::Vector4d(x, y, z, 1.0);
    return Eigen::Vector3d(p.head<3>() / p.w());
  };
  auto inside = [&](const Eigen::Vector3d& p) {
    return p.x() > outer.x0 + margin && p.x() < outer.x0 + ext - margin &&
           p.y() > outer.y0 + margin && p.y() < outer.y0 + ext - margin;
  };
  auto covered = [&](double x, double y) {
    const Eigen::Vector3d n = at(x, y, -1.0), f = at(x, y, 1.0);
    if (!n.allFinite() || !f.allFinite() || !(f.z() > z_lo)) return false;
    return inside(n + (z_lo - n.z()) / (f.z() - n.z()) * (f - n));  // P, before the far plane
  };
  double lo = 1.0;  // NDC y below which both ends of a row are covered
  for (double x : {-1.0, 1.0}) {
    if (!covered(x, -1.0)) return 0;
    double a = -1.0, b = 1.0;  // covered at a; b: the top or not covered
    if (covered(x, 1.0)) a = 1.0;
    for (int k = 0; k < 24 && a < b; ++k) {
      const double m = 0.5 * (a + b);
      (covered(x, m) ? a : b) = m;
    }
    lo = std::min(lo, a);
  }
  // Rows whose centres lie below lo, less two for rounding.
  return std::clamp(static_cast<int>(std::floor(0.5 * (lo + 1.0) * h - 0.5)) - 2, 0, h);
}

void Renderer::Impl::draw_sky() {
  const GlApi& g = *gl;
  // 5. Sky where nothing else was drawn (depth still 1).
  const int row = sky_first_row();
  if (row >= h) return;
  if (row > 0) {
    g.Enable(GL_SCISSOR_TEST);
    g.Scissor(0, row, w, h - row);
  }
  g.Enable(GL_DEPTH_TEST);
  g.DepthFunc(GL_LEQUAL);
  g.DepthMask(GL_FALSE);
  use(sky);
  g.UniformMatrix4fv(sky.inv_vp, 1, GL_FALSE, fu.inv_vp.data());
  g.Uniform3f(sky.eye_pos, fu.eye.x(), fu.eye.y(), fu.eye.z());
  g.BindVertexArray(empty_vao);
  g.DrawArrays(GL_TRIANGLES, 0, 3);
  g.DepthMask(GL_TRUE);
  g.DepthFunc(GL_LESS);
  g.Disable(GL_SCISSOR_TEST);
}

void Renderer::Impl::draw_jets(const FrameInput& in) {
  const GlApi& g = *gl;
  // 6. Thruster jets (on top: they are usually under water).
  scratch.clear();
  for (std::size_t i = 0; i < in.thrust.size(); ++i) {
    const ThrusterVisual& tv = thrusters[i];
    const double t = in.thrust[i];
    if (!std::isfinite(t) || t == 0.0) continue;
    const double frac = std::min(1.5, std::abs(t) / (t > 0.0 ? tv.max_forward : tv.max_reverse));
    const double len = opts.jet_length * frac;
    if (len < 1e-3) continue;
    append_arrow(scratch, tv.p_B, (t > 0.0 ? -1.0 : 1.0) * tv.dir_B, len);
  }
  if (!scratch.empty()) {
    g.Disable(GL_DEPTH_TEST);
    upload(jets, scratch.data(), scratch.size() * sizeof(float));
    g.UseProgram(lit.id);
    g.UniformMatrix4fv(lit.model, 1, GL_FALSE, fu.model.data());
    g.Uniform3f(lit.colour, kJetColour[0], kJetColour[1], kJetColour[2]);
    g.Uniform1f(lit.split_z, 1e30f);
    g.Uniform1f(lit.min_light, 0.8f);  // indicators: bright whatever the sun
    g.BindVertexArray(jets.vao);
    g.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(scratch.size() / 3));
  }
}

}  // namespace usvsim::render
