// The field tables are the one description of the scenario keys: the committed key tables of
// scenarios/README.md are what the tables generate (regenerate with
// `usvsim schema --update scenarios/README.md`), every table has its block, and the loader
// reads, range-checks and defaults each field as its row says.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/scenario_files.hpp"
#include "usvsim/field_docs.hpp"
#include "usvsim/guidance_params.hpp"
#include "usvsim/scenario.hpp"
#include "usvsim/scenario_fields.hpp"
#include "usvsim/vessel_asset.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

const fs::path kSrc = USVSIM_SOURCE_DIR;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

using usvsim_test::first_error;
using usvsim_test::write;

const std::string kBase = "base: " + (kSrc / "scenarios/paper/calm.yaml").string() + "\n";

// `readme`'s generated blocks are what the tables give, and it has a block for every section
// whose name starts with `prefix` (scenario sections have none).
void expect_generated(const fs::path& readme, bool vessel) {
  const std::string text = slurp(kSrc / readme);
  ASSERT_FALSE(text.empty()) << readme;
  std::vector<std::string> unknown;
  const std::string generated = usvsim::update_field_blocks(text, &unknown);
  EXPECT_TRUE(unknown.empty()) << unknown.front();
  EXPECT_TRUE(text == generated) << readme.string()
                                 << " differs from the field tables: run `usvsim schema --update "
                                 << readme.string() << "`";
  for (const auto& s : usvsim::scenario_field_sections()) {
    if ((s.rfind("vessel.", 0) == 0) != vessel) continue;
    EXPECT_THAT(text, HasSubstr("<!-- fields: " + s + " -->")) << readme << ": " << s;
  }
}

TEST(FieldDocs, ScenarioReadmeTablesAreGenerated) {
  expect_generated("scenarios/README.md", false);
}

TEST(FieldDocs, VesselReadmeTablesAreGenerated) {
  expect_generated("assets/vessels/README.md", true);
}

TEST(FieldDocs, UpdateReplacesAStaleBlockAndKeepsTheRest) {
  const std::string stale =
      "intro\n<!-- fields: environment.wind -->\n| old |\n<!-- /fields -->\nend\n";
  const std::string fresh = usvsim::update_field_blocks(stale);
  EXPECT_THAT(fresh, HasSubstr("| `gust_tau` | s | 10 | > 0 |"));
  EXPECT_EQ(fresh.find("| old |"), std::string::npos);
  EXPECT_EQ(fresh.substr(0, 6), "intro\n");
  EXPECT_EQ(fresh.substr(fresh.size() - 4), "end\n");
  std::vector<std::string> unknown;
  const std::string odd = "<!-- fields: nosuch -->\nkept\n<!-- /fields -->\n";
  EXPECT_EQ(usvsim::update_field_blocks(odd, &unknown), odd);
  EXPECT_EQ(unknown, std::vector<std::string>{"nosuch"});
}

TEST(FieldDocs, DefaultsAreTheMembersInitialisers) {
  const auto t = usvsim::scenario_field_table("environment");
  ASSERT_TRUE(t);
  EXPECT_THAT(*t, HasSubstr("| `gravity` | m/s² | 9.80665 | [9.7, 9.9] |"));
  EXPECT_THAT(*t, HasSubstr("| `kinematic_viscosity` | m²/s | 1.19e-6 | (0, 0.0001] |"));
  EXPECT_THAT(*usvsim::scenario_field_table("guidance"), HasSubstr("| `law` | — | `l1` |"));
  EXPECT_THAT(*usvsim::scenario_field_table("allocation"),
              HasSubstr("| `tau_d` | s, list of 3 | [0.5, 0.5, 0.25] | [0, 5] |"));
  EXPECT_THAT(*usvsim::scenario_field_table("vessel.hull"),
              HasSubstr("| `min_reynolds` | — | 1e5 |"));
  EXPECT_THAT(*usvsim::scenario_field_table("vessel.electrical"),
              HasSubstr("| `bus_voltage` | V | required | > 0 |"));
  EXPECT_FALSE(usvsim::scenario_field_table("controller"));
}

