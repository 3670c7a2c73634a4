// compile(spec) -> Model on the paper's own scenario files and on small bad inputs: the Model
// holds everything resolved (vessel, thruster geometry about the CG, the sampled sea, the path,
// the start pose) and every problem is a ConfigError at the scenario's line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli.hpp"
#include "usvsim/hydro/units.hpp"
#include "usvsim/model.hpp"
#include "usvsim/scenario.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using usvsim_test::kSrc;

namespace {

class Compile : public ::testing::Test {
 protected:
  void SetUp() override {
    // The plugins of this build (compile() checks the controller plugin can be found).
    ::setenv("USVSIM_PLUGIN_PATH", usvsim_test::plugin_path().c_str(), 1);
  }
  static std::shared_ptr<const usvsim::Model> paper(const std::string& name) {
    return usvsim::compile(usvsim::load_scenario(kSrc / "scenarios/paper" / name));
  }
  // The first diagnostic of compiling `text`, written to FILE_NAME in the test's own folder.
  static usvsim::Diagnostic first_error(const std::string& file_name, const std::string& text) {
    const fs::path dir =
        usvsim_test::tmp(::testing::UnitTest::GetInstance()->current_test_info()->name());
    const fs::path p = dir / file_name;
    std::ofstream(p) << text;
    try {
      (void)usvsim::compile(usvsim::load_scenario(p));
    } catch (const usvsim::ConfigError& e) {
      EXPECT_FALSE(e.diagnostics().empty());
      return e.diagnostics().front();
    }
    ADD_FAILURE() << "expected a ConfigError for:\n" << text;
    return {};
  }
};

// An open-loop scenario on the V2500 with `body` appended.
std::string open_loop(const std::string& body) {
  return "name: t\nseed: 3\nvessel: " + (kSrc / "assets/vessels/v2500.yaml").string() +
         "\nsimulation: {dt: 0.01, duration: 5}\n" + body;
}

TEST_F(Compile, PaperCalmCaseResolvesVesselThrustersPathAndStart) {
  const auto m = paper("calm.yaml");
  EXPECT_GT(m->vessel.mass, 100.0);  // a 2.5 m electric USV: a few hundred kg
  EXPECT_LT(m->vessel.mass, 1000.0);
  ASSERT_EQ(m->thruster_axes.size(), 3U);  // two stern thrusters and a bow thruster
  // Stern thrusters aft of the CG, symmetric about the centre line; the bow thruster forward.
  EXPECT_LT(m->thruster_axes[0].x, 0.0);
  EXPECT_LT(m->thruster_axes[1].x, 0.0);
  EXPECT_NEAR(m->thruster_axes[0].y, -m->thruster_axes[1].y, 1e-12);
  EXPECT_GT(m->thruster_axes[2].x, 0.0);
  for (const auto& a : m->thruster_axes) {
    EXPECT_LE(std::hypot(a.dx, a.dy), 1.0 + 1e-12);  // horizontal part of a unit vector
    EXPECT_LT(a.min, a.max);
  }
  // The exact mixer sees the same geometry.
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(m->exact_mixer.thrusters[i].x, m->thruster_axes[i].x);
    EXPECT_EQ(m->exact_mixer.thrusters[i].max, m->thruster_axes[i].max);
  }
  EXPECT_TRUE(m->waves.empty());  // calm
  EXPECT_EQ(m->current.speed, 0.0);
  ASSERT_TRUE(m->route.has_value());
  EXPECT_DOUBLE_EQ(m->mission_speed, 1.4);  // the paper's mission speed
  // With no explicit initial pose the run starts at the start of the path.
  const auto s = m->route->path.start();
  EXPECT_EQ(m->start.x, s.x);
  EXPECT_EQ(m->start.y, s.y);
  EXPECT_EQ(m->start.psi, s.psi);
  EXPECT_TRUE(m->delay.enabled);
  EXPECT_DOUBLE_EQ(m->delay.tau_d[0], 0.5);  // base.yaml, the paper's tau_d
}

