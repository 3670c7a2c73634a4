// MP4 through ffmpeg: ffprobe reads back the frame count, size, rate, codec and pixel format;
// a missing or failing ffmpeg is a clear error.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "render/test_scene.hpp"
#include "usvsim/render/renderer.hpp"
#include "usvsim/render/video.hpp"

namespace usvsim::render {
namespace {

bool have_program(const char* name) {
  const std::string cmd = std::string("command -v ") + name + " > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

std::string run(const std::string& cmd) {
  std::string out;
  if (std::FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    ::pclose(p);
  }
  return out;
}

TEST(RenderVideo, Mp4HasTheFramesSizeAndRate) {
  if (!have_program("ffmpeg") || !have_program("ffprobe"))
    GTEST_SKIP() << "ffmpeg/ffprobe not on PATH: MP4 output cannot be made or checked here";
  ::unsetenv("USVSIM_FFMPEG");
  const auto out = test::tmp_dir() / "run.mp4";
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.camera.mode = CameraMode::top;
  Renderer r(o);
  StaticScene s;
  s.vessel = test::test_vessel();
  r.set_scene(s);
  constexpr int kFrames = 36;
  constexpr double kFps = 12.0;
  {
    Mp4Encoder enc(out, o.width, o.height, kFps);
    for (int k = 0; k < kFrames; ++k) {
      FrameInput in;
      in.t = k / kFps;
      in.pose.yaw = 0.1 * k;
      r.draw(in);
      enc.push(r.read_rgb());
    }
    EXPECT_EQ(enc.frames(), kFrames);
    enc.close();
  }
  const std::string json =
      run("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
          "stream=codec_name,pix_fmt,width,height,r_frame_rate,nb_read_frames -of json '" +
          out.string() + "'");
  const auto j = nlohmann::json::parse(json, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << json;
  ASSERT_EQ(j["streams"].size(), 1u) << json;
  const auto& st = j["streams"][0];
  EXPECT_EQ(st["codec_name"], "h264");
  EXPECT_EQ(st["pix_fmt"], "yuv420p");
  EXPECT_EQ(st["width"], 320);
  EXPECT_EQ(st["height"], 240);
  EXPECT_EQ(st["r_frame_rate"], "12/1");
  EXPECT_EQ(st["nb_read_frames"], std::to_string(kFrames));
}

// `render --duration D --fps f` writes N = round(D f) frames and a container that lasts N/f,
// as ffprobe counts them (usvsim 0.1 wrote 151 frames, 5.033 s, for 5 s at 30 frames/s).
TEST(RenderVideo, ClipHasDurationTimesFpsFramesExactly) {
  if (!have_program("ffmpeg") || !have_program("ffprobe"))
    GTEST_SKIP() << "ffmpeg/ffprobe are not on PATH";
  const std::filesystem::path exe = std::filesystem::path(USVSIM_BINARY_DIR) / "bin" / "usvsim";
  const auto out = test::tmp_dir() / "exact.mp4";
  std::filesystem::remove(out);
  const std::string cmd = "'" + exe.string() + "' render '" + USVSIM_SOURCE_DIR +
                          "/scenarios/paper/calm.yaml' --size 160x120 --fps 30 --duration 1 "
                          "--quiet --out '" +
                          out.string() + "' > /dev/null 2>&1; echo $?";
  ASSERT_EQ(run(cmd), "0\n") << cmd;
  const std::string json =
      run("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
          "stream=nb_read_frames:format=duration -of json '" +
          out.string() + "'");
  const auto j = nlohmann::json::parse(json, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << json;
  EXPECT_EQ(j["streams"][0]["nb_read_frames"], "30") << json;
  // The MP4 muxer stores durations in its time base (1/15360 s for 30 frames/s): exact.
  EXPECT_NEAR(std::stod(j["format"]["duration"].get<std::string>()), 1.0, 1e-6) << json;
}

TEST(RenderVideo, MissingFfmpegIsAClearError) {
  ::unsetenv("USVSIM_FFMPEG");
  Mp4Options opts;
  opts.ffmpeg = "/nonexistent/usvsim-ffmpeg";
  try {
    Mp4Encoder enc(test::tmp_dir() / "never.mp4", 64, 64, 30.0, opts);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
}

TEST(RenderVideo, FailingFfmpegIsAClearError) {
  if (!have_program("ffmpeg")) GTEST_SKIP() << "ffmpeg is not on PATH";
  ::unsetenv("USVSIM_FFMPEG");
  RgbImage frame(64, 64);
  try {
    Mp4Encoder enc(test::tmp_dir() / "no-such-dir" / "x.mp4", 64, 64, 30.0);
    for (int k = 0; k < 10; ++k) enc.push(frame);
    enc.close();
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos) << e.what();
  }
}

TEST(RenderVideo, BadArgumentsAreRejected) {
  EXPECT_THROW(Mp4Encoder(test::tmp_dir() / "odd.mp4", 321, 240, 30.0), std::invalid_argument);
  EXPECT_THROW(Mp4Encoder(test::tmp_dir() / "rate.mp4", 320, 240, 0.0), std::invalid_argument);
  if (!have_program("ffmpeg")) return;
  Mp4Encoder enc(test::tmp_dir() / "size.mp4", 64, 64, 30.0);
  EXPECT_THROW(enc.push(RgbImage(32, 32)), std::invalid_argument);
}

}  // namespace
}  // namespace usvsim::render
