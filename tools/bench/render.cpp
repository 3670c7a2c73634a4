// Renderer throughput at 1280x720 over a sea-state-4 ocean (Pierson-Moskowitz, Hs = 2.5 m,
// 64 components, cos-2s spreading), chase camera, hull, jets, quays, path, track and HUD.
//   bench_render                          all cases
//   bench_render --benchmark_filter=Encode
//   USVSIM_BENCH_FRAME=still.png bench_render --benchmark_filter=RenderOnly/4   (writes a frame)
// Counters: fps = frames per second of wall time.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <vector>

#include "usvsim/hydro/waves.hpp"
#include "usvsim/render/image.hpp"
#include "usvsim/render/renderer.hpp"
#include "usvsim/render/video.hpp"

namespace {

using namespace usvsim;
using namespace usvsim::render;

std::vector<hydro::HullSection> bench_hull() {
  std::vector<hydro::HullSection> h;
  for (int k = 0; k <= 24; ++k) {
    const double x = -1.25 + 2.5 * k / 24.0;
    const double b = x <= 0.5 ? 0.5 : 0.5 - 0.45 * (x - 0.5) / 0.75;
    h.push_back({x,
                 2.5 / 24.0,
                 {{-0.6 * b, 0.2}, {0.6 * b, 0.2}, {b, 0.05}, {b, -0.3}, {-b, -0.3}, {-b, 0.05}}});
  }
  return h;
}

StaticScene bench_scene() {
  StaticScene s;
  s.vessel.hull = bench_hull();
  const double toe = 10.0 * std::numbers::pi / 180.0;
  s.vessel.thrusters = {{{-1.1, -0.3, 0.15}, {std::cos(toe), std::sin(toe), 0.0}, 100.0, 60.0},
                        {{-1.1, 0.3, 0.15}, {std::cos(toe), -std::sin(toe), 0.0}, 100.0, 60.0},
                        {{0.95, 0.0, 0.1}, {0.0, 1.0, 0.0}, 25.0, 25.0}};
  s.quays = {{{{30.0, -40.0}, {30.0, 40.0}, {45.0, 40.0}, {45.0, -40.0}}, -1.5, 3.0},
             {{{-40.0, 15.0}, {20.0, 15.0}, {20.0, 25.0}, {-40.0, 25.0}}, -1.5, 3.0}};
  for (int k = 0; k <= 100; ++k) s.path_N.emplace_back(-40.0 + 0.6 * k, 2.0 * std::sin(0.05 * k));
  return s;
}

hydro::WaveField sea_state_4() {
  hydro::WaveSpec spec;
  spec.kind = hydro::SpectrumKind::PiersonMoskowitz;
  spec.hs = hydro::douglas_sea_state_hs(4);
  spec.from_deg = 200.0;
  spec.spreading_s = 10.0;
  spec.n_components = 64;
  return hydro::WaveField::build(spec, 7);
}

struct Run {
  hydro::WaveField waves = sea_state_4();
  std::vector<double> thrust = {70.0, 55.0, 8.0};
  std::vector<Eigen::Vector2d> track;

