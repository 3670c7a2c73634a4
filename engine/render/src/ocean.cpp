// The ocean: nested square grids around the camera's target, filled every frame from the wave
// field (heights, and slopes for the normals), zipped together by seam strips.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "renderer_impl.hpp"

namespace usvsim::render {

void Renderer::Impl::make_level(OceanLevel& lv, double spacing, int cells) {
  lv.spacing = spacing;
  lv.cells = cells;
  lv.n = cells + 1;
  const auto n = static_cast<std::size_t>(lv.n);
  lv.eta.assign((n + 2) * (n + 2), 0.0f);
  lv.verts.assign(3 * n * n, 0.0f);
  if (wave_row.size() < n) wave_row.resize(n);
  gl->GenVertexArrays(1, &lv.vao);
  gl->GenBuffers(1, &lv.vbo);
  gl->GenBuffers(1, &lv.ibo);
  gl->BindVertexArray(lv.vao);
  gl->BindBuffer(GL_ARRAY_BUFFER, lv.vbo);
  gl->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lv.verts.size() * sizeof(float)),
                 lv.verts.data(), GL_STREAM_DRAW);
  gl->EnableVertexAttribArray(0);
  gl->VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, lv.ibo);
  gl->GenVertexArrays(1, &lv.seam_vao);
  gl->GenBuffers(1, &lv.seam_vbo);
  gl->BindVertexArray(lv.seam_vao);
  // Per side: 2 H + H + 2 triangles for a hole of H = cells / 2 cells.
  const auto hole = static_cast<std::size_t>(cells / 2);
  lv.seam.assign(4 * (3 * hole + 2) * 3 * 5, 0.0f);
  gl->BindBuffer(GL_ARRAY_BUFFER, lv.seam_vbo);
  gl->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lv.seam.size() * sizeof(float)), nullptr,
                 GL_STREAM_DRAW);
  gl->EnableVertexAttribArray(0);
  gl->VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
  gl->EnableVertexAttribArray(1);
  gl->VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
  gl->BindVertexArray(0);
  lv.indices.reserve(6 * static_cast<std::size_t>(cells) * static_cast<std::size_t>(cells));
}

// The hole [hi, hi + hole) x [hj, hj + hole) of cells, where the finer level is; it and the
// ring of cells around it, which the seam strip covers, are left out (hole = 0: none).
void Renderer::Impl::set_hole(OceanLevel& lv, int hi, int hj, int hole) {
  if (hi == lv.hole_i && hj == lv.hole_j && hole == lv.hole) return;
  lv.hole_i = hi;
  lv.hole_j = hj;
  lv.hole = hole;
  lv.indexed = false;
}

// Which blocks of cells can be in view (after fill_level): a block is left out when the box
// of its cells and of its vertices' heights lies wholly beyond one of the six clip planes of
// the frame's camera (with a margin of 1e-4 w for rounding). Its triangles would make no
// fragment, so the picture is the same; what it saves is the vertex shading and clipping,
// which llvmpipe does on the drawing thread (most of the ocean's grid is off screen in a
// chase view).
void Renderer::Impl::set_shown(OceanLevel& lv) {
  const int nb = (lv.cells + kOceanBlock - 1) / kOceanBlock;
  const auto n = static_cast<std::size_t>(lv.n);
  std::vector<char> shown(static_cast<std::size_t>(nb * nb), 0);
  for (int bj = 0; bj < nb; ++bj) {
    for (int bi = 0; bi < nb; ++bi) {
      const int i0 = bi * kOceanBlock, i1 = std::min(i0 + kOceanBlock, lv.cells);
      const int j0 = bj * kOceanBlock, j1 = std::min(j0 + kOceanBlock, lv.cells);
      float lo = std::numeric_limits<float>::infinity(), hi = -lo;
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
          const float e =
              lv.verts[3 * (static_cast<std::size_t>(j) * n + static_cast<std::size_t>(i))];
          lo = std::min(lo, e);
          hi = std::max(hi, e);
        }
      }
      int outside = 0x3f;  // clip planes every corner is beyond
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector4d p =
            view.view_proj * Eigen::Vector4d(lv.x0 + ((c & 1) ? i1 : i0) * lv.spacing,
                                             lv.y0 + ((c & 2) ? j1 : j0) * lv.spacing,
                                             -static_cast<double>((c & 4) ? hi : lo), 1.0);
        const double m = -1e-4 * std::abs(p.w());
        int out = 0;
        for (int k = 0; k < 3; ++k) {
          out |= (p.w() + p[k] < m ? 1 : 0) << (2 * k);
          out |= (p.w() - p[k] < m ? 1 : 0) << (2 * k + 1);
        }
        outside &= out;
      }
      shown[static_cast<std::size_t>(bj * nb + bi)] = outside == 0 ? 1 : 0;
    }
  }
  if (shown != lv.shown) {
    lv.shown = std::move(shown);
    lv.indexed = false;
  }
}

