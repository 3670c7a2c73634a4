// The PNG codec: round trips, a third-party decoder and encoder (ffmpeg) agree with it, and
// broken files are clear errors naming the file.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>

#include "render/test_scene.hpp"
#include "usvsim/render/image.hpp"

namespace usvsim::render {
namespace {

RgbImage noise_image(int w, int h, unsigned seed) {
  RgbImage img(w, h);
  std::mt19937 rng(seed);
  for (auto& b : img.data) b = static_cast<std::uint8_t>(rng() & 0xff);
  return img;
}

bool have_program(const char* name) {
  const std::string cmd = std::string("command -v ") + name + " > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

TEST(RenderPng, RoundTripIsExact) {
  const auto dir = test::tmp_dir();
  for (int level : {0, 1, 9}) {
    const RgbImage img = noise_image(37, 23, static_cast<unsigned>(level) + 1);
    const auto f = dir / ("roundtrip" + std::to_string(level) + ".png");
    write_png(f, img, level);
    const RgbImage back = read_png(f);
    EXPECT_EQ(back.width, img.width);
    EXPECT_EQ(back.height, img.height);
    EXPECT_EQ(back.data, img.data);
  }
}

// ffmpeg decodes what we write, and we decode what ffmpeg writes (its encoder uses the
// adaptive filters, Paeth included, and RGBA here).
TEST(RenderPng, AgreesWithFfmpeg) {
  if (!have_program("ffmpeg")) GTEST_SKIP() << "ffmpeg is not on PATH: no third-party PNG codec";
  const auto dir = test::tmp_dir();
  const RgbImage img = noise_image(64, 48, 7);
  write_png(dir / "ours.png", img);
  const std::string to_raw = "ffmpeg -v error -y -i '" + (dir / "ours.png").string() +
                             "' -f rawvideo -pix_fmt rgb24 '" + (dir / "ours.rgb").string() + "'";
  ASSERT_EQ(std::system(to_raw.c_str()), 0);
  const std::string raw = test::read_bytes(dir / "ours.rgb");
  EXPECT_EQ(std::vector<std::uint8_t>(raw.begin(), raw.end()), img.data);

  const std::string to_png = "ffmpeg -v error -y -i '" + (dir / "ours.png").string() +
                             "' -pix_fmt rgba '" + (dir / "theirs.png").string() + "'";
  ASSERT_EQ(std::system(to_png.c_str()), 0);
  EXPECT_EQ(read_png(dir / "theirs.png").data, img.data);
}

TEST(RenderPng, BrokenFilesAreClearErrors) {
  const auto dir = test::tmp_dir();
  const auto good = dir / "good.png";
  write_png(good, noise_image(16, 16, 3));
  const std::string bytes = test::read_bytes(good);
  ASSERT_GT(bytes.size(), 60u);
  auto expect_error = [&](const std::string& content, const std::string& what) {
    const auto f = dir / "broken.png";
    std::ofstream(f, std::ios::binary) << content;
    try {
      read_png(f);
      ADD_FAILURE() << "no error for " << what;
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("broken.png"), std::string::npos) << msg;
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
    }
  };
  expect_error("GIF89a", "signature");
  std::string bad_crc = bytes;
  bad_crc[20] = static_cast<char>(bad_crc[20] ^ 0x55);  // inside IHDR's data
  expect_error(bad_crc, "CRC");
  expect_error(bytes.substr(0, bytes.size() - 20), "truncated");
  EXPECT_THROW(read_png(dir / "does-not-exist.png"), std::runtime_error);
  EXPECT_THROW(write_png(dir / "no-such-dir" / "x.png", noise_image(4, 4, 1)), std::runtime_error);
}

// A small PNG fits the stream's buffer and reaches the file only when it is closed: a full disk
// there is an error too.
TEST(RenderPng, AFullDiskIsAnError) {
  if (!std::ifstream("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  EXPECT_THROW(write_png("/dev/full", noise_image(4, 4, 1)), std::runtime_error);
}

}  // namespace
}  // namespace usvsim::render
