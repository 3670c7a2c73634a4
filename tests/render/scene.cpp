// Frames of known scenes: where the hull is, what the water height is, golden images.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <numbers>

#include "render/test_scene.hpp"
#include "usvsim/render/adapters.hpp"
#include "usvsim/render/frames.hpp"
#include "usvsim/render/renderer.hpp"
#include "usvsim/vessel_asset.hpp"

namespace usvsim::render {
namespace {

using test::AiryWave;

RenderOptions small_options(CameraMode mode) {
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.backend = Backend::automatic;
  o.camera.mode = mode;
  return o;
}

// Top-down orthographic camera over a vessel at the origin in calm water: every pixel whose
// centre lies inside the hull's outline (by more than the margin) shows the deck, every pixel
// outside shows water. The margin of 2.5 px covers multisampled edges and the sub-pixel offset
// of the rasteriser's sample positions.
void check_footprint(double yaw) {
  RenderOptions o = small_options(CameraMode::top);
  o.hud = false;
  o.camera.top_half_height = 2.0;
  Renderer r(o);
  StaticScene s;
  s.vessel.hull = test::test_hull();
  r.set_scene(s);
  FrameInput in;
  in.pose.yaw = yaw;
  r.draw(in);
  const RgbImage& img = r.read_rgb();
  const double px_m = 2.0 * o.camera.top_half_height / o.height;
  const double margin = 2.5 * px_m;
  int inside = 0, outside = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const auto p = r.unproject_N(x + 0.5, y + 0.5, 0.5f);
      ASSERT_TRUE(p.has_value());
      // Into the body frame (level vessel: a rotation by -yaw about down).
      const double xb = std::cos(yaw) * p->x() + std::sin(yaw) * p->y();
      const double yb = -std::sin(yaw) * p->x() + std::cos(yaw) * p->y();
      // Signed distance to the outline (> 0 inside): the smaller of the gaps to the ends and to
      // the side; the side tapers at the bow with slope 0.6, where the perpendicular distance
      // is the transverse gap times cos(atan(0.6)) = 0.857, rounded down to 0.85.
      const double xc = std::clamp(xb, -0.5 * test::kLength, 0.5 * test::kLength);
      const double in_x = 0.5 * test::kLength - std::abs(xb);
      const double in_y = (test::half_beam(xc) - std::abs(yb)) * (xc > 0.5 ? 0.85 : 1.0);
      const double d = std::min(in_x, in_y);
      const std::uint8_t* c = img.at(x, y);
      if (d > margin) {
        ++inside;
        EXPECT_TRUE(test::is_hull_deck(c))
            << "pixel " << x << "," << y << " (" << xb << ", " << yb << " body) should be deck, is "
            << int{c[0]} << "," << int{c[1]} << "," << int{c[2]};
      } else if (d < -margin) {
        ++outside;
        EXPECT_TRUE(test::is_ocean(c))
            << "pixel " << x << "," << y << " (" << xb << ", " << yb
            << " body) should be water, is " << int{c[0]} << "," << int{c[1]} << "," << int{c[2]};
      }
      if (::testing::Test::HasFailure()) return;
    }
  }
  // The hull covers about 2.3 m^2 of the 4 m x 5.3 m view.
  EXPECT_GT(inside, 5000);
  EXPECT_GT(outside, 40000);
}

TEST(RenderScene, HullPixelsWhereItsProjectionSaysHeadingNorth) { check_footprint(0.0); }
TEST(RenderScene, HullPixelsWhereItsProjectionSaysHeadingEastNorthEast) {
  check_footprint(60.0 * std::numbers::pi / 180.0);
}

TEST(RenderScene, TopViewHasNorthUpAndEastRight) {
  RenderOptions o = small_options(CameraMode::top);
  o.hud = false;
  Renderer r(o);
  r.set_scene({});
  r.draw(FrameInput{});
  const auto north = r.project_N({5.0, 0.0, 0.0});
  const auto east = r.project_N({0.0, 5.0, 0.0});
  ASSERT_TRUE(north && east);
  EXPECT_NEAR(north->x(), 160.0, 1e-6);
  EXPECT_LT(north->y(), 120.0);  // image y grows downwards
  EXPECT_GT(east->x(), 160.0);
  EXPECT_NEAR(east->y(), 120.0, 1e-6);
}