// The triangles of every cell in a shown block, outside the hole and its ring, row by row
// (the order they always had: culling leaves the picture bit for bit as it was). Re-uploaded
// only when the hole moves or the blocks in view change.
void Renderer::Impl::set_indices(OceanLevel& lv) {
  if (lv.indexed) return;
  lv.indexed = true;
  const int nb = (lv.cells + kOceanBlock - 1) / kOceanBlock;
  const int hi = lv.hole_i, hj = lv.hole_j, hole = lv.hole;
  lv.indices.clear();
  for (int j = 0; j < lv.cells; ++j) {
    for (int i = 0; i < lv.cells; ++i) {
      if (hole > 0 && i >= hi - 1 && i < hi + hole + 1 && j >= hj - 1 && j < hj + hole + 1)
        continue;
      if (lv.shown[static_cast<std::size_t>((j / kOceanBlock) * nb + i / kOceanBlock)] == 0)
        continue;
      const auto a = static_cast<std::uint32_t>(j * lv.n + i);
      const auto b = a + 1, c = a + static_cast<std::uint32_t>(lv.n), d = c + 1;
      lv.indices.insert(lv.indices.end(), {a, b, d, a, d, c});
    }
  }
  lv.index_count = static_cast<GLsizei>(lv.indices.size());
  gl->BindVertexArray(lv.vao);
  gl->BufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(lv.indices.size() * sizeof(std::uint32_t)),
                 lv.indices.data(), GL_DYNAMIC_DRAW);
  gl->BindVertexArray(0);
}

// Samples the wave field on the level's grid (origin x0, y0) and fills its vertex buffer.
// With a parent (the next coarser level, filled before), the border vertices are taken from
// it: its own vertices where they coincide (every second one), their mean in between, so
// that the two levels share their seam bit for bit (no cracks, no T-junctions).
namespace {

// Heights and slopes (eta, d eta/dx, d eta/dy per vertex) of one level from the wave field's
// own analytic slopes (hydro::WaveField::sample_line, row by row; `row`: n samples).
void analytic_level(OceanLevel& lv, const hydro::WaveField& waves, double t,
                    std::vector<hydro::WaveSample>& row) {
  const auto n = static_cast<std::size_t>(lv.n);
  for (std::size_t j = 0; j < n; ++j) {
    waves.sample_line(lv.x0, lv.y0 + static_cast<double>(j) * lv.spacing, lv.spacing, 0.0, n, t,
                      row.data());
    float* out = lv.verts.data() + 3 * j * n;
    for (std::size_t i = 0; i < n; ++i) {
      const hydro::WaveSample& w = row[i];
      const bool ok = std::isfinite(w.eta) && std::isfinite(w.deta_dx) && std::isfinite(w.deta_dy);
      out[3 * i] = ok ? static_cast<float>(w.eta) : 0.0f;
      out[3 * i + 1] = ok ? static_cast<float>(w.deta_dx) : 0.0f;
      out[3 * i + 2] = ok ? static_cast<float>(w.deta_dy) : 0.0f;
    }
  }
}

// Heights on the level's grid and one ring beyond (from the height function, the wave field's
// elevation grid, or calm water), slopes by central differences.
void differenced_level(OceanLevel& lv, const FrameInput& in) {
  const auto n = static_cast<std::size_t>(lv.n);
  const std::size_t m = n + 2;
  const double x0 = lv.x0 - lv.spacing, y0 = lv.y0 - lv.spacing;
  const bool fn = in.heights != nullptr && *in.heights;
  const bool field = !fn && in.waves != nullptr && !in.waves->empty();
  if (fn || field) {
    if (fn)
      (*in.heights)(x0, y0, lv.spacing, lv.spacing, m, m, in.t, lv.eta.data());
    else
      in.waves->elevation_grid(x0, y0, lv.spacing, lv.spacing, m, m, in.t, lv.eta.data());
    for (float& e : lv.eta) {
      if (!std::isfinite(e)) e = 0.0f;
    }
  } else {
    std::fill(lv.eta.begin(), lv.eta.end(), 0.0f);
  }
  const auto inv2d = static_cast<float>(0.5 / lv.spacing);
  for (std::size_t j = 0; j < n; ++j) {
    const float* row = lv.eta.data() + (j + 1) * m + 1;
    float* out = lv.verts.data() + 3 * j * n;
    for (std::size_t i = 0; i < n; ++i) {
      out[3 * i] = row[i];
      out[3 * i + 1] = (row[i + 1] - row[i - 1]) * inv2d;
      out[3 * i + 2] = (row[i + m] - row[i - m]) * inv2d;
    }
  }
}

}  // namespace

