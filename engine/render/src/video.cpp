#include "usvsim/render/video.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace usvsim::render {

// ITU-R BT.601, limited range, in the usual 8-bit fixed-point form (coefficients x 256,
// rounded: 66, 129, 25 for Y; -38, -74, 112 and 112, -94, -18 for Cb and Cr); chroma from the
// sum of each 2 x 2 block (hence x 1024). C++20's >> on a negative int is arithmetic.
namespace {

// A pixel's RGBA bytes read as one 32-bit word (may_alias: the frame is a byte buffer).
using Pixel [[gnu::may_alias]] = std::uint32_t;
constexpr bool kLittle = std::endian::native == std::endian::little;
constexpr unsigned kShiftR = kLittle ? 0 : 24, kShiftG = kLittle ? 8 : 16,
                   kShiftB = kLittle ? 16 : 8;

// One pair of image rows (p0 above p1): their Y rows, and the pair's U and V row. Plain loops
// over whole pixels, which the compiler vectorises (Y fits 16-bit lanes: 66 r + 129 g + 25 b
// + 128 <= 56228).
[[gnu::always_inline]] inline void yuv_row_pair(const Pixel* __restrict p0,
                                                const Pixel* __restrict p1, std::size_t w,
                                                std::uint8_t* __restrict y0,
                                                std::uint8_t* __restrict y1,
                                                std::uint8_t* __restrict u,
                                                std::uint8_t* __restrict v) {
  auto luma = [](std::uint32_t p) {
    const std::uint32_t r = (p >> kShiftR) & 0xff, g = (p >> kShiftG) & 0xff,
                        b = (p >> kShiftB) & 0xff;
    return static_cast<std::uint8_t>(((66 * r + 129 * g + 25 * b + 128) >> 8) + 16);
  };
  for (std::size_t x = 0; x < w; ++x) {
    y0[x] = luma(p0[x]);
    y1[x] = luma(p1[x]);
  }
  for (std::size_t x = 0; x < w / 2; ++x) {
    const std::uint32_t a = p0[2 * x], b = p0[2 * x + 1], c = p1[2 * x], d = p1[2 * x + 1];
    auto sum = [&](unsigned s) {
      return static_cast<int>(((a >> s) & 0xff) + ((b >> s) & 0xff) + ((c >> s) & 0xff) +
                              ((d >> s) & 0xff));
    };
    const int rs = sum(kShiftR), gs = sum(kShiftG), bs = sum(kShiftB);
    u[x] = static_cast<std::uint8_t>(((-38 * rs - 74 * gs + 112 * bs + 512) >> 10) + 128);
    v[x] = static_cast<std::uint8_t>(((112 * rs - 94 * gs - 18 * bs + 512) >> 10) + 128);
  }
}

[[gnu::always_inline]] inline void yuv_frame(const std::uint8_t* rgba, std::size_t w, std::size_t h,
                                             std::uint8_t* out) {
  std::uint8_t* u_plane = out + w * h;
  std::uint8_t* v_plane = u_plane + (w / 2) * (h / 2);
  for (std::size_t y = 0; y < h; y += 2) {
    // Image rows y and y + 1 (GL rows bottom first).
    const auto* r0 = reinterpret_cast<const Pixel*>(rgba + 4 * w * (h - 1 - y));
    const auto* r1 = reinterpret_cast<const Pixel*>(rgba + 4 * w * (h - 2 - y));
    yuv_row_pair(r0, r1, w, out + w * y, out + w * (y + 1), u_plane + (w / 2) * (y / 2),
                 v_plane + (w / 2) * (y / 2));
  }
}

void yuv_frame_default(const std::uint8_t* rgba, std::size_t w, std::size_t h, std::uint8_t* out) {
  yuv_frame(rgba, w, h, out);
}

#if defined(__x86_64__) || defined(__i386__)
// The same loops compiled for AVX2 (twice the lanes: 0.8 against 1.7 ms a 1280x720 frame on
// the Xeon of tools/bench), chosen at run time.
[[gnu::target("avx2")]] void yuv_frame_avx2(const std::uint8_t* rgba, std::size_t w, std::size_t h,
                                            std::uint8_t* out) {
  yuv_frame(rgba, w, h, out);
}
#endif

}  // namespace