// Reads back the depth buffer of a wavy sea, unprojects probe pixels to NED points and checks
// that each lies on the surface z = -eta(x, y, t) of the wave field. Tolerance: the grid is
// linear between its vertices, spacing h (0.5 m near the target, doubling outwards), so on a
// triangle (diameter sqrt(2) h) the surface departs from a sum of Airy components by at most
// about h^2 / 4 * sum(a_i k_i^2) (the bound on the curvature); the float wave sum and float
// depth add well under 1 mm at these ranges. Allowed: 1.5 times the bound plus 1 mm.
struct ProbeResult {
  int probes = 0, finest = 0;
  double worst_ratio = 0.0;  // error / allowed
};

ProbeResult probe_heights(CameraMode mode, double t, const FrameInput& base,
                          const std::function<double(double, double)>& eta, double curvature) {
  RenderOptions o = small_options(mode);
  o.hud = false;
  o.camera.top_fixed_centre = true;
  o.camera.top_centre_N = Eigen::Vector2d(3.0, -2.0);
  Renderer r(o);
  r.set_scene({});  // no hull: every pixel below the horizon is water
  FrameInput in = base;
  in.t = t;
  in.pose.p_NB = {1.0, 2.0, 0.0};
  in.pose.yaw = 0.7;
  r.draw(in);
  const std::vector<float> depth = r.read_depth();
  ProbeResult res;
  for (int y = 4; y < o.height; y += 7) {
    for (int x = 3; x < o.width; x += 9) {
      const float z = depth[static_cast<std::size_t>(y * o.width + x)];
      const auto p = r.unproject_N(x + 0.5, y + 0.5, z);
      if (!p) continue;  // sky
      const double h = r.ocean_spacing_at(p->head<2>());
      if (!(h <= 2.0)) continue;  // far away: the probe's pixel spans metres
      const double allowed = 1.5 * h * h / 4.0 * curvature + 0.001;
      const double err = std::abs(p->z() + eta(p->x(), p->y()));
      res.worst_ratio = std::max(res.worst_ratio, err / allowed);
      EXPECT_LT(err, allowed) << "probe " << x << "," << y << " at " << p->transpose()
                              << ", grid spacing " << h << " m";
      ++res.probes;
      if (h == o.ocean.base_spacing) ++res.finest;
      if (::testing::Test::HasFailure()) return res;
    }
  }
  std::printf("%d probes (%d on the finest grid), worst error %.0f %% of the allowed\n", res.probes,
              res.finest, 100.0 * res.worst_ratio);
  return res;
}

void check_airy(CameraMode mode, double t) {
  const AiryWave wave;
  const HeightGridFn heights = wave.provider();
  FrameInput in;
  in.heights = &heights;
  const double curvature = wave.amplitude * wave.k() * wave.k();
  const ProbeResult r = probe_heights(
      mode, t, in, [&](double x, double y) { return wave.eta(x, y, t); }, curvature);
  EXPECT_GT(r.probes, 300);
  EXPECT_GT(r.finest, 100);
}

TEST(RenderScene, SurfaceHeightMatchesAnalyticWaveTopDown) { check_airy(CameraMode::top, 3.7); }
TEST(RenderScene, SurfaceHeightMatchesAnalyticWaveChaseCamera) {
  check_airy(CameraMode::chase, 11.2);
}

