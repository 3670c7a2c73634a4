// Checkpoints (sim_state.hpp): the state of a run copied after 100 s and restored
// into a second Simulation continues bit for bit: the same telemetry bytes and the same metrics
// as the original run, in calm water, in current and in sea state 4, with each in-tree plugin.
// A state is a value: restored twice it gives the same run twice. A state of another Model, or
// of a run whose plugin cannot copy its state (ABI < 1.3), is refused with a clear message.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "usvsim/model.hpp"
#include "usvsim/physics_world.hpp"
#include "usvsim/plugin_host.hpp"
#include "usvsim/sim_state.hpp"
#include "usvsim/simulation.hpp"

#include "support/cli.hpp"
#include "support/fixtures.hpp"
#include "support/same_run.hpp"

namespace {

namespace fs = std::filesystem;
using usvsim_test::kBin;

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream f(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(f, l);) out.push_back(l);
  return out;
}

std::shared_ptr<const usvsim::Model> paper_model(const std::string& scenario,
                                                 const std::string& ctrl, double duration) {
  usvsim_test::fixtures::use_build_plugins(true);
  auto spec = usvsim_test::fixtures::paper_scenario(scenario, ctrl);
  spec.simulation.duration = duration;
  spec.simulation.stop_at_path_end = false;  // both halves run their full 100 s
  return usvsim::compile(spec);
}

usvsim::RunOptions to(const fs::path& dir) {
  usvsim::RunOptions ro;
  ro.out_dir = dir;
  return ro;
}

usvsim::RunResult run_out(usvsim::Simulation& sim) {
  while (!sim.done()) sim.step();
  return sim.finish();
}

using usvsim_test::expect_same_metrics;  // the restored run must be the same computation

struct Case {
  const char* scenario;
  const char* controller;
};

// The case in test output (without it GoogleTest prints the struct's bytes).
void PrintTo(const Case& c, std::ostream* os) { *os << c.scenario << " / " << c.controller; }

class Checkpoint : public ::testing::TestWithParam<Case> {};

TEST_P(Checkpoint, ARestoredCopyContinuesBitForBit) {
  const Case c = GetParam();
  const std::string tag = std::string(c.scenario) + "_" + c.controller;
  const auto model = paper_model(c.scenario, c.controller, 200.0);
  const fs::path dir = usvsim_test::tmp(tag);

  usvsim::Simulation a(model, to(dir / "a"));
  a.advance_to(100.0);
  ASSERT_FALSE(a.done());
  const usvsim::SimState saved = a.state();
  EXPECT_TRUE(saved.exact()) << "no quay here: no contact point, the restore is exact";
  EXPECT_DOUBLE_EQ(saved.time(), a.time());

  usvsim::Simulation b(model, to(dir / "b"));
  b.restore(saved);
  EXPECT_EQ(b.time(), a.time());
  const usvsim::RunResult ra = run_out(a);
  const usvsim::RunResult rb = run_out(b);
  ASSERT_FALSE(ra.failed) << ra.failure_reason;
  ASSERT_FALSE(rb.failed) << rb.failure_reason;
  // The clock is a sum of 20000 steps of 0.01 s (not exactly representable): 1e-9 s is far above
  // that rounding (~1e-12 s) and far below one step.
  EXPECT_NEAR(ra.sim_time_s, 200.0, 1e-9);
  expect_same_metrics(ra, rb);

  // Telemetry: b wrote the rows after the checkpoint (a header, then one row each 0.1 s); they
  // are the last rows of a's file, byte for byte.
  const auto la = lines_of(dir / "a/telemetry.csv");
  const auto lb = lines_of(dir / "b/telemetry.csv");
  ASSERT_GE(lb.size(), 1000u) << "b wrote " << lb.size() << " lines for 100 s at 10 rows/s";
  ASSERT_GT(la.size(), lb.size());
  EXPECT_EQ(la[0], lb[0]) << "the same columns";
  const size_t off = la.size() - lb.size();
  size_t differing = 0;
  for (size_t i = 1; i < lb.size(); ++i) {
    if (la[off + i] != lb[i] && differing++ < 3) {
      ADD_FAILURE() << "row " << i << " differs:\n a: " << la[off + i] << "\n b: " << lb[i];
    }
  }
  EXPECT_EQ(differing, 0u);

  // The state is a value: restored again (into a third run) it gives the same run again.
  usvsim::Simulation c3(model, {});
  c3.restore(saved);
  expect_same_metrics(ra, run_out(c3));
}