// A scenario that gives no guidance key runs with GuidanceParams' defaults, and every key of
// the guidance table reaches the member its row names.
TEST(FieldDocs, GuidanceKeysReachTheirMembers) {
  const auto calm = usvsim::load_scenario(kSrc / "scenarios/paper/calm.yaml");
  const usvsim::GuidanceParams d;
  EXPECT_EQ(calm.guidance.period, d.period);
  const auto f = write("guidance.yaml", kBase +
                                            "guidance: {law: pursuit, l1_period: 30, l1_damping: "
                                            "0.5, min_l1_distance: 4, crab: false}\n");
  const auto s = usvsim::load_scenario(f);
  EXPECT_EQ(s.guidance.law, usvsim::GuidanceLawKind::pursuit);
  EXPECT_EQ(s.guidance.period, 30.0);
  EXPECT_EQ(s.guidance.damping, 0.5);
  EXPECT_EQ(s.guidance.min_l1, 4.0);
  EXPECT_FALSE(s.guidance.crab_compensation);
  EXPECT_EQ(s.guidance.max_intercept_deg, d.max_intercept_deg);  // not a scenario key
}

// The positioned errors come from the rows: bounds and unit in the message, the enum's names
// listed, for a hydro table (wind) and a config one (allocation's lists).
TEST(FieldDocs, ErrorsNameTheRowsBoundsAndNames) {
  EXPECT_THAT(
      first_error(write("tau.yaml", kBase + "environment:\n  wind: {gust_tau: 0}\n")),
      HasSubstr(":3:20: error: environment.wind.gust_tau: expected a number > 0 (s), got 0"));
  EXPECT_THAT(first_error(write("prof.yaml", kBase + "environment:\n  current: {profile: log}\n")),
              HasSubstr("environment.current.profile: expected one of uniform | linear | "
                        "power-law, got 'log'"));
  EXPECT_THAT(first_error(write("w.yaml", kBase + "allocation: {weights: [1, 0, 3]}\n")),
              HasSubstr("allocation.weights[1]: expected a number > 0 (1/N, 1/N, 1/(N m)), got 0"));
  EXPECT_THAT(first_error(write("ss.yaml", kBase + "environment:\n  waves: {sea_state: 7}\n")),
              HasSubstr("environment.waves.sea_state: expected an integer in [0, 6], got 7"));
}

// The V2500 asset with one edit: the loader's diagnostics, one per line.
std::string vessel_errors(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = slurp(kSrc / "assets/vessels/v2500.yaml");
  const std::size_t at = text.find(from);
  if (at == std::string::npos) return "edit not found: " + from;
  text.replace(at, from.size(), to);
  const fs::path f = write(name + ".yaml", text);
  try {
    (void)usvsim::load_vessel(f);
  } catch (const usvsim::ConfigError& e) {
    std::string all;
    for (const auto& d : e.diagnostics()) all += d.str() + "\n";
    return all;
  }
  return "";
}

// The vessel asset's tables: hydro's windage rows, a required thruster row, the lag's names.
TEST(FieldDocs, VesselKeysAreReadByTheirRows) {
  EXPECT_THAT(vessel_errors("cx", "cx: 0.7", "cx: 3"),
              HasSubstr("windage.cx: expected a number in [0, 2], got 3"));
  EXPECT_THAT(vessel_errors("lag", "efficiency: 0.35                 #",
                            "efficiency: 0.35\n    lag: spin #"),
              HasSubstr("thrusters[0].lag: expected one of thrust | shaft_speed, got 'spin'"));
  EXPECT_THAT(vessel_errors("tau", "tau: 0.5                         #", "#"),
              HasSubstr("missing required key 'tau' (a number > 0 (s))"));
  const auto v = usvsim::load_vessel(kSrc / "assets/vessels/v2500.yaml");
  EXPECT_EQ(v.thrusters[0].lag, usvsim::hydro::ThrusterParams::Lag::thrust);  // the default
  EXPECT_EQ(v.windage.cx, 0.7);
}

// hydro's validate checks the same rows as the loader.
TEST(FieldDocs, HydroValidateUsesTheTableBounds) {
  usvsim::hydro::WindSpec w;
  w.gust_sigma = 25.0;  // the row's [0, 20]
  try {
    usvsim::hydro::validate(w);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("WindSpec.gust_sigma = 25: expected a number in [0, 20] (m/s)"));
  }
  usvsim::GuidanceParams g;
  g.damping = 3.0;
  EXPECT_THROW(usvsim::hydro::check_fields(usvsim::kGuidanceFields, g), std::invalid_argument);
}

}  // namespace