// The physics' own wave field: a sea-state-4 Pierson-Moskowitz sea (Hs = 2.5 m, 64
// components, spread), drawn through WaveField::elevation_grid and compared with
// WaveField::elevation (double precision) at the unprojected points.
void check_wave_field(CameraMode mode, double t) {
  hydro::WaveSpec spec;
  spec.kind = hydro::SpectrumKind::PiersonMoskowitz;
  spec.hs = hydro::douglas_sea_state_hs(4);
  spec.from_deg = 230.0;
  spec.spreading_s = 8.0;
  const hydro::WaveField field = hydro::WaveField::build(spec, 42);
  double curvature = 0.0;
  for (std::size_t i = 0; i < field.size(); ++i) {
    const hydro::WaveComponent c = field.component(i);
    curvature += c.amplitude * c.k * c.k;
  }
  FrameInput in;
  in.waves = &field;
  const ProbeResult r = probe_heights(
      mode, t, in, [&](double x, double y) { return field.elevation(x, y, t); }, curvature);
  EXPECT_GT(r.probes, 300);
  EXPECT_GT(r.finest, 100);
}

TEST(RenderScene, SurfaceHeightMatchesWaveFieldTopDown) { check_wave_field(CameraMode::top, 7.3); }
TEST(RenderScene, SurfaceHeightMatchesWaveFieldChaseCamera) {
  check_wave_field(CameraMode::chase, 20.1);
}

// No cracks between the ocean's levels: looking straight down over 600 m x 450 m of waves,
// every pixel is water (a crack would show the background through).
TEST(RenderScene, OceanHasNoGaps) {
  RenderOptions o = small_options(CameraMode::top);
  o.hud = false;
  o.camera.top_half_height = 225.0;
  Renderer r(o);
  r.set_scene({});
  const HeightGridFn heights = AiryWave{}.provider();
  FrameInput in;
  in.heights = &heights;
  in.pose.p_NB = {3.3, -1.7, 0.0};
  for (double t : {0.0, 1.3}) {
    in.t = t;
    in.pose.p_NB.x() += 5.3;  // moves the levels relative to each other
    r.draw(in);
    const std::vector<float> depth = r.read_depth();
    EXPECT_EQ(std::count(depth.begin(), depth.end(), 1.0f), 0);
  }
}

// The sky is scissored to the rows above those the ocean covers for certain (sky_first_row);
// the colour buffer is not cleared, so a pixel the ocean leaves open and the sky skipped
// would stay black. Over seven levels of 16 cells and over one (8 m across: the sky then shows
// below the horizon, past the ocean's edge), from a chase camera over waves: every pixel with
// nothing drawn (depth 1) has the sky's colour, and there are such pixels.
TEST(RenderScene, SkyFillsEveryPixelTheSceneLeavesOpen) {
  for (int levels : {7, 1}) {
    RenderOptions o = small_options(CameraMode::chase);
    o.hud = false;
    o.ocean.levels = levels;
    o.ocean.cells = 16;
    Renderer r(o);
    r.set_scene(test::test_scene());
    const HeightGridFn waves = AiryWave{}.provider();
    FrameInput in;
    in.heights = &waves;
    for (double t : {0.0, 2.1}) {
      in.t = t;
      in.pose.p_NB = {1.5 * t, 0.3, -AiryWave{}.eta(1.5 * t, 0.3, t)};
      r.draw(in);
      const std::vector<float> depth = r.read_depth();
      const RgbImage& img = r.read_rgb();
      std::size_t open = 0, black = 0;
      for (std::size_t k = 0; k < depth.size(); ++k) {
        if (depth[k] < 1.0f) continue;
        ++open;
        const std::uint8_t* p = &img.data[3 * k];
        if (p[2] < 150) ++black;  // the sky's blue is at least 0.66 (168 of 255)
      }
      EXPECT_GT(open, depth.size() / 20) << "levels " << levels << ", t " << t;
      EXPECT_EQ(black, 0u) << "levels " << levels << ", t " << t;
    }
  }
}

// The golden frames. Regenerate: USVSIM_REGEN_GOLDEN=1 ctest -R render_scene
TEST(RenderScene, GoldenTopCalm) {
  RenderOptions o = small_options(CameraMode::top);
  o.camera.top_half_height = 3.0;
  o.hud = false;
  Renderer r(o);
  StaticScene s;
  s.vessel = test::test_vessel();
  r.set_scene(s);
  r.draw(FrameInput{});
  test::expect_golden(r.read_rgb(), "top_calm");
}

