// MP4 through ffmpeg: ffprobe reads back the frame count, size, rate, codec and pixel format;
// a missing or failing ffmpeg is a clear error.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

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

// ffmpeg and ffprobe on PATH, and USVSIM_FFMPEG unset so that the encoder finds that ffmpeg.
bool have_ffmpeg() {
  ::unsetenv("USVSIM_FFMPEG");
  return have_program("ffmpeg") && have_program("ffprobe");
}

// ffprobe's counted-frame report on the first video stream of `file`: the -show_entries list
// and the -of writer.
std::string ffprobe(const std::filesystem::path& file, const std::string& entries,
                    const std::string& writer = "json") {
  return run("ffprobe -v error -count_frames -select_streams v:0 -show_entries " + entries +
             " -of " + writer + " '" + file.string() + "'");
}

// A width x height renderer looking down on the test vessel.
struct TopView {
  RenderOptions o;
  Renderer r;
  TopView(int width, int height) : o(top_options(width, height)), r(o) {
    StaticScene s;
    s.vessel = test::test_vessel();
    r.set_scene(s);
  }
  static RenderOptions top_options(int width, int height) {
    RenderOptions o;
    o.width = width;
    o.height = height;
    o.camera.mode = CameraMode::top;
    return o;
  }
};

// ITU-R BT.601, limited range, of an RGB triple in [0, 1]: Y, and Cb, Cr of a block mean.
double bt601_y(const double* c) {
  return 16.0 + 219.0 * (0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2]);
}
double bt601_u(const double* m) {
  return 128.0 + 224.0 * (-0.168736 * m[0] - 0.331264 * m[1] + 0.5 * m[2]);
}
double bt601_v(const double* m) {
  return 128.0 + 224.0 * (0.5 * m[0] - 0.418688 * m[1] - 0.081312 * m[2]);
}

TEST(RenderVideo, Mp4HasTheFramesSizeAndRate) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not on PATH: MP4 output cannot be checked";
  const auto out = test::tmp_dir() / "run.mp4";
  TopView view(320, 240);
  const RenderOptions& o = view.o;
  Renderer& r = view.r;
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
      ffprobe(out, "stream=codec_name,pix_fmt,width,height,r_frame_rate,nb_read_frames");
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
// as ffprobe counts them (not, say, 151 frames and 5.033 s for 5 s at 30 frames/s).
TEST(RenderVideo, ClipHasDurationTimesFpsFramesExactly) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe are not on PATH";
  const std::filesystem::path exe = std::filesystem::path(USVSIM_BINARY_DIR) / "bin" / "usvsim";
  const auto out = test::tmp_dir() / "exact.mp4";
  std::filesystem::remove(out);
  const std::string cmd = "'" + exe.string() + "' render '" + USVSIM_SOURCE_DIR +
                          "/scenarios/paper/calm.yaml' --size 160x120 --fps 30 --duration 1 "
                          "--quiet --out '" +
                          out.string() + "' > /dev/null 2>&1; echo $?";
  ASSERT_EQ(run(cmd), "0\n") << cmd;
  const std::string json = ffprobe(out, "stream=nb_read_frames:format=duration");
  const auto j = nlohmann::json::parse(json, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << json;
  EXPECT_EQ(j["streams"][0]["nb_read_frames"], "30") << json;
  // The MP4 muxer stores durations in its time base (1/15360 s for 30 frames/s): exact.
  EXPECT_NEAR(std::stod(j["format"]["duration"].get<std::string>()), 1.0, 1e-6) << json;
}

