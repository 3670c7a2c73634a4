// MP4 (H.264, yuv420p, +faststart: plays in a browser) by piping raw rgb24 frames to ffmpeg:
//   ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - -c:v libx264 -pix_fmt yuv420p
//          -preset PRESET -crf CRF -movflags +faststart OUT
// Frames are copied (or read by the renderer straight) into a bounded ring of preallocated
// slots and written by a writer thread in the order pushed, so drawing the next frames
// overlaps ffmpeg taking the previous ones.
// GL's read-back (RGBA, bottom row first) is converted to yuv420p on that thread and goes to
// ffmpeg as -pix_fmt yuv420p (1.5 bytes a pixel through the pipe, no conversion in ffmpeg). Or
// the frame is converted on the GL side (Renderer::read_yuv420p_pipelined) and goes as it is;
// on llvmpipe that shader pass costs more than the conversion here (tools/bench/render.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "usvsim/render/image.hpp"

namespace usvsim::render {

// What push() takes: RgbImage (top row first), or GL's read-back as it comes (RGBA, bottom row
// first: Renderer::read_rgba_pipelined, or Renderer::read_rgba_into straight into the queue),
// flipped and converted by the writer, or YUV 4:2:0 planes (Renderer::read_yuv420p_pipelined),
// written as they are.
enum class Mp4Input { rgb24_top_down, rgba_bottom_up, yuv420p };

struct Mp4Options {
  std::string ffmpeg = "ffmpeg";  // program (searched on PATH); USVSIM_FFMPEG overrides
  // x264's fastest preset: at 1280x720 it takes about half the CPU of veryfast a frame
  // (rendering already needs most of two cores), for files about 3.8x larger (a 10 s
  // sea-state-4 clip at crf 23: 3.3 MB against 0.87 MB).
  std::string preset = "ultrafast";
  int crf = 23;
  Mp4Input input = Mp4Input::rgb24_top_down;
  int queue = 3;  // preallocated frame slots between push() and the writer thread, 2..16
};

// GL's RGBA rows (bottom row first, width * height * 4 bytes) to yuv420p planes, top row first
// (width * height * 3 / 2 bytes at `out`): ITU-R BT.601 limited range in 8-bit fixed point,
// chroma the mean of each 2 x 2 block. Width and height even.
void rgba_bottom_up_to_yuv420p(const std::uint8_t* rgba, int width, int height, std::uint8_t* out);

class Mp4Encoder {
 public:
  // Starts ffmpeg. Throws std::runtime_error if ffmpeg cannot be started ("ffmpeg not found
  // ..."), std::invalid_argument for odd sizes (yuv420p needs even ones) or fps <= 0.
  Mp4Encoder(const std::filesystem::path& out, int width, int height, double fps,
             const Mp4Options& opts = {});
  ~Mp4Encoder();  // closes if close() was not called (errors are printed, not thrown)
  Mp4Encoder(const Mp4Encoder&) = delete;
  Mp4Encoder& operator=(const Mp4Encoder&) = delete;

  // Queues one frame (must be width x height). Throws std::runtime_error if ffmpeg failed.
  void push(const RgbImage& frame);
  // Queues one frame of width * height RGBA pixels, bottom row first (Mp4Input::rgba_bottom_up
  // only; std::invalid_argument otherwise or for another size). Throws std::runtime_error if
  // ffmpeg failed.
  void push_rgba_bottom_up(const std::uint8_t* rgba, std::size_t bytes);
  // The same frame written by fill(slot, bytes) straight into the queue's next slot, without a
  // copy: e.g. [&](std::uint8_t* p, std::size_t n) { renderer.read_rgba_into(p, n); }, so
  // that GL's read-back is the frame's only copy before the writer's conversion. If fill
  // throws, nothing is queued (the slot is filled again by the next push).
  void push_rgba_bottom_up(const std::function<void(std::uint8_t*, std::size_t)>& fill);
  // Queues one frame of yuv420p planes, width * height * 3 / 2 bytes (Mp4Input::yuv420p only;
  // std::invalid_argument otherwise or for another size). Throws std::runtime_error if ffmpeg
  // failed.
  void push_yuv420p(const std::uint8_t* yuv, std::size_t bytes);
  // Flushes, waits for ffmpeg and throws std::runtime_error (with ffmpeg's messages) if it
  // did not exit cleanly.
  void close();
  long frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  long frames_ = 0;
};

}  // namespace usvsim::render