FrameInput busy_frame(const HeightGridFn& waves, const std::vector<double>& thrust,
                      const std::vector<Eigen::Vector2d>& track) {
  FrameInput in;
  in.t = 12.5;
  in.pose.p_NB = {0.4, 0.3, 0.05 - AiryWave{}.eta(0.4, 0.3, 12.5)};  // riding the wave
  in.pose.roll = 0.12;
  in.pose.pitch = -0.05;
  in.pose.yaw = 0.6;
  in.thrust = thrust;
  in.track_N = track;
  in.heights = &waves;
  in.hud.speed = 1.02;
  in.hud.cross_track_error = -0.137;
  in.hud.controller = "ADRC";
  in.hud.case_name = "all_disturbances";
  return in;
}

TEST(RenderScene, GoldenChaseWaves) {
  RenderOptions o = small_options(CameraMode::chase);
  Renderer r(o);
  r.set_scene(test::test_scene());
  const HeightGridFn waves = AiryWave{}.provider();
  const std::vector<double> thrust = {80.0, 40.0, -20.0};
  const std::vector<Eigen::Vector2d> track = {
      {-12.0, -2.0}, {-6.0, -1.5}, {-2.0, -0.6}, {0.4, 0.3}};
  r.draw(busy_frame(waves, thrust, track));
  test::expect_golden(r.read_rgb(), "chase_waves");
}

// The golden tolerance is loose enough for another Mesa and tight enough to notice what
// matters: the same frame without the vessel, or with a flat sea, fails it.
TEST(RenderScene, GoldenToleranceCatchesAMissingVesselAndAFlatSea) {
  const auto gp = test::golden_path("chase_waves");
  if (test::regen_golden() || !std::filesystem::exists(gp)) GTEST_SKIP() << "no golden yet";
  const RgbImage ref = read_png(gp);
  RenderOptions o = small_options(CameraMode::chase);
  const HeightGridFn waves = AiryWave{}.provider();
  const std::vector<double> thrust = {80.0, 40.0, -20.0};
  const std::vector<Eigen::Vector2d> track = {
      {-12.0, -2.0}, {-6.0, -1.5}, {-2.0, -0.6}, {0.4, 0.3}};
  auto fails = [&](const test::ImageDiff& d) {
    return d.frac_over > test::kMaxFracOver || d.mean_abs > test::kMaxMeanAbs;
  };
  {
    Renderer r(o);
    r.set_scene(test::test_scene());
    r.draw(busy_frame(waves, thrust, track));
    EXPECT_FALSE(fails(test::compare(r.read_rgb(), ref, test::kPixelTol)));  // the control
  }
  {
    Renderer r(o);
    StaticScene s = test::test_scene();
    s.vessel = VesselVisual{};  // no hull, no fittings, no thrusters
    r.set_scene(s);
    r.draw(busy_frame(waves, {}, track));
    const test::ImageDiff d = test::compare(r.read_rgb(), ref, test::kPixelTol);
    std::printf("no vessel: %.1f %% of the pixels over, mean %.2f\n", 100.0 * d.frac_over,
                d.mean_abs);
    EXPECT_TRUE(fails(d)) << "no vessel: " << 100.0 * d.frac_over << " % over, mean " << d.mean_abs;
  }
  {
    Renderer r(o);
    r.set_scene(test::test_scene());
    FrameInput in = busy_frame(waves, thrust, track);
    in.heights = nullptr;  // flat sea
    in.pose.p_NB.z() = 0.05;
    r.draw(in);
    const test::ImageDiff d = test::compare(r.read_rgb(), ref, test::kPixelTol);
    std::printf("flat sea: %.1f %% of the pixels over, mean %.2f\n", 100.0 * d.frac_over,
                d.mean_abs);
    EXPECT_TRUE(fails(d)) << "flat sea: " << 100.0 * d.frac_over << " % over, mean " << d.mean_abs;
  }
}