// Samples the wave field on the level's grid (origin x0, y0) and fills its vertex buffer.
// Normals come from the wave field's analytic slopes on the levels fine enough to resolve its
// shortest component (k_max h <= pi / 2: at least four vertices a wavelength); on coarser
// ones the analytic slope would alias (a short wave sampled every few wavelengths shows as a
// random long one), so there the slopes are central differences of the heights, the slope
// of the surface as drawn (a low-pass of the analytic one: sin(k h) / (k h) per component).
// With a parent (the next coarser level, filled before), the border vertices are taken from
// it: its own vertices where they coincide (every second one), their mean in between, so
// that the two levels share their seam bit for bit (no cracks, no T-junctions).
void Renderer::Impl::fill_level(OceanLevel& lv, const FrameInput& in, const OceanLevel* parent) {
  const auto n = static_cast<std::size_t>(lv.n);
  const bool fn = in.heights != nullptr && *in.heights;
  lv.analytic = !fn && in.waves != nullptr && !in.waves->empty() &&
                wave_k_max * lv.spacing <= 0.5 * std::numbers::pi;
  if (lv.analytic)
    analytic_level(lv, *in.waves, in.t, wave_row);
  else
    differenced_level(lv, in);
  if (parent != nullptr) {
    const auto pn = static_cast<std::size_t>(parent->n);
    const auto pi0 = static_cast<std::size_t>(std::lround((lv.x0 - parent->x0) / parent->spacing));
    const auto pj0 = static_cast<std::size_t>(std::lround((lv.y0 - parent->y0) / parent->spacing));
    // Border vertex k along an edge: child (i, j) = (ci + k di, cj + k dj).
    auto edge = [&](std::size_t ci, std::size_t cj, std::size_t di, std::size_t dj) {
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = ci + k * di, j = cj + k * dj;
        float* v = &lv.verts[3 * (j * n + i)];
        const std::size_t a = ((j - (j % 2)) / 2 + pj0) * pn + (i - (i % 2)) / 2 + pi0;
        const float* pa = &parent->verts[3 * a];
        if (i % 2 == 0 && j % 2 == 0) {
          for (int c = 0; c < 3; ++c) v[c] = pa[c];
        } else {
          const float* pb = &parent->verts[3 * (a + (i % 2) + (j % 2) * pn)];
          for (int c = 0; c < 3; ++c) v[c] = 0.5f * (pa[c] + pb[c]);
        }
      }
    };
    edge(0, 0, 1, 0);      // j = 0
    edge(0, n - 1, 1, 0);  // j = n - 1
    edge(0, 0, 0, 1);      // i = 0
    edge(n - 1, 0, 0, 1);  // i = n - 1
  }
  gl->BindBuffer(GL_ARRAY_BUFFER, lv.vbo);
  gl->BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(lv.verts.size() * sizeof(float)),
                    lv.verts.data());
}