INSTANTIATE_TEST_SUITE_P(PaperCases, Checkpoint,
                         ::testing::Values(Case{"calm", "adrc"}, Case{"current", "pid"},
                                           Case{"waves", "adrc_model"},
                                           Case{"current_waves", "adrc"}),
                         [](const ::testing::TestParamInfo<Case>& p) {
                           return std::string(p.param.scenario) + "_" + p.param.controller;
                         });

TEST(CheckpointRefuses, AStateOfAnotherModel) {
  const auto m1 = paper_model("calm", "pid", 20.0);
  const auto m2 = paper_model("calm", "pid", 20.0);
  usvsim::Simulation a(m1, {});
  a.advance_to(1.0);
  usvsim::Simulation b(m2, {});
  try {
    b.restore(a.state());
    FAIL() << "restored a state of another Model";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("another Model"), std::string::npos) << e.what();
  }
}

// test_abi10 is a working controller built against the ABI 1.0 descriptor (no copy_state): it
// runs, its state can be taken (the rest of the run is saved), but restoring it is refused.
TEST(CheckpointRefuses, APluginWithoutCopyState) {
  const auto model = paper_model("calm", "pid", 20.0);
  auto plugin = usvsim::ControllerPlugin::load(
      (kBin / "tests/plugins/usvsim_controller_test_abi10.so").string(), "{}");
  EXPECT_FALSE(plugin->can_copy_state());
  usvsim::RunOptions ro;
  ro.controller = std::shared_ptr<usvsim::Controller>(std::move(plugin));
  usvsim::Simulation a(model, ro);
  a.advance_to(1.0);
  const usvsim::SimState s = a.state();
  EXPECT_FALSE(s.controller_saved);
  try {
    a.restore(s);
    FAIL() << "restored a plugin that cannot copy its state";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test_abi10"), std::string::npos) << m;
    EXPECT_NE(m.find("copy_state"), std::string::npos) << m;
  }
}

}  // namespace

namespace {

// The physics alone, against a quay: a state saved while the hull touches it is marked inexact
// (Bullet's contact manifolds, with their warm-start impulses, are not saved), and one saved in
// open water is exact: the restored world follows the original bit for bit.
TEST(CheckpointPhysics, ExactInOpenWaterMarkedInexactAgainstAQuay) {
  const auto& v = usvsim_test::fixtures::shipped_vessel("v2500");
  usvsim::EnvironmentModels env;
  const usvsim::QuayList quays{{{6.0, -20.0}, {6.0, 20.0}, {30.0, 20.0}, {30.0, -20.0}}};
  usvsim::PhysicsWorld a(v, env, quays, 0.01), b(v, env, quays, 0.01);
  a.set_external_force_N(Eigen::Vector3d(150.0, 0.0, 0.0));  // pushes it north, into the quay
  b.set_external_force_N(Eigen::Vector3d(150.0, 0.0, 0.0));
  for (int i = 0; i < 100; ++i) a.step();
  ASSERT_FALSE(a.in_contact());
  const usvsim::PhysicsState open = a.save();
  EXPECT_TRUE(open.no_contact_points);
  b.restore(open);
  for (int i = 0; i < 50; ++i) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.body().p_NC_N, b.body().p_NC_N);  // exact (no contact yet)
  EXPECT_EQ(a.body().v_NC_B, b.body().v_NC_B);
  for (int i = 0; i < 3000 && !a.in_contact(); ++i) a.step();
  ASSERT_TRUE(a.in_contact()) << "the push did not bring the hull to the quay";
  for (int i = 0; i < 100; ++i) a.step();
  const usvsim::PhysicsState touching = a.save();
  EXPECT_FALSE(touching.no_contact_points);
  b.restore(touching);
  for (int i = 0; i < 200; ++i) {
    a.step();
    b.step();
  }
  const double dp = (a.body().p_NC_N - b.body().p_NC_N).norm();
  std::cout << "after 2 s against the quay, restored vs original CG: " << dp << " m\n";
  EXPECT_EQ(a.collisions(), b.collisions());
}

}  // namespace