TEST_F(Compile, WavesCaseSamplesTheSeaStateSpectrum) {
  const auto m = paper("waves.yaml");
  ASSERT_EQ(m->waves.size(), 64U);              // components: 64
  EXPECT_DOUBLE_EQ(m->waves.hs_target(), 2.5);  // sea state 4 resolves to Hs 2.5 m
  // The sampled variance is the spectrum's integral over the kept band, which the discretiser
  // cuts so that 0.3 % of m0 lies above it and 1e-5 below (waves.hpp): 4 sqrt(m0) is then
  // Hs sqrt(0.997) = 0.9985 Hs; 0.5 % allows the Gauss-Legendre bin integrals' error.
  const double hs_sampled = 4.0 * std::sqrt(m->waves.m0());
  EXPECT_NEAR(hs_sampled / 2.5, std::sqrt(0.997), 0.005);
  // Every component a positive amplitude on the deep-water dispersion relation.
  for (size_t i = 0; i < m->waves.size(); ++i) {
    const auto c = m->waves.component(i);
    EXPECT_GT(c.amplitude, 0.0);
    EXPECT_NEAR(c.k, c.omega * c.omega / m->waves.gravity(), 1e-12 * c.k);  // deep water
  }
}

TEST_F(Compile, TheSeaDependsOnTheSeedOnly) {
  const auto spec = usvsim::load_scenario(kSrc / "scenarios/paper/waves.yaml");
  const auto a = usvsim::compile(spec);
  const auto b = usvsim::compile(spec);
  auto other = spec;
  other.seed = spec.seed + 1;
  const auto c = usvsim::compile(other);
  ASSERT_EQ(a->waves.size(), c->waves.size());
  int phases_differ = 0;
  for (size_t i = 0; i < a->waves.size(); ++i) {
    EXPECT_EQ(a->waves.component(i).phase, b->waves.component(i).phase);  // deterministic
    EXPECT_EQ(a->waves.component(i).omega, b->waves.component(i).omega);
    phases_differ += a->waves.component(i).phase != c->waves.component(i).phase;
  }
  EXPECT_EQ(phases_differ, static_cast<int>(a->waves.size()));
}

// reseed() is compile() with another seed: the same sea component for component, the seed the
// run's streams start from, and the run-independent physics shared, not built again.
TEST_F(Compile, ReseedIsCompileWithThatSeed) {
  auto spec = usvsim::load_scenario(kSrc / "scenarios/paper/current_waves.yaml");
  const auto base = usvsim::compile(spec);
  spec.seed += 4;
  const auto compiled = usvsim::compile(spec);
  const auto reseeded = usvsim::reseed(*base, spec.seed);
  EXPECT_EQ(reseeded->seed, spec.seed);
  EXPECT_EQ(reseeded->physics, base->physics) << "the hull model and shapes are shared";
  ASSERT_GT(compiled->waves.size(), 0u);
  ASSERT_EQ(reseeded->waves.size(), compiled->waves.size());
  for (size_t i = 0; i < compiled->waves.size(); ++i) {
    const auto& a = reseeded->waves.component(i);
    const auto& b = compiled->waves.component(i);
    EXPECT_EQ(a.amplitude, b.amplitude);
    EXPECT_EQ(a.omega, b.omega);
    EXPECT_EQ(a.k, b.k);
    EXPECT_EQ(a.direction, b.direction);
    EXPECT_EQ(a.phase, b.phase);
  }
  EXPECT_NE(reseeded->waves.component(0).phase, base->waves.component(0).phase);
}

