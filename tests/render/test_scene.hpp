// Shared fixtures of the render tests: a V2500-like hull (2.5 m x 1.0 m, hard chine), its
// thrusters, a quay, a path, an analytic single-component Airy wave, and image comparison.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "usvsim/render/adapters.hpp"
#include "usvsim/render/image.hpp"
#include "usvsim/render/mesh.hpp"
#include "usvsim/render/renderer.hpp"
#include "usvsim/render/scene.hpp"

// LeakSanitizer (USVSIM_SANITIZE=address): Mesa's OSMesa keeps a framebuffer record per
// OSMesaMakeCurrent that OSMesaDestroyContext does not free (about 1 kB per process, inside
// libOSMesa, not ours). LSan reads its default suppressions from this hook. (Defined here,
// not inline: every render test is one translation unit that includes this header once.)
#if defined(__SANITIZE_ADDRESS__)
extern "C" __attribute__((used)) const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}
#endif

namespace usvsim::render::test {

// Volume enclosed by a closed triangle mesh: the divergence theorem, |sum of signed tetrahedra|.
inline double mesh_volume(const Mesh& m) {
  double v = 0.0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const Eigen::Vector3d a = m.positions[m.indices[t]].cast<double>();
    const Eigen::Vector3d b = m.positions[m.indices[t + 1]].cast<double>();
    const Eigen::Vector3d c = m.positions[m.indices[t + 2]].cast<double>();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return std::abs(v);
}

inline constexpr double kLength = 2.5;  // m
inline constexpr double kHalfBeam = 0.5;

// Half-beam at station x: constant aft of x = 0.5 m, tapering linearly to 0.05 m at the bow.
// Piecewise linear with its break at a station, so the drawn (linearly interpolated) hull has
// exactly this outline from above.
inline double half_beam(double x) {
  if (x <= 0.5) return kHalfBeam;
  return kHalfBeam + (x - 0.5) / (0.5 * kLength - 0.5) * (0.05 - kHalfBeam);
}

inline std::vector<hydro::HullSection> test_hull() {
  std::vector<hydro::HullSection> h;
  for (int k = 0; k <= 20; ++k) {
    const double x = -0.5 * kLength + kLength * k / 20.0;
    const double b = half_beam(x);
    // Hard-chine section, z down: keel at +0.2 m, chine at +0.05 m, deck at -0.3 m.
    h.push_back({x,
                 kLength / 20.0,
                 {{-0.6 * b, 0.2}, {0.6 * b, 0.2}, {b, 0.05}, {b, -0.3}, {-b, -0.3}, {-b, 0.05}}});
  }
  return h;
}

inline VesselVisual test_vessel() {
  VesselVisual v;
  v.hull = test_hull();
  const double toe = 10.0 * std::numbers::pi / 180.0;
  v.thrusters = {{{-1.1, -0.3, 0.15}, {std::cos(toe), std::sin(toe), 0.0}, 100.0, 60.0},
                 {{-1.1, 0.3, 0.15}, {std::cos(toe), -std::sin(toe), 0.0}, 100.0, 60.0},
                 {{0.95, 0.0, 0.1}, {0.0, 1.0, 0.0}, 25.0, 25.0}};
  hydro::VesselParams p;  // the schematic superstructure and pods, as vessel_visual() makes them
  p.hull = v.hull;
  for (const auto& t : v.thrusters) {
    hydro::ThrusterParams tp;
    tp.position_B = t.p_B;
    tp.direction_B = t.dir_B;
    p.thrusters.push_back(tp);
  }
  v.fittings = schematic_fittings(p);
  return v;
}

inline StaticScene test_scene() {
  StaticScene s;
  s.vessel = test_vessel();
  s.quays = {{{{6.0, -8.0}, {6.0, 8.0}, {9.0, 8.0}, {9.0, -8.0}}, -1.0, 3.0},
             {{{-12.0, 5.0}, {-4.0, 5.0}, {-4.0, 7.0}, {-10.0, 7.0}, {-10.0, 12.0}, {-12.0, 12.0}},
              -0.8,
              3.0}};
  s.path_N = {{-15.0, -3.0}, {0.0, 0.0}, {4.0, 3.0}, {4.0, 15.0}};
  return s;
}

// One Airy component in deep water: eta = A cos(k (x cos(mu) + y sin(mu)) - omega t + phase),
// omega^2 = g k (Newman 1977, 6.3); mu is the direction the wave travels to.
struct AiryWave {
  double amplitude = 0.6, wavelength = 15.0, mu = 0.5, phase = 0.3;
  double k() const { return 2.0 * std::numbers::pi / wavelength; }
  double omega() const { return std::sqrt(9.80665 * k()); }
  double eta(double x, double y, double t) const {
    return amplitude * std::cos(k() * (x * std::cos(mu) + y * std::sin(mu)) - omega() * t + phase);
  }
  HeightGridFn provider() const {
    const AiryWave w = *this;
    return [w](double x0, double y0, double dx, double dy, std::size_t nx, std::size_t ny, double t,
               float* out) {
      for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t i = 0; i < nx; ++i)
          out[j * nx + i] = static_cast<float>(
              w.eta(x0 + static_cast<double>(i) * dx, y0 + static_cast<double>(j) * dy, t));
    };
  }
};