void rgba_bottom_up_to_yuv420p(const std::uint8_t* rgba, int width, int height, std::uint8_t* out) {
  const auto w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
#if defined(__x86_64__) || defined(__i386__)
  static const bool avx2 = __builtin_cpu_supports("avx2") != 0;
  if (avx2) return yuv_frame_avx2(rgba, w, h, out);
#endif
  yuv_frame_default(rgba, w, h, out);
}

struct Mp4Encoder::Impl {
  int width = 0, height = 0;
  std::filesystem::path out;
  std::string program;
  pid_t pid = -1;
  int fd = -1;  // write end of ffmpeg's stdin
  std::filesystem::path log;
  bool closed = false;
  Mp4Input input = Mp4Input::rgb24_top_down;

  // A bounded ring of preallocated frame slots between push() (producer) and the writer
  // thread (consumer): no allocation per frame, frames written in the order pushed.
  std::mutex m;
  std::condition_variable cv;
  std::vector<std::vector<std::uint8_t>> slot;
  std::vector<std::uint8_t> packed;  // rgba_bottom_up: the writer thread's yuv420p frame
  std::vector<char> full;
  std::size_t next_push = 0;
  bool done = false;
  std::string write_error;  // set by the writer thread
  std::thread writer;

  void writer_loop() {
    // A dead ffmpeg must give EPIPE here, not a SIGPIPE that kills the process: block the
    // signal on this thread only (a pending thread-directed SIGPIPE dies with the thread).
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::size_t k = 0;
    for (;;) {
      {
        std::unique_lock lk(m);
        cv.wait(lk, [&] { return full[k] != 0 || done; });
        if (full[k] == 0) return;  // done and drained
      }
      const std::uint8_t* p = slot[k].data();
      std::size_t left = slot[k].size();
      if (input == Mp4Input::rgba_bottom_up) {
        // GL's rows to yuv420p here on the writer thread, one pass that ffmpeg would otherwise
        // make through swscale after the flip and pack (1.2 ms a frame less of ffmpeg's CPU at
        // 1280x720, and 1.5 instead of 3 bytes a pixel through the pipe).
        rgba_bottom_up_to_yuv420p(p, width, height, packed.data());
        p = packed.data();
        left = packed.size();
      }
      std::string err;
      while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
          if (errno == EINTR) continue;
          err = errno == EPIPE ? "ffmpeg stopped reading frames" : std::strerror(errno);
          break;
        }
        p += n;
        left -= static_cast<std::size_t>(n);
      }
      {
        std::lock_guard lk(m);
        full[k] = 0;
        if (!err.empty() && write_error.empty()) write_error = err;
      }
      cv.notify_all();
      if (!err.empty()) {
        // Keep consuming (discarding) so that push() never blocks forever.
        std::unique_lock lk(m);
        for (;;) {
          cv.wait(lk, [&] { return done || std::find(full.begin(), full.end(), 1) != full.end(); });
          std::fill(full.begin(), full.end(), 0);
          cv.notify_all();
          if (done) return;
        }
      }
      k = (k + 1) % slot.size();
    }
  }

  // Waits for the next slot to be free and returns it (throws if ffmpeg failed).
  std::vector<std::uint8_t>& acquire() {
    std::unique_lock lk(m);
    cv.wait(lk, [&] { return full[next_push] == 0; });
    if (!write_error.empty()) {
      lk.unlock();
      const std::string err = finish();
      throw std::runtime_error(err.empty() ? "ffmpeg failed" : err);
    }
    return slot[next_push];  // ours until release() marks it full
  }
  void release() {
    {
      std::lock_guard lk(m);
      full[next_push] = 1;
    }
    cv.notify_all();
    next_push = (next_push + 1) % slot.size();
  }

  std::string log_tail() const {
    std::ifstream is(log);
    std::stringstream ss;
    ss << is.rdbuf();
    std::string s = ss.str();
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    if (s.size() > 2000) s = "..." + s.substr(s.size() - 2000);
    return s.empty() ? std::string("(no output)") : s;
  }

  // Stops the writer, closes the pipe, waits for ffmpeg. Returns an error message or "".
  std::string finish() {
    if (closed) return {};
    closed = true;
    {
      std::lock_guard lk(m);
      done = true;
    }
    cv.notify_all();
    if (writer.joinable()) writer.join();
    if (fd >= 0) ::close(fd);
    fd = -1;
    int status = 0;
    pid_t r;
    do {
      r = ::waitpid(pid, &status, 0);
    } while (r < 0 && errno == EINTR);
    std::string err;
    if (r < 0) {
      err = std::string("waitpid failed: ") + std::strerror(errno);
    } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      err = program + " failed writing " + out.string() + " (" +
            (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                               : "killed by signal " + std::to_string(WTERMSIG(status))) +
            "): " + log_tail();
    } else if (!write_error.empty()) {
      err = "writing frames to " + program + ": " + write_error + ": " + log_tail();
    }
    std::error_code ec;
    std::filesystem::remove(log, ec);
    return err;
  }
};