  FrameInput frame(int k, double fps) {
    FrameInput in;
    in.t = k / fps;
    const double x = -30.0 + 1.4 * in.t;
    in.pose.p_NB = {x, 0.3, -waves.elevation(x, 0.3, in.t)};
    in.pose.roll = 0.08 * std::sin(0.9 * in.t);
    in.pose.pitch = 0.05 * std::sin(0.7 * in.t);
    in.pose.yaw = 0.1 * std::sin(0.2 * in.t);
    if (track.size() < 2000) track.emplace_back(x, 0.3);
    in.track_N = track;
    in.thrust = thrust;
    in.waves = &waves;
    in.hud.speed = 1.4;
    in.hud.cross_track_error = 0.12;
    in.hud.controller = "ADRC";
    in.hud.case_name = "bench";
    return in;
  }
};

RenderOptions options(int samples) {
  RenderOptions o;
  o.width = 1280;
  o.height = 720;
  o.samples = samples;
  if (const char* b = std::getenv("USVSIM_RENDER_BACKEND")) o.backend = parse_backend(b);
  return o;
}

// Draw + read back (what a frame costs before encoding). Arg: MSAA samples. Counters: draw_ms
// (the draw calls: llvmpipe bins the scene on this thread) and read_ms (read_rgb: waits for the
// rasteriser threads, then reads, flips and packs RGB) per frame.
void BM_RenderOnly(benchmark::State& state) {
  Renderer r(options(static_cast<int>(state.range(0))));
  r.set_scene(bench_scene());
  Run run;
  int k = 0;
  for (; k < 5; ++k) r.draw(run.frame(k, 30.0)), (void)r.read_rgb();  // shaders JIT-compiled
  using clock = std::chrono::steady_clock;
  clock::duration t_draw{}, t_read{};
  for (auto _ : state) {
    const auto t0 = clock::now();
    r.draw(run.frame(k++, 30.0));
    const auto t1 = clock::now();
    benchmark::DoNotOptimize(r.read_rgb().data.data());
    t_draw += t1 - t0;
    t_read += clock::now() - t1;
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.counters["draw_ms"] = std::chrono::duration<double, std::milli>(t_draw).count() / n;
  state.counters["read_ms"] = std::chrono::duration<double, std::milli>(t_read).count() / n;
  state.SetLabel(r.context().description());
  if (const char* f = std::getenv("USVSIM_BENCH_FRAME")) write_png(f, r.read_rgb());
}
BENCHMARK(BM_RenderOnly)
    ->Arg(0)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

// Draw + pipelined read-back without encoding. Arg 0: GL's RGBA rows; 1: the YUV pass.
void BM_ReadBack(benchmark::State& state) {
  Renderer r(options(0));
  r.set_scene(bench_scene());
  Run run;
  const bool yuv = state.range(0) == 1;
  int k = 0;
  for (; k < 5; ++k) r.draw(run.frame(k, 30.0)), (void)r.read_rgb();
  for (auto _ : state) {
    r.draw(run.frame(k++, 30.0));
    benchmark::DoNotOptimize(yuv ? r.read_yuv420p_pipelined() : r.read_rgba_pipelined());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReadBack)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// The encoder's options: the library's defaults (what `usvsim render` uses);
// USVSIM_BENCH_PRESET overrides the x264 preset (to compare presets).
Mp4Options mp4_options(Mp4Input input) {
  Mp4Options o;
  o.input = input;
  if (const char* p = std::getenv("USVSIM_BENCH_PRESET")) o.preset = p;
  return o;
}

// Draw + read back + H.264 encoding by ffmpeg, as `usvsim render --out x.mp4` does it: GL's
// RGBA rows handed to a writer thread that converts them to yuv420p for ffmpeg (in its own
// process); on llvmpipe (Renderer::reads_wait_for_frame) read synchronously straight into the
// encoder's queue slot, else pipelined through pixel buffer objects (frame k drawn while
// k - 1 is read back). 300 frames (10 s of video) per run, including ffmpeg's start and final
// flush. Counters per frame: draw_ms (draw(): llvmpipe bins the scene on this thread), read_ms
// (the read-back: on llvmpipe it waits for the rasteriser threads to finish the frame, then
// copies it), push_ms (queueing: the copy out of the pixel buffer object, waits for a slot).
void encode_frames(benchmark::State& state, int samples, bool force_pbo) {
  Renderer r(options(samples));
  r.set_scene(bench_scene());
  Run run;
  const auto out = std::filesystem::temp_directory_path() / "usvsim_bench_render.mp4";
  for (int k = 0; k < 5; ++k) r.draw(run.frame(k, 30.0)), (void)r.read_rgb();
  const bool direct = !force_pbo && r.reads_wait_for_frame();
  using clock = std::chrono::steady_clock;
  clock::duration t_draw{}, t_read{}, t_push{}, last_read{};
  auto read_into = [&](std::uint8_t* slot, std::size_t n) {
    const auto t0 = clock::now();
    r.read_rgba_into(slot, n);
    last_read = clock::now() - t0;
  };
  for (auto _ : state) {
    Mp4Encoder enc(out, 1280, 720, 30.0, mp4_options(Mp4Input::rgba_bottom_up));
    for (int k = 0; k < 300; ++k) {
      const auto t0 = clock::now();
      r.draw(run.frame(k, 30.0));
      const auto t1 = clock::now();
      t_draw += t1 - t0;
      if (direct) {
        enc.push_rgba_bottom_up(read_into);
        t_read += last_read;
        t_push += clock::now() - t1 - last_read;
        continue;
      }
      const std::uint8_t* prev = r.read_rgba_pipelined();
      const auto t2 = clock::now();
      if (prev != nullptr) enc.push_rgba_bottom_up(prev, r.rgba_bytes());
      t_read += t2 - t1;
      t_push += clock::now() - t2;
    }
    if (const std::uint8_t* last = direct ? nullptr : r.read_rgba_drain())
      enc.push_rgba_bottom_up(last, r.rgba_bytes());
    enc.close();
  }
  const double n = 300.0 * static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.counters["draw_ms"] = std::chrono::duration<double, std::milli>(t_draw).count() / n;
  state.counters["read_ms"] = std::chrono::duration<double, std::milli>(t_read).count() / n;
  state.counters["push_ms"] = std::chrono::duration<double, std::milli>(t_push).count() / n;
  state.SetLabel(direct ? "read into the queue" : "pixel buffer objects");
  std::filesystem::remove(out);
}

// Arg: MSAA samples.
void BM_RenderAndEncode(benchmark::State& state) {
  encode_frames(state, static_cast<int>(state.range(0)), false);
}
BENCHMARK(BM_RenderAndEncode)
    ->Arg(0)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// The same, always through the pixel buffer objects (the GPU path; on llvmpipe the
// alternative to reading into the encoder's queue), to compare.
void BM_RenderAndEncodePbo(benchmark::State& state) { encode_frames(state, 0, true); }
BENCHMARK(BM_RenderAndEncodePbo)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// The same with the frame converted to YUV 4:2:0 by the renderer's shader pass and handed to
// ffmpeg as it is (read_yuv420p_pipelined): slower than the above on llvmpipe, whose texture
// fetches (four per output fragment) cost more than the writer thread's conversion.
void BM_RenderAndEncodeYuvPass(benchmark::State& state) {
  Renderer r(options(0));
  r.set_scene(bench_scene());
  Run run;
  const auto out = std::filesystem::temp_directory_path() / "usvsim_bench_render_yuv.mp4";
  for (int k = 0; k < 5; ++k) r.draw(run.frame(k, 30.0)), (void)r.read_rgb();
  for (auto _ : state) {
    Mp4Encoder enc(out, 1280, 720, 30.0, mp4_options(Mp4Input::yuv420p));
    for (int k = 0; k < 300; ++k) {
      r.draw(run.frame(k, 30.0));
      if (const std::uint8_t* prev = r.read_yuv420p_pipelined())
        enc.push_yuv420p(prev, r.yuv420p_bytes());
    }
    if (const std::uint8_t* last = r.read_yuv420p_drain())
      enc.push_yuv420p(last, r.yuv420p_bytes());
    enc.close();
  }
  state.counters["fps"] = benchmark::Counter(300.0 * static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
  std::filesystem::remove(out);
}
BENCHMARK(BM_RenderAndEncodeYuvPass)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// The same with the synchronous read-back (read_rgb: flipped RGB) pushed frame by frame, the
// path used when PNG frames are written too.
void BM_RenderAndEncodeSync(benchmark::State& state) {
  Renderer r(options(0));
  r.set_scene(bench_scene());
  Run run;
  const auto out = std::filesystem::temp_directory_path() / "usvsim_bench_render_sync.mp4";
  for (int k = 0; k < 5; ++k) r.draw(run.frame(k, 30.0)), (void)r.read_rgb();
  for (auto _ : state) {
    Mp4Encoder enc(out, 1280, 720, 30.0, mp4_options(Mp4Input::rgb24_top_down));
    for (int k = 0; k < 300; ++k) {
      r.draw(run.frame(k, 30.0));
      enc.push(r.read_rgb());
    }
    enc.close();
  }
  state.counters["fps"] = benchmark::Counter(300.0 * static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
  std::filesystem::remove(out);
}
BENCHMARK(BM_RenderAndEncodeSync)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// The CPU side of the ocean alone: wave heights on the default grid levels (7 levels of
// 33 x 33 vertices plus a ring each, 0.5 m to 32 m spacing) per frame.
void BM_OceanHeights(benchmark::State& state) {
  const hydro::WaveField w = sea_state_4();
  const OceanOptions o;
  const auto n = static_cast<std::size_t>(o.cells + 3);
  std::vector<float> buf(n * n);
  double t = 0.0;
  for (auto _ : state) {
    for (int l = 0; l < o.levels; ++l) {
      const double h = o.base_spacing * std::ldexp(1.0, l);
      w.elevation_grid(-0.5 * o.cells * h - h, -0.5 * o.cells * h - h, h, h, n, n, t, buf.data());
      benchmark::DoNotOptimize(buf.data());
    }
    t += 1.0 / 30.0;
  }
}
BENCHMARK(BM_OceanHeights)->Unit(benchmark::kMicrosecond);

}  // namespace