// The pipelined read-back returns each frame one call later, in the order drawn, byte for byte
// what read_rgb() gives (GL's RGBA rows, bottom first), and the last one from read_rgba_drain().
TEST(RenderVideo, PipelinedReadBackIsReadRgbOneFrameLate) {
  TopView view(96, 64);
  const RenderOptions& o = view.o;
  Renderer& r = view.r;
  const auto w = static_cast<std::size_t>(o.width), h = static_cast<std::size_t>(o.height);
  ASSERT_EQ(r.rgba_bytes(), 4 * w * h);
  std::vector<RgbImage> want;
  std::vector<std::vector<std::uint8_t>> got;
  auto keep = [&](const std::uint8_t* p) {
    if (p != nullptr) got.emplace_back(p, p + r.rgba_bytes());
  };
  constexpr int kFrames = 5;
  for (int k = 0; k < kFrames; ++k) {
    FrameInput in;
    in.t = 0.1 * k;
    in.pose.yaw = 0.4 * k;  // every frame differs
    in.pose.p_NB = {0.5 * k, -0.3 * k, 0.0};
    r.draw(in);
    want.push_back(r.read_rgb());
    const std::uint8_t* prev = r.read_rgba_pipelined();
    EXPECT_EQ(prev == nullptr, k == 0) << k;
    keep(prev);
  }
  keep(r.read_rgba_drain());
  EXPECT_EQ(r.read_rgba_drain(), nullptr);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    long differ = 0;
    for (std::size_t y = 0; y < h; ++y)
      for (std::size_t x = 0; x < w; ++x)
        for (std::size_t c = 0; c < 3; ++c)
          differ += got[k][4 * (w * (h - 1 - y) + x) + c] != want[k].data[3 * (w * y + x) + c];
    EXPECT_EQ(differ, 0) << "frame " << k;
  }
  for (std::size_t k = 1; k < want.size(); ++k) EXPECT_NE(want[k].data, want[k - 1].data) << k;
}

// read_rgba_into: the frame just drawn, byte for byte read_rgb()'s pixels as GL's RGBA rows
// (bottom first), into the caller's memory; a wrong size is rejected. On Mesa's CPU
// rasterisers (what the render tests run on here) reads_wait_for_frame() says so.
TEST(RenderVideo, ReadRgbaIntoIsReadRgbBottomUp) {
  TopView view(96, 64);
  const RenderOptions& o = view.o;
  Renderer& r = view.r;
  const auto w = static_cast<std::size_t>(o.width), h = static_cast<std::size_t>(o.height);
  std::vector<std::uint8_t> got(r.rgba_bytes(), 7);
  for (int k = 0; k < 3; ++k) {
    FrameInput in;
    in.pose.yaw = 0.5 * k;
    in.pose.p_NB = {1.0 * k, -0.5, 0.0};
    r.draw(in);
    r.read_rgba_into(got.data(), got.size());
    const RgbImage want = r.read_rgb();
    long differ = 0;
    for (std::size_t y = 0; y < h; ++y)
      for (std::size_t x = 0; x < w; ++x) {
        const std::uint8_t* g = &got[4 * (w * (h - 1 - y) + x)];
        for (std::size_t c = 0; c < 3; ++c) differ += g[c] != want.data[3 * (w * y + x) + c];
      }
    EXPECT_EQ(differ, 0) << "frame " << k;
  }
  EXPECT_THROW(r.read_rgba_into(got.data(), got.size() - 4), std::invalid_argument);
  const std::string who = r.context().description();
  const bool cpu =
      who.find("llvmpipe") != std::string::npos || who.find("softpipe") != std::string::npos;
  EXPECT_EQ(r.reads_wait_for_frame(), cpu) << who;
}

// The MP4 at `out` has `frames` frames and its first is upright: close to `first` (H.264 at
// crf 23 is lossy, a mean error of a few levels) and much closer than to `first` upside down.
void expect_upright_mp4(const std::filesystem::path& out, const RgbImage& first, int frames) {
  const std::string count = ffprobe(out, "stream=nb_read_frames", "csv=p=0");
  EXPECT_EQ(count, std::to_string(frames) + "\n");
  const std::string raw =
      run("ffmpeg -v error -i '" + out.string() + "' -frames:v 1 -f rawvideo -pix_fmt rgb24 -");
  ASSERT_EQ(raw.size(), first.data.size());
  const auto w = static_cast<std::size_t>(first.width), h = static_cast<std::size_t>(first.height);
  double upright = 0.0, flipped = 0.0;
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t i = 0; i < 3 * w; ++i) {
      const int v = static_cast<unsigned char>(raw[3 * w * y + i]);
      upright += std::abs(v - first.data[3 * w * y + i]);
      flipped += std::abs(v - first.data[3 * w * (h - 1 - y) + i]);
    }
  upright /= static_cast<double>(raw.size());
  flipped /= static_cast<double>(raw.size());
  EXPECT_LT(upright, 6.0);
  EXPECT_GT(flipped, 2.0 * upright + 2.0) << "upright " << upright;
}

