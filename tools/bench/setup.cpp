// Per-run setup: what a run costs before its first step, on the paper's current_waves case with
// the ADRC plugin (sea state 4, 64 wave components). Run: build/bin/bench_setup (configure with
// -DUSVSIM_BUILD_BENCH=ON; the plugins are found in build/lib).
//   BM_LoadCompileStart   load the scenario, compile() it (vessel asset and hydrostatics, hull
//                         model with its reflection tables, Bullet shapes, waves, path) and
//                         construct the Simulation (plugin loaded, Bullet world): a run that
//                         compiles its own Model
//   BM_ReseedStart        reseed() a compiled Model (the waves of another seed) and construct
//                         the Simulation: a bench run of a case compiled once
//   BM_Start              construct a Simulation of a compiled Model (the same seed)
#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>

#include "usvsim/model.hpp"
#include "usvsim/scenario.hpp"
#include "usvsim/simulation.hpp"

namespace {

usvsim::ScenarioSpec paper_case() {
  const std::filesystem::path paper = std::filesystem::path(USVSIM_SOURCE_DIR) / "scenarios/paper";
  return usvsim::load_scenario(paper / "current_waves.yaml", {paper / "controllers/adrc.yaml"});
}

void BM_LoadCompileStart(benchmark::State& state) {
  uint64_t seed = 1;
  for (auto _ : state) {
    usvsim::ScenarioSpec spec = paper_case();
    spec.seed = ++seed;
    usvsim::Simulation sim(usvsim::compile(spec), {});
    benchmark::DoNotOptimize(sim.time());
  }
}
BENCHMARK(BM_LoadCompileStart)->Unit(benchmark::kMillisecond);

void BM_ReseedStart(benchmark::State& state) {
  const auto model = usvsim::compile(paper_case());
  uint64_t seed = 1;
  for (auto _ : state) {
    usvsim::Simulation sim(usvsim::reseed(*model, ++seed), {});
    benchmark::DoNotOptimize(sim.time());
  }
}
BENCHMARK(BM_ReseedStart)->Unit(benchmark::kMillisecond);

void BM_Start(benchmark::State& state) {
  const auto model = usvsim::compile(paper_case());
  for (auto _ : state) {
    usvsim::Simulation sim(model, {});
    benchmark::DoNotOptimize(sim.time());
  }
}
BENCHMARK(BM_Start)->Unit(benchmark::kMillisecond);

}  // namespace