// vessel_visual() gives the V2500 a console, a mast and two GNSS antennas above its deck and
// a pod at each of its three thrusters, inside the hull's length.
TEST(RenderScene, V2500FittingsSitOnItsDeck) {
  const auto vessel = load_vessel(std::string(USVSIM_SOURCE_DIR) + "/assets/vessels/v2500.yaml");
  const VesselVisual v = vessel_visual(vessel);
  int antennas = 0, pods = 0;
  for (const Fitting& f : v.fittings) {
    EXPECT_LT(std::abs(f.centre_B.x()) + f.half_extent_B.x(), 0.5 * vessel.length_oa + 0.2);
    if (f.kind == Fitting::Kind::antenna) {
      ++antennas;
      EXPECT_LT(f.centre_B.z(), -0.5);  // well above the deck (z down)
    }
    if (f.kind == Fitting::Kind::pod) ++pods;
  }
  EXPECT_EQ(antennas, 2);
  EXPECT_EQ(pods, 3);
}

// The `full` overlay: the strip chart (bottom left) draws the recorded XTE history in yellow
// and the minimap (bottom right) the path; without charts neither region has those pixels.
TEST(RenderScene, ChartsDrawTheRecordedHistoryAndAMinimap) {
  RenderOptions o = small_options(CameraMode::top);
  o.hud = false;
  auto yellow = [](const std::uint8_t* p) { return p[0] > 200 && p[1] > 170 && p[2] < 90; };
  auto white = [](const std::uint8_t* p) { return p[0] > 170 && p[1] > 170 && p[2] > 170; };
  RgbImage img[2];
  for (int charts = 0; charts < 2; ++charts) {
    o.charts = charts == 1;
    Renderer r(o);
    StaticScene s;
    s.vessel = test::test_vessel();
    s.path_N = {{-40.0, 0.0}, {40.0, 0.0}, {40.0, 30.0}};
    r.set_scene(s);
    FrameInput in;
    for (int k = 0; k < 300; ++k) {  // 30 s of a sinusoidal XTE of 1 m
      in.t = 0.1 * k;
      in.hud.cross_track_error = std::sin(0.5 * in.t);
      r.record(in);
    }
    in.t = 30.0;
    r.draw(in);
    img[charts] = r.read_rgb();
  }
  // Pixels of a colour with the charts that are not of it without them, in a region.
  auto added = [&](int x0, int y0, int x1, int y1, auto pred) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) n += pred(img[1].at(x, y)) && !pred(img[0].at(x, y)) ? 1 : 0;
    return n;
  };
  const int w = img[0].width, h = img[0].height;
  // 30 s of a 60 s window: a 1 px trace across half of the chart's ~100 px plot width.
  EXPECT_GT(added(0, h / 2, w / 2, h, yellow), 40);
  EXPECT_GT(added(w * 2 / 3, h / 2, w, h, white), 60);      // the minimap's path, three legs
  EXPECT_EQ(added(w / 3, 0, w * 2 / 3, h / 2, yellow), 0);  // nothing elsewhere
}

TEST(RenderScene, FixedCameraSeesTheVessel) {
  RenderOptions o = small_options(CameraMode::fixed);
  o.hud = false;
  o.camera.fixed_eye_N = {-10.0, -6.0, -3.0};
  Renderer r(o);
  StaticScene s;
  s.vessel = test::test_vessel();
  r.set_scene(s);
  FrameInput in;
  r.draw(in);
  // The vessel is where the camera looks: the centre pixel shows the hull (deck, topsides or
  // console), not the water the same camera sees there without a vessel.
  const auto c = r.project_N(Eigen::Vector3d(0.0, 0.0, -0.2));
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->x(), 160.0, 2.0);
  const int px = static_cast<int>(c->x()), py = static_cast<int>(c->y());
  const RgbImage with = r.read_rgb();
  r.set_scene(StaticScene{});
  r.draw(in);
  const RgbImage without = r.read_rgb();
  const std::uint8_t* p = with.at(px, py);
  const std::uint8_t* q = without.at(px, py);
  EXPECT_TRUE(test::is_ocean(q)) << int{q[0]} << "," << int{q[1]} << "," << int{q[2]};
  EXPECT_FALSE(test::is_ocean(p)) << int{p[0]} << "," << int{p[1]} << "," << int{p[2]};
  EXPECT_GT(std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]), 120);
}