// Fills the seam strip of `lv` (a level > 0) around `child` (the level inside it, filled
// already). Each side zips the child's 2H + 1 border vertices to the H + 3 vertices of the
// parent row one cell outside the hole (from corner to corner; each corner square is split
// between its two sides along the shared diagonal).
void Renderer::Impl::fill_seam(OceanLevel& lv, const OceanLevel& child) {
  const auto cn = static_cast<std::size_t>(child.n);
  const auto hh = static_cast<std::size_t>(lv.cells / 2);
  const auto hi = static_cast<std::size_t>(lv.hole_i), hj = static_cast<std::size_t>(lv.hole_j);
  float* out = lv.seam.data();
  auto put = [&](const OceanLevel& g, std::size_t i, std::size_t j) {
    const float* v = &g.verts[3 * (j * static_cast<std::size_t>(g.n) + i)];
    *out++ = v[0];
    *out++ = v[1];
    *out++ = v[2];
    *out++ = static_cast<float>(g.x0 + static_cast<double>(i) * g.spacing);
    *out++ = static_cast<float>(g.y0 + static_cast<double>(j) * g.spacing);
  };
  // side: 0 j = 0 (outer row hj - 1), 1 j = top, 2 i = 0, 3 i = right.
  for (int side = 0; side < 4; ++side) {
    auto inner = [&](std::size_t k) {
      if (side == 0)
        put(child, k, 0);
      else if (side == 1)
        put(child, k, cn - 1);
      else if (side == 2)
        put(child, 0, k);
      else
        put(child, cn - 1, k);
    };
    auto outer = [&](std::size_t m) {  // m = 0 .. h + 2, starting one cell before the hole
      if (side == 0)
        put(lv, hi - 1 + m, hj - 1);
      else if (side == 1)
        put(lv, hi - 1 + m, hj + hh + 1);
      else if (side == 2)
        put(lv, hi - 1, hj - 1 + m);
      else
        put(lv, hi + hh + 1, hj - 1 + m);
    };
    // Positions along the side in child cells: inner k -> k, outer m -> 2 m - 2.
    std::size_t k = 0, m = 0;
    const std::size_t kn = 2 * hh, mn = hh + 2;
    while (k < kn || m < mn) {
      const bool advance_outer = m < mn && (k == kn || 2 * (m + 1) <= k + 1 + 2);
      if (advance_outer) {
        outer(m), outer(m + 1), inner(k);
        ++m;
      } else {
        outer(m), inner(k + 1), inner(k);
        ++k;
      }
    }
  }
  gl->BindBuffer(GL_ARRAY_BUFFER, lv.seam_vbo);
  gl->BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(lv.seam.size() * sizeof(float)),
                    lv.seam.data());
}

