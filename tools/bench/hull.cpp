// Per-step cost of the vessel physics (the performance target: a 600 s open-loop run at
// dt = 0.01 s with >= 30 hull sections at >= 2000x real time on one core, i.e. a full step in
// <= 5 us). Run: build/bin/bench_hull (configure with -DUSVSIM_BUILD_BENCH=ON).
//   BM_HullCompute/<vessel>     HullModel::compute alone (calm water, moving and heeled)
//   BM_HullComputeWaves         the same in a 64-component Pierson-Moskowitz sea (Hs 0.5 m),
//                               with the reflection drift's per-run part as PhysicsWorld has it
//   BM_PhysicsStep/<vessel>     one PhysicsWorld::step (thrusters + hull + Bullet), calm water
//   BM_Run600s                  a whole 600 s zig-zag at dt = 0.01 s; reports real_time_factor
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "usvsim/hydro/hull.hpp"
#include "usvsim/hydro/waves.hpp"
#include "usvsim/physics_world.hpp"
#include "usvsim/vessel_asset.hpp"

namespace {

const usvsim::hydro::VesselParams& vessel(int which) {
  static const auto v2500 =
      usvsim::load_vessel(std::filesystem::path(USVSIM_SOURCE_DIR) / "assets/vessels/v2500.yaml");
  static const auto otter =
      usvsim::load_vessel(std::filesystem::path(USVSIM_SOURCE_DIR) / "assets/vessels/otter.yaml");
  return which == 0 ? v2500 : otter;
}

usvsim::hydro::BodyState moving_state(const usvsim::hydro::HullModel& h) {
  usvsim::hydro::BodyState s;
  s.q_NB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()));
  s.p_NC_N = Eigen::Vector3d(10.0, 5.0, h.hydrostatics().z_ref) + s.q_NB * h.r_cg_B();
  s.v_NC_B = Eigen::Vector3d(1.4, 0.1, 0.02);
  s.w_NB_B = Eigen::Vector3d(0.02, 0.01, 0.1);
  return s;
}

void BM_HullCompute(benchmark::State& st) {
  const auto& v = vessel(static_cast<int>(st.range(0)));
  const usvsim::hydro::HullModel h(v);
  const usvsim::hydro::BodyState s = moving_state(h);
  usvsim::hydro::WaterSurfaceView water;
  usvsim::hydro::Wrench w;
  usvsim::hydro::HullDiagnostics d;
  double t = 0.0;
  for (auto _ : st) {
    h.compute(s, water, t, w, &d);
    benchmark::DoNotOptimize(w);
    t += 0.01;
  }
  st.SetLabel(v.name + ", " + std::to_string(h.section_count()) + " sections");
}
BENCHMARK(BM_HullCompute)->Arg(0)->Arg(1);

void BM_HullComputeWaves(benchmark::State& st) {
  const auto& v = vessel(0);
  const usvsim::hydro::HullModel h(v);
  usvsim::hydro::WaveSpec spec;
  spec.kind = usvsim::hydro::SpectrumKind::PiersonMoskowitz;
  spec.hs = 0.5;
  spec.n_components = 64;
  const auto field = usvsim::hydro::WaveField::build(spec, 42);
  usvsim::hydro::WaterSurfaceView water;
  water.waves = &field;
  // The reflection drift's per-run part, as PhysicsWorld builds it once per run.
  const usvsim::hydro::ReflectionSea sea(h.reflection(), field);
  water.reflection = &sea;
  const usvsim::hydro::BodyState s = moving_state(h);
  usvsim::hydro::Wrench w;
  double t = 0.0;
  for (auto _ : st) {
    h.compute(s, water, t, w);
    benchmark::DoNotOptimize(w);
    t += 0.01;
  }
  st.SetLabel("v2500, 64 wave components");
}
BENCHMARK(BM_HullComputeWaves);

void BM_PhysicsStep(benchmark::State& st) {
  const auto& v = vessel(static_cast<int>(st.range(0)));
  usvsim::PhysicsWorld w(v, {}, {}, 0.01, usvsim::InitialPose{});
  std::vector<double> c(v.thrusters.size(), 0.0);
  c[0] = 0.6 * v.thrusters[0].max_thrust;
  c[1] = 0.4 * v.thrusters[1].max_thrust;
  w.set_thruster_commands(c);
  for (auto _ : st) {
    w.step();
    benchmark::DoNotOptimize(w.time());
  }
  st.SetLabel(v.name + ", calm, dt 0.01");
}
BENCHMARK(BM_PhysicsStep)->Arg(0)->Arg(1);

void BM_Run600s(benchmark::State& st) {
  const auto& v = vessel(0);
  double rtf = 0.0;
  for (auto _ : st) {
    usvsim::PhysicsWorld w(v, {}, {}, 0.01, usvsim::InitialPose{});
    std::vector<double> c(v.thrusters.size(), 0.0);
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 60000; ++i) {
      const bool port = (i / 1000) % 2 == 0;  // zig-zag: switch every 10 s
      c[0] = port ? 80.0 : 40.0;
      c[1] = port ? 40.0 : 80.0;
      w.set_thruster_commands(c);
      w.step();
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rtf = 600.0 / wall;
    benchmark::DoNotOptimize(w.reference());
  }
  st.counters["real_time_factor"] = rtf;
  st.SetLabel("v2500, 600 s zig-zag, dt 0.01, 32 sections");
}
BENCHMARK(BM_Run600s)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