TEST(RenderScene, HeaveRollAndPitchMoveTheHull) {
  // Same camera (top, fixed centre), vessel rolled: its outline widens asymmetrically in the
  // image, so the frames differ; heave alone changes nothing from straight above.
  RenderOptions o = small_options(CameraMode::top);
  o.hud = false;
  o.camera.top_half_height = 2.0;
  o.camera.top_fixed_centre = true;
  o.camera.top_centre_N = Eigen::Vector2d::Zero();
  Renderer r(o);
  StaticScene s;
  s.vessel.hull = test::test_hull();
  r.set_scene(s);
  FrameInput in;
  r.draw(in);
  const RgbImage level = r.read_rgb();
  in.pose.roll = 0.3;
  r.draw(in);
  const RgbImage rolled = r.read_rgb();
  EXPECT_GT(test::compare(level, rolled, 30).frac_over, 0.002);
  in.pose.roll = 0.0;
  in.pose.pitch = 0.3;
  r.draw(in);
  EXPECT_GT(test::compare(level, r.read_rgb(), 30).frac_over, 0.002);
}

TEST(RenderScene, ThrusterJetsScaleWithThrust) {
  RenderOptions o = small_options(CameraMode::top);
  o.hud = false;
  o.camera.top_half_height = 3.0;
  Renderer r(o);
  StaticScene s;
  s.vessel = test::test_vessel();
  r.set_scene(s);
  auto jet_pixels = [&](double t_stern) {
    const std::vector<double> thrust = {t_stern, t_stern, 0.0};
    FrameInput in;
    in.thrust = thrust;
    r.draw(in);
    const RgbImage& img = r.read_rgb();
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const std::uint8_t* p = img.at(x, y);
        if (p[1] > 180 && p[2] > 180 && p[0] < 150) ++n;  // cyan
      }
    return n;
  };
  const int none = jet_pixels(0.0), half = jet_pixels(50.0), full = jet_pixels(100.0);
  EXPECT_EQ(none, 0);
  EXPECT_GT(half, 50);
  EXPECT_GT(full, half + 30);
}

TEST(RenderScene, BadInputIsAClearError) {
  RenderOptions o = small_options(CameraMode::top);
  Renderer r(o);
  StaticScene s;
  s.vessel = test::test_vessel();
  r.set_scene(s);
  const std::vector<double> two = {1.0, 2.0};
  FrameInput in;
  in.thrust = two;
  EXPECT_THROW(r.draw(in), std::invalid_argument);
  in.thrust = {};
  in.pose.yaw = std::nan("");
  EXPECT_THROW(r.draw(in), std::invalid_argument);
  StaticScene bad;
  bad.quays = {{{{0.0, 0.0}, {1.0, 0.0}}, -1.0, 2.0}};
  EXPECT_THROW(r.set_scene(bad), std::invalid_argument);
  RenderOptions bo = o;
  bo.ocean.cells = 30;  // not a multiple of 4
  EXPECT_THROW(Renderer{bo}, std::invalid_argument);
}

TEST(RenderScene, OversizedFrameIsAContextError) {
  RenderOptions o = small_options(CameraMode::top);
  o.width = 100000;
  o.height = 100000;
  try {
    Renderer r(o);
    FAIL() << "expected a ContextError";
  } catch (const ContextError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("100000x100000"), std::string::npos) << msg;
    EXPECT_TRUE(msg.find("egl") != std::string::npos || msg.find("osmesa") != std::string::npos)
        << msg;
  }
}

}  // namespace
}  // namespace usvsim::render
