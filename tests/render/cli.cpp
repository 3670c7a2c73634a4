// `usvsim render` end to end: a paper scenario, a few frames as PNG and MP4.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/test_scene.hpp"
#include "usvsim/model.hpp"
#include "usvsim/render/render_run.hpp"

namespace usvsim::render {
namespace {

const std::filesystem::path kExe = std::filesystem::path(USVSIM_BINARY_DIR) / "bin" / "usvsim";

int run(const std::string& cmd) { return std::system((cmd + " > /dev/null 2>&1").c_str()); }

TEST(RenderCli, RendersAPaperScenario) {
  if (!std::filesystem::exists(kExe)) GTEST_SKIP() << kExe << " not built";
  const auto dir = test::tmp_dir() / "cli";
  std::filesystem::remove_all(dir);
  const std::string base = "'" + kExe.string() + "' render '" + USVSIM_SOURCE_DIR +
                           "/scenarios/paper/current_waves.yaml' --size 320x240 --fps 10 "
                           "--start 2 --duration 0.5 --frames '" +
                           (dir / "frames").string() + "'";
  ASSERT_EQ(run(base + " --quiet"), 0) << base;
  // 0.5 s at 10 frames/s is round(0.5 * 10) = 5 frames, at t = 2.0, 2.1, ..., 2.4 s.
  for (int k = 0; k < 5; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", k);
    const RgbImage img = read_png(dir / "frames" / name);
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 240);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "frames" / "frame_000005.png"));
  if (run("command -v ffmpeg") == 0) {
    EXPECT_EQ(run(base + " --quiet --camera top --out '" + (dir / "run.mp4").string() + "'"), 0);
    EXPECT_GT(std::filesystem::file_size(dir / "run.mp4"), 1000u);
  }
  // A bad size is a usage error (exit 2), a missing scenario a scenario error.
  EXPECT_NE(run(base + " --size 321x240 --out '" + (dir / "odd.mp4").string() + "'"), 0);
  EXPECT_NE(run("'" + kExe.string() + "' render no-such-scenario.yaml --frames " + dir.string()),
            0);
}

// The library entry point: round(duration * fps) frames at start + k / fps, to within half a
// physics step.
TEST(RenderCli, RenderRunTimesFramesExactly) {
  auto model =
      compile(load_scenario(std::string(USVSIM_SOURCE_DIR) + "/scenarios/paper/calm.yaml"));
  RenderRunOptions o;
  o.render.width = 160;
  o.render.height = 120;
  o.frames = test::tmp_dir() / "run_frames";
  o.fps = 10.0;
  o.start = 1.0;
  o.duration = 0.5;
  std::vector<double> times;
  o.progress = [&](long, double t) { times.push_back(t); };
  const RenderRunResult r = render_run(model, o);
  ASSERT_EQ(r.frames, 5);
  ASSERT_EQ(times.size(), 5u);
  const double half_dt = 0.5 * model->timing.dt;
  for (std::size_t k = 0; k < times.size(); ++k)
    EXPECT_NEAR(times[k], 1.0 + 0.1 * static_cast<double>(k), half_dt + 1e-12);
  EXPECT_FALSE(r.run.failed) << r.run.failure_reason;
  EXPECT_THROW(render_run(model, RenderRunOptions{}), std::invalid_argument);  // no output
}

}  // namespace
}  // namespace usvsim::render