// How the frames reach the encoder: pipelined GL rows or YUV pass' planes, or GL's rows read
// straight into the encoder's queue (read_rgba_into through push_rgba_bottom_up's fill).
enum class Path { gl_rows, yuv_pass, into_queue };

// A 10-frame clip through ffmpeg by `path`: the frame count and the picture upright.
void check_pipelined_mp4(Path path) {
  const bool yuv = path == Path::yuv_pass;
  const auto out = test::tmp_dir() / (yuv ? "yuv.mp4" : "gl_rows.mp4");
  TopView view(160, 96);
  const RenderOptions& o = view.o;
  Renderer& r = view.r;
  constexpr int kFrames = 10;
  RgbImage first;
  {
    Mp4Options mo;
    mo.input = yuv ? Mp4Input::yuv420p : Mp4Input::rgba_bottom_up;
    Mp4Encoder enc(out, o.width, o.height, 10.0, mo);
    EXPECT_THROW(enc.push(RgbImage(o.width, o.height)), std::invalid_argument);
    for (int k = 0; k < kFrames; ++k) {
      FrameInput in;
      in.t = 0.1 * k;
      in.pose.yaw = 0.3 + 0.05 * k;
      in.pose.p_NB = {2.0, -3.0, 0.0};  // off centre: the picture is not symmetric
      r.draw(in);
      if (k == 0) first = r.read_rgb();
      if (path == Path::into_queue) {
        enc.push_rgba_bottom_up([&](std::uint8_t* p, std::size_t n) { r.read_rgba_into(p, n); });
      } else if (yuv) {
        if (const std::uint8_t* p = r.read_yuv420p_pipelined())
          enc.push_yuv420p(p, r.yuv420p_bytes());
      } else if (const std::uint8_t* p = r.read_rgba_pipelined()) {
        enc.push_rgba_bottom_up(p, r.rgba_bytes());
      }
    }
    if (yuv) {
      if (const std::uint8_t* p = r.read_yuv420p_drain()) enc.push_yuv420p(p, r.yuv420p_bytes());
      EXPECT_THROW(enc.push_yuv420p(first.data.data(), 7), std::invalid_argument);
      EXPECT_THROW(enc.push_rgba_bottom_up(first.data.data(), r.rgba_bytes()),
                   std::invalid_argument);
    } else {
      if (const std::uint8_t* p = r.read_rgba_drain()) enc.push_rgba_bottom_up(p, r.rgba_bytes());
      EXPECT_THROW(enc.push_rgba_bottom_up(first.data.data(), 7), std::invalid_argument);
      // A fill that throws queues nothing (the count below stays kFrames).
      EXPECT_THROW(enc.push_rgba_bottom_up(
                       [](std::uint8_t*, std::size_t) { throw std::runtime_error("no frame"); }),
                   std::runtime_error);
    }
    EXPECT_EQ(enc.frames(), kFrames);
    enc.close();
  }
  expect_upright_mp4(out, first, kFrames);
}

TEST(RenderVideo, Mp4FromGlRowsIsUprightWithAllFrames) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe are not on PATH";
  check_pipelined_mp4(Path::gl_rows);
}

TEST(RenderVideo, Mp4FromYuvPassIsUprightWithAllFrames) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe are not on PATH";
  check_pipelined_mp4(Path::yuv_pass);
}

TEST(RenderVideo, Mp4FromGlRowsReadIntoTheQueueIsUprightWithAllFrames) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe are not on PATH";
  check_pipelined_mp4(Path::into_queue);
}

