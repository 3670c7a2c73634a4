// The force-term list of the physics step (engine/sim/src/force_terms.hpp) and its telemetry group
// `forces`: one column per term and axis, named from the term list; in calm water at
// rest the terms balance as hydrostatics says, and `all` does not include the group (the paper
// telemetry keeps its columns).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "usvsim/model.hpp"
#include "usvsim/physics_world.hpp"
#include "usvsim/simulation.hpp"

#include "support/cli.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

TEST(ForceTerms, TheListNamesEachTermOnce) {
  const auto names = usvsim::PhysicsWorld::force_term_names();
  const std::vector<std::string> expected{"hull",    "thrusters", "wind",
                                          "gravity", "external",  "frame"};
  ASSERT_EQ(names.size(), expected.size());
  for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(names[i], expected[i]);
}

// An open-loop run at rest in calm water (no thrust program entries before t = 1000 s): after
// 20 s the vessel floats in equilibrium, so the hull's heave force balances gravity and the
// thrusters, wind and external terms are zero.
TEST(ForceTerms, TelemetryGroupBalancesAtRest) {
  auto spec = usvsim::load_scenario(usvsim_test::kSrc / "scenarios/paper/calm.yaml");
  spec.controller.reset();
  spec.thrust_program = usvsim::ThrustProgram{};
  usvsim::ThrustCommand zero;
  zero.t = 1000.0;
  zero.thrust = {0.0, 0.0, 0.0};
  spec.thrust_program->commands.push_back(zero);
  spec.simulation.duration = 20.0;
  spec.output.channels = {"all", "forces"};
  const fs::path dir = usvsim_test::tmp("rest");
  usvsim::RunOptions ro;
  ro.out_dir = dir;
  const auto model = usvsim::compile(spec);
  const auto r = usvsim::run(model, ro);
  ASSERT_FALSE(r.failed) << r.failure_reason;

  std::ifstream f(dir / "telemetry.csv");
  std::string header, line, last;
  std::getline(f, header);
  while (std::getline(f, line)) last = line;
  const auto cols = split(header), vals = split(last);
  ASSERT_EQ(cols.size(), vals.size());
  auto value = [&](const std::string& name) -> double {
    for (size_t i = 0; i < cols.size(); ++i) {
      if (cols[i] == name) return std::stod(vals[i]);
    }
    ADD_FAILURE() << "no column " << name;
    return NAN;
  };
  // Six columns per term, after the groups of `all`.
  for (const auto& term : usvsim::PhysicsWorld::force_term_names()) {
    for (const char* axis :
         {"_Fx_B[N]", "_Fy_B[N]", "_Fz_B[N]", "_Mx_B[N m]", "_My_B[N m]", "_Mz_B[N m]"}) {
      EXPECT_EQ(std::count(cols.begin(), cols.end(), std::string(term) + axis), 1) << term << axis;
    }
  }
  const double m = model->vessel.mass;
  const double g = spec.environment.gravity;
  // Gravity along body z: m g cos(roll) cos(pitch); the equilibrium trim is a few degrees at
  // most, so it is m g to within 1 %.
  EXPECT_NEAR(value("gravity_Fz_B[N]"), m * g, 0.01 * m * g);
  // Equilibrium: the hull carries the weight (the residual is the decaying settling motion,
  // well under 1 % after 20 s).
  EXPECT_NEAR(value("hull_Fz_B[N]") + value("gravity_Fz_B[N]"), 0.0, 0.01 * m * g);
  EXPECT_EQ(value("thrusters_Fx_B[N]"), 0.0);
  // No wind: windage of the residual settling motion only (quadratic in mm/s: far below 1e-6 N).
  EXPECT_NEAR(value("wind_Fx_B[N]"), 0.0, 1e-6);
  EXPECT_EQ(value("external_Fz_B[N]"), 0.0);
}

TEST(ForceTerms, AllDoesNotIncludeTheGroup) {
  auto spec = usvsim::load_scenario(usvsim_test::kSrc / "scenarios/paper/calm.yaml");
  spec.controller.reset();
  spec.thrust_program = usvsim::ThrustProgram{};
  usvsim::ThrustCommand zero;
  zero.thrust = {0.0, 0.0, 0.0};
  spec.thrust_program->commands.push_back(zero);
  spec.simulation.duration = 1.0;
  spec.output.channels = {"all"};
  const fs::path dir = usvsim_test::tmp("all");
  usvsim::RunOptions ro;
  ro.out_dir = dir;
  ASSERT_FALSE(usvsim::run(usvsim::compile(spec), ro).failed);
  EXPECT_EQ(usvsim_test::slurp(dir / "telemetry.csv").find("hull_Fx_B"), std::string::npos);
}

}  // namespace