// The bytes of a file (empty if it cannot be read).
inline std::string read_bytes(const std::filesystem::path& f) {
  std::string out;
  if (std::FILE* fp = std::fopen(f.c_str(), "rb")) {
    char buf[65536];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, fp)) > 0) out.append(buf, n);
    std::fclose(fp);
  }
  return out;
}

inline std::filesystem::path tmp_dir() {
  std::filesystem::path p(USVSIM_TEST_TMP);
  std::filesystem::create_directories(p);
  return p;
}

inline std::filesystem::path golden_path(const std::string& name) {
  return std::filesystem::path(USVSIM_SOURCE_DIR) / "tests" / "data" / "render" / (name + ".png");
}

struct ImageDiff {
  double mean_abs = 0.0;   // over all channels, in levels of 255
  double frac_over = 0.0;  // fraction of pixels with some channel differing by > tol
  int max_abs = 0;
};

inline ImageDiff compare(const RgbImage& a, const RgbImage& b, int tol) {
  ImageDiff d;
  if (a.width != b.width || a.height != b.height) {
    d.mean_abs = d.frac_over = 1e9;
    d.max_abs = 255;
    return d;
  }
  std::size_t over = 0;
  double sum = 0.0;
  for (std::size_t p = 0; p < a.data.size() / 3; ++p) {
    int worst = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      const int e = std::abs(int{a.data[3 * p + c]} - int{b.data[3 * p + c]});
      sum += e;
      worst = std::max(worst, e);
    }
    if (worst > tol) ++over;
    d.max_abs = std::max(d.max_abs, worst);
  }
  d.mean_abs = sum / static_cast<double>(a.data.size());
  d.frac_over = static_cast<double>(over) / static_cast<double>(a.data.size() / 3);
  return d;
}

// Golden-image tolerance: the same Mesa/llvmpipe reproduces frames bit for bit; other Mesa or
// LLVM versions (and GPUs through EGL) differ in rounding, multisample coverage and derivative
// precision along edges, which touches well under 1 % of the pixels by more than 8 levels.
inline constexpr int kPixelTol = 8;           // levels of 255, per channel
inline constexpr double kMaxFracOver = 0.01;  // of the pixels
inline constexpr double kMaxMeanAbs = 1.5;    // levels of 255, mean over the image

inline bool regen_golden() {
  const char* e = std::getenv("USVSIM_REGEN_GOLDEN");
  return e != nullptr && std::string(e) == "1";
}

// Compares `img` with the stored golden image, or rewrites it with USVSIM_REGEN_GOLDEN=1.
inline void expect_golden(const RgbImage& img, const std::string& name) {
  const auto gp = golden_path(name);
  if (regen_golden()) {
    std::filesystem::create_directories(gp.parent_path());
    write_png(gp, img, 9);
    GTEST_SKIP() << "regenerated " << gp;
  }
  ASSERT_TRUE(std::filesystem::exists(gp))
      << gp << " is missing; run the test with USVSIM_REGEN_GOLDEN=1 to create it";
  const RgbImage ref = read_png(gp);
  const ImageDiff d = compare(img, ref, kPixelTol);
  if (d.frac_over > kMaxFracOver || d.mean_abs > kMaxMeanAbs) {
    const auto out = tmp_dir() / (name + "_actual.png");
    write_png(out, img);
    ADD_FAILURE() << name << ": " << 100.0 * d.frac_over << " % of pixels differ by more than "
                  << kPixelTol << " levels (allowed " << 100.0 * kMaxFracOver << " %), mean "
                  << d.mean_abs << " (allowed " << kMaxMeanAbs << "), max " << d.max_abs
                  << "; actual frame written to " << out
                  << "; if the change is intended, regenerate with USVSIM_REGEN_GOLDEN=1";
  }
}

// Pixel colour classes of the top-down calm scene.
inline bool is_ocean(const std::uint8_t* p) { return p[2] > p[0] + 10 && p[0] < 40; }
inline bool is_hull_deck(const std::uint8_t* p) { return p[0] > 150 && p[0] > p[2] + 80; }

}  // namespace usvsim::render::test