namespace {

// ffmpeg's command line: raw frames on stdin (yuv420p, or rgb24 for RgbImage pushes) to H.264.
std::vector<std::string> ffmpeg_args(const std::string& program, int width, int height, double fps,
                                     const Mp4Options& opts, const std::filesystem::path& out) {
  char size[32], rate[32], crf[16];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.9g", fps);
  std::snprintf(crf, sizeof crf, "%d", opts.crf);
  const bool rgb = opts.input == Mp4Input::rgb24_top_down;
  return {program,
          "-hide_banner",
          "-loglevel",
          "error",
          "-y",
          "-f",
          "rawvideo",
          "-pix_fmt",
          rgb ? "rgb24" : "yuv420p",
          "-s",
          size,
          "-r",
          rate,
          "-i",
          "-",
          "-c:v",
          "libx264",
          "-pix_fmt",
          "yuv420p",
          "-preset",
          opts.preset,
          "-crf",
          crf,
          "-movflags",
          "+faststart",
          out.string()};
}

}  // namespace

Mp4Encoder::Mp4Encoder(const std::filesystem::path& out, int width, int height, double fps,
                       const Mp4Options& opts)
    : impl_(std::make_unique<Impl>()) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0)
    throw std::invalid_argument("MP4 size " + std::to_string(width) + "x" + std::to_string(height) +
                                ": width and height must be positive and even (yuv420p)");
  if (!(fps > 0.0) || fps > 1000.0)
    throw std::invalid_argument("MP4 frame rate must be in (0, 1000] frames/s");
  Impl& d = *impl_;
  d.width = width;
  d.height = height;
  d.out = out;
  const char* env = std::getenv("USVSIM_FFMPEG");
  d.program = env != nullptr && *env != '\0' ? env : opts.ffmpeg;

  const bool gl_rows = opts.input == Mp4Input::rgba_bottom_up;  // converted on the writer
  d.input = opts.input;
  std::vector<std::string> args = ffmpeg_args(d.program, width, height, fps, opts, out);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // ffmpeg's messages go to a temporary file, shown if it fails.
  char log_tmpl[] = "/tmp/usvsim-ffmpeg-XXXXXX";
  const int log_fd = ::mkostemp(log_tmpl, O_CLOEXEC);
  if (log_fd < 0) throw std::runtime_error("cannot create a temporary file for ffmpeg's log");
  d.log = log_tmpl;
  int pipe_fd[2];
  if (::pipe2(pipe_fd, O_CLOEXEC) != 0) {
    ::close(log_fd);
    throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
  }
  // A larger pipe lets ffmpeg read while we draw (Linux; ignored where unsupported).
  (void)::fcntl(pipe_fd[1], F_SETPIPE_SZ, 1 << 20);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, pipe_fd[0], 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, log_fd, 2);
  const int rc = ::posix_spawnp(&d.pid, d.program.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(pipe_fd[0]);
  ::close(log_fd);
  if (rc != 0) {
    ::close(pipe_fd[1]);
    std::error_code ec;
    std::filesystem::remove(d.log, ec);
    d.closed = true;
    if (rc == ENOENT)
      throw std::runtime_error("'" + d.program +
                               "' not found: MP4 output needs ffmpeg on PATH (Debian: apt install "
                               "ffmpeg), or set USVSIM_FFMPEG, or write PNG frames instead");
    throw std::runtime_error("cannot start '" + d.program + "': " + std::strerror(rc));
  }
  d.fd = pipe_fd[1];
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const std::size_t bytes = gl_rows                           ? 4 * pixels
                            : opts.input == Mp4Input::yuv420p ? pixels * 3 / 2
                                                              : 3 * pixels;
  const std::size_t n_slots = static_cast<std::size_t>(std::clamp(opts.queue, 2, 16));
  d.slot.assign(n_slots, std::vector<std::uint8_t>(bytes));
  d.full.assign(n_slots, 0);
  if (gl_rows) d.packed.resize(pixels * 3 / 2);
  d.writer = std::thread([&d] { d.writer_loop(); });
}