// The Model is closed: what a run reads of the scenario is compiled into its own fields.
TEST_F(Compile, TheModelHoldsTheRunSettings) {
  const auto m = paper("calm.yaml");
  EXPECT_EQ(m->name, "calm");
  EXPECT_EQ(m->controller_name, "adrc");  // base.yaml defaults to controllers/adrc.yaml
  EXPECT_EQ(m->timing.controller_every, std::llround(m->timing.controller_period / m->timing.dt));
  EXPECT_GE(m->timing.telemetry_every, 1);
  ASSERT_NE(m->physics, nullptr);
  EXPECT_EQ(m->physics->hull().mass(), m->vessel.mass);
  ASSERT_TRUE(m->controller.has_value());
  EXPECT_EQ(m->controller->library.filename(), "usvsim_controller_adrc.so");  // found once
  EXPECT_TRUE(fs::is_regular_file(m->controller->library));
}

TEST_F(Compile, ExplicitInitialPoseOverridesThePathStart) {
  const fs::path dir = usvsim_test::tmp("initial_pose");
  std::ofstream(dir / "case.yaml") << "base: " << (kSrc / "scenarios/paper/calm.yaml").string()
                                   << "\ninitial: {x: 12.5, y: 3, heading_deg: 90}\n";
  const auto m = usvsim::compile(usvsim::load_scenario(dir / "case.yaml"));
  EXPECT_EQ(m->start.x, 12.5);
  EXPECT_EQ(m->start.y, 3.0);
  EXPECT_DOUBLE_EQ(m->start.psi, 90.0 * usvsim::hydro::kDegToRad);
}

TEST_F(Compile, AMissingVesselAssetIsNamed) {
  const auto d = first_error("case.yaml",
                             "name: t\nvessel: no_such_vessel.yaml\n"
                             "simulation: {dt: 0.01, duration: 5}\n"
                             "thrust_program:\n  commands:\n    - {t: 0, thrust: [1, 1, 0]}\n");
  EXPECT_THAT(d.str(), HasSubstr("no_such_vessel.yaml"));
}

TEST_F(Compile, AThrustProgramWithTheWrongNumberOfThrustersPointsAtTheCommand) {
  const auto d = first_error("case.yaml", open_loop("thrust_program:\n"
                                                    "  commands:\n"
                                                    "    - {t: 0, thrust: [1, 1, 0]}\n"
                                                    "    - {t: 1, thrust: [1, 1]}\n"));
  EXPECT_THAT(d.file, HasSubstr("case.yaml"));
  EXPECT_EQ(d.line,
            8);  // the second command's line (name, seed, vessel, simulation, 2 keys, 2 commands)
  EXPECT_THAT(d.message, HasSubstr("thrust_program.commands[1].thrust: expected 3 values"));
}

TEST_F(Compile, AnUnknownControllerPluginPointsAtTheController) {
  const fs::path dir = usvsim_test::tmp("unknown_plugin");
  std::ofstream(dir / "case.yaml") << "base: " << (kSrc / "scenarios/paper/calm.yaml").string()
                                   << "\ncontroller:\n  plugin: no_such_plugin\n";
  try {
    (void)usvsim::compile(usvsim::load_scenario(dir / "case.yaml"));
    ADD_FAILURE() << "an unknown plugin compiled";
  } catch (const usvsim::ConfigError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    const auto& d = e.diagnostics().front();
    EXPECT_THAT(d.message, HasSubstr("controller.plugin"));
    EXPECT_THAT(d.message, HasSubstr("no_such_plugin"));
    EXPECT_GT(d.line, 0);
  }
}

TEST_F(Compile, ThePaperCasesDifferOnlyInTheirDisturbances) {
  const auto calm = paper("calm.yaml");
  const auto current = paper("current.yaml");
  const auto both = paper("current_waves.yaml");
  EXPECT_DOUBLE_EQ(current->current.speed, 0.5);  // the paper's 0.5 m/s current
  EXPECT_TRUE(current->waves.empty());
  EXPECT_DOUBLE_EQ(both->current.speed, 0.5);
  EXPECT_FALSE(both->waves.empty());
  // Same vessel, route and start in every case.
  EXPECT_EQ(calm->vessel.mass, both->vessel.mass);
  EXPECT_EQ(calm->route->path.length(), both->route->path.length());
  EXPECT_EQ(calm->start.x, both->start.x);
}

}  // namespace