// Ocean: nested square grids ("geometry clipmaps", Losasso & Hoppe 2004), each level
// twice as coarse as the one inside it and its centre cells left out where the finer one
// is, all around the point the camera looks at (ahead of it for the perspective cameras),
// so that triangles keep about the same size on screen. Each level's origin is snapped to
// its parent's spacing: vertices stay fixed in the world (no swimming), and the finer
// level's even border vertices are its parent's.
void Renderer::Impl::draw_ocean(const FrameInput& in) {
  const GlApi& g = *gl;
  wave_k_max = 0.0;
  if (in.waves != nullptr) {
    for (std::size_t i = 0; i < in.waves->size(); ++i)
      wave_k_max = std::max(wave_k_max, in.waves->component(i).k);
  }
  const OceanLevel& l0 = levels.front();
  Eigen::Vector2d centre = view.target_N.head<2>();
  if (!view.orthographic) {
    Eigen::Vector2d f = view.forward_N().head<2>();
    if (f.norm() > 1e-6) centre += f.normalized() * (0.2 * l0.cells * l0.spacing);
  }
  for (OceanLevel& lv : levels) {
    const double snap = 2.0 * lv.spacing;
    const double half = 0.5 * lv.cells * lv.spacing;
    lv.x0 = std::floor((centre.x() - half) / snap + 0.5) * snap;
    lv.y0 = std::floor((centre.y() - half) / snap + 0.5) * snap;
  }
  for (std::size_t l = levels.size(); l-- > 0;) {  // coarsest first: it feeds the seams
    OceanLevel& lv = levels[l];
    if (l == 0) {
      set_hole(lv, 0, 0, 0);
    } else {
      const OceanLevel& child = levels[l - 1];
      set_hole(lv, static_cast<int>(std::lround((child.x0 - lv.x0) / lv.spacing)),
               static_cast<int>(std::lround((child.y0 - lv.y0) / lv.spacing)), lv.cells / 2);
    }
    fill_level(lv, in, l + 1 < levels.size() ? &levels[l + 1] : nullptr);
    set_shown(lv);
    set_indices(lv);
  }
  for (std::size_t l = 1; l < levels.size(); ++l) fill_seam(levels[l], levels[l - 1]);
  drawn_eta_lo = std::numeric_limits<float>::infinity();
  drawn_eta_hi = -drawn_eta_lo;
  for (const OceanLevel& lv : levels) {  // the seams take their heights from these
    for (std::size_t k = 0; k < lv.verts.size(); k += 3) {
      drawn_eta_lo = std::min(drawn_eta_lo, lv.verts[k]);
      drawn_eta_hi = std::max(drawn_eta_hi, lv.verts[k]);
    }
  }
  ocean_drawn = true;
  g.Enable(GL_DEPTH_TEST);
  g.DepthFunc(GL_LESS);
  use(ocean);
  // A ray from above the highest crest meets a height field first from above: where the near
  // plane is (hidden_below_z), a triangle facing away from the camera is never seen, and
  // culling it saves its rasterisation (the grids' cells all wind alike; the seams do not).
  const bool cull = hidden_below_z() < 1e30;
  if (cull) {
    g.Enable(GL_CULL_FACE);
    g.CullFace(GL_FRONT);  // the cells wind clockwise on the screen seen from above
  }
  for (OceanLevel& lv : levels) {
    g.Uniform2f(ocean.origin, static_cast<float>(lv.x0), static_cast<float>(lv.y0));
    g.Uniform2f(ocean.spacing, static_cast<float>(lv.spacing), static_cast<float>(lv.spacing));
    g.Uniform1i(ocean.nx, lv.n);
    g.Uniform1i(ocean.use_xy, 0);
    if (lv.index_count == 0) continue;
    g.BindVertexArray(lv.vao);
    g.DrawElements(GL_TRIANGLES, lv.index_count, GL_UNSIGNED_INT, nullptr);
  }
  g.Disable(GL_CULL_FACE);
  g.Uniform1i(ocean.use_xy, 1);
  for (std::size_t l = 1; l < levels.size(); ++l) {
    g.BindVertexArray(levels[l].seam_vao);
    g.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(levels[l].seam.size() / 5));
  }
}

double Renderer::ocean_spacing_at(const Eigen::Vector2d& p_N) const {
  // A level's outermost ring of cells has its border vertices from the next coarser level,
  // so there that level's spacing applies.
  const auto& levels = impl_->levels;
  for (std::size_t l = 0; l < levels.size(); ++l) {
    const OceanLevel& lv = levels[l];
    const double lo = l + 1 < levels.size() ? lv.spacing : 0.0;
    const double ext = lv.cells * lv.spacing;
    if (p_N.x() >= lv.x0 + lo && p_N.x() <= lv.x0 + ext - lo && p_N.y() >= lv.y0 + lo &&
        p_N.y() <= lv.y0 + ext - lo)
      return lv.spacing;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace usvsim::render