Mp4Encoder::~Mp4Encoder() {
  if (!impl_) return;
  const std::string err = impl_->finish();
  if (!err.empty()) std::fprintf(stderr, "usvsim: MP4 encoder: %s\n", err.c_str());
}

void Mp4Encoder::push(const RgbImage& frame) {
  Impl& d = *impl_;
  if (d.closed) throw std::runtime_error("Mp4Encoder::push after close");
  if (d.input != Mp4Input::rgb24_top_down)
    throw std::invalid_argument(
        "Mp4Encoder::push(RgbImage): this encoder takes GL RGBA rows "
        "or YUV planes");
  if (frame.width != d.width || frame.height != d.height)
    throw std::invalid_argument("MP4 frame is " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + ", the video " +
                                std::to_string(d.width) + "x" + std::to_string(d.height));
  std::vector<std::uint8_t>& slot = d.acquire();
  std::memcpy(slot.data(), frame.data.data(), slot.size());
  d.release();
  ++frames_;
}

void Mp4Encoder::push_rgba_bottom_up(const std::uint8_t* rgba, std::size_t bytes) {
  Impl& d = *impl_;
  if (d.closed) throw std::runtime_error("Mp4Encoder::push after close");
  if (d.input != Mp4Input::rgba_bottom_up)
    throw std::invalid_argument(
        "Mp4Encoder::push_rgba_bottom_up: this encoder takes another input");
  const std::size_t want =
      4 * static_cast<std::size_t>(d.width) * static_cast<std::size_t>(d.height);
  if (bytes != want)
    throw std::invalid_argument("MP4 RGBA frame has " + std::to_string(bytes) +
                                " bytes, the video " + std::to_string(d.width) + "x" +
                                std::to_string(d.height) + " needs " + std::to_string(want));
  push_rgba_bottom_up([&](std::uint8_t* slot, std::size_t n) { std::memcpy(slot, rgba, n); });
}

void Mp4Encoder::push_rgba_bottom_up(const std::function<void(std::uint8_t*, std::size_t)>& fill) {
  Impl& d = *impl_;
  if (d.closed) throw std::runtime_error("Mp4Encoder::push after close");
  if (d.input != Mp4Input::rgba_bottom_up)
    throw std::invalid_argument(
        "Mp4Encoder::push_rgba_bottom_up: this encoder takes another input");
  std::vector<std::uint8_t>& slot = d.acquire();
  fill(slot.data(), slot.size());  // throws: the slot stays ours, next_push unchanged
  d.release();
  ++frames_;
}

void Mp4Encoder::push_yuv420p(const std::uint8_t* yuv, std::size_t bytes) {
  Impl& d = *impl_;
  if (d.closed) throw std::runtime_error("Mp4Encoder::push after close");
  if (d.input != Mp4Input::yuv420p)
    throw std::invalid_argument("Mp4Encoder::push_yuv420p: this encoder takes another input");
  const std::size_t want =
      static_cast<std::size_t>(d.width) * static_cast<std::size_t>(d.height) * 3 / 2;
  if (bytes != want)
    throw std::invalid_argument("MP4 YUV frame has " + std::to_string(bytes) +
                                " bytes, the video " + std::to_string(d.width) + "x" +
                                std::to_string(d.height) + " needs " + std::to_string(want));
  std::vector<std::uint8_t>& slot = d.acquire();
  std::memcpy(slot.data(), yuv, bytes);
  d.release();
  ++frames_;
}

void Mp4Encoder::close() {
  const std::string err = impl_->finish();
  if (!err.empty()) throw std::runtime_error(err);
}

}  // namespace usvsim::render