// The YUV pass against the same conversion done here in double from read_rgb()'s frame
// (ITU-R BT.601, limited range; chroma the mean of each 2 x 2 block). Y within 1 level (the
// shader's float arithmetic and the rounding to 8 bits); U and V within 2: the bilinear fetch
// that averages the 2 x 2 block returns an 8-bit value itself (half a level of error before
// the conversion, times at most 224/255), then the result is rounded again.
TEST(RenderVideo, YuvPassIsTheBt601ConversionOfTheFrame) {
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  Renderer r(o);
  r.set_scene(test::test_scene());
  ASSERT_TRUE(r.yuv420p_supported());
  const auto w = static_cast<std::size_t>(o.width), h = static_cast<std::size_t>(o.height);
  ASSERT_EQ(r.yuv420p_bytes(), w * h * 3 / 2);
  const HeightGridFn waves = test::AiryWave{}.provider();
  FrameInput in;
  in.t = 3.0;
  in.heights = &waves;
  in.pose.yaw = 0.7;
  r.draw(in);
  const RgbImage rgb = r.read_rgb();
  EXPECT_EQ(r.read_yuv420p_pipelined(), nullptr);
  const std::uint8_t* p = r.read_yuv420p_drain();
  ASSERT_NE(p, nullptr);
  const std::vector<std::uint8_t> yuv(p, p + r.yuv420p_bytes());
  auto px = [&](std::size_t x, std::size_t y, int c) {
    return rgb.data[3 * (w * y + x) + static_cast<std::size_t>(c)] / 255.0;
  };
  int worst_y = 0, worst_c = 0;
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const double c[3] = {px(x, y, 0), px(x, y, 1), px(x, y, 2)};
      worst_y =
          std::max(worst_y, static_cast<int>(std::abs(yuv[w * y + x] - std::lround(bt601_y(c)))));
    }
  const std::size_t cw = w / 2, chh = h / 2;
  for (std::size_t y = 0; y < chh; ++y)
    for (std::size_t x = 0; x < cw; ++x) {
      double m[3] = {0.0, 0.0, 0.0};
      for (int c = 0; c < 3; ++c)
        m[c] = 0.25 * (px(2 * x, 2 * y, c) + px(2 * x + 1, 2 * y, c) + px(2 * x, 2 * y + 1, c) +
                       px(2 * x + 1, 2 * y + 1, c));
      const double u = bt601_u(m), v = bt601_v(m);
      const int du = std::abs(yuv[w * h + cw * y + x] - static_cast<int>(std::lround(u)));
      const int dv =
          std::abs(yuv[w * h + cw * chh + cw * y + x] - static_cast<int>(std::lround(v)));
      worst_c = std::max({worst_c, du, dv});
    }
  EXPECT_LE(worst_y, 1);
  EXPECT_LE(worst_c, 2);
  // Sizes the pass cannot pack are refused, not garbled.
  RenderOptions odd = o;
  odd.width = 324;
  Renderer r2(odd);
  EXPECT_FALSE(r2.yuv420p_supported());
  r2.set_scene({});
  r2.draw(FrameInput{});
  EXPECT_THROW(r2.read_yuv420p_pipelined(), std::invalid_argument);
}

// The writer thread's conversion of GL's rows against BT.601 in double: Y within 1 level (the
// 8-bit fixed-point coefficients are off by at most 1/512 of their value, plus rounding), Cb
// and Cr within 1 as well (the block sums carry two more bits); the rows come out top first.
TEST(RenderVideo, GlRowsToYuv420pIsBt601) {
  constexpr int w = 6, h = 4;
  std::vector<std::uint8_t> rgba(4 * w * h);
  for (std::size_t i = 0; i < rgba.size(); ++i)
    rgba[i] = static_cast<std::uint8_t>((i * 97 + 13 * (i / 4)) % 256);  // arbitrary colours
  std::vector<std::uint8_t> yuv(w * h * 3 / 2);
  rgba_bottom_up_to_yuv420p(rgba.data(), w, h, yuv.data());
  auto px = [&](int x, int y, int c) {  // image row y, top first
    return rgba[static_cast<std::size_t>(4 * (w * (h - 1 - y) + x) + c)] / 255.0;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double c[3] = {px(x, y, 0), px(x, y, 1), px(x, y, 2)};
      const double want = bt601_y(c);
      EXPECT_LE(std::abs(yuv[static_cast<std::size_t>(w * y + x)] - want), 1.0) << x << "," << y;
    }
  for (int y = 0; y < h / 2; ++y)
    for (int x = 0; x < w / 2; ++x) {
      double m[3];
      for (int c = 0; c < 3; ++c)
        m[c] = 0.25 * (px(2 * x, 2 * y, c) + px(2 * x + 1, 2 * y, c) + px(2 * x, 2 * y + 1, c) +
                       px(2 * x + 1, 2 * y + 1, c));
      const double u = bt601_u(m), v = bt601_v(m);
      const std::size_t k = static_cast<std::size_t>((w / 2) * y + x);
      EXPECT_LE(std::abs(yuv[w * h + k] - u), 1.0) << x << "," << y;
      EXPECT_LE(std::abs(yuv[w * h + (w / 2) * (h / 2) + k] - v), 1.0) << x << "," << y;
    }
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
