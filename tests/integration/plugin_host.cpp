// The controller plugin host (engine/sim/include/usvsim/plugin_host.hpp) with the real "adrc"
// and "pid" plugins and the deliberately broken test plugins of tests/plugins/, plus a
// closed-loop sanity check of both controllers on a simple 3-DOF plant through the mixer.
#include "usvsim/plugin_host.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>

#include "usvsim/allocation.hpp"
#include "usvsim/model.hpp"
#include "usvsim/scenario.hpp"
#include "usvsim/simulation.hpp"
#include "usvsim/vessel_asset.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>
#include "support/fixtures.hpp"
#include "support/v2500_like_constants.hpp"

namespace {

const std::string kLibDir = std::string(USVSIM_BINARY_DIR) + "/lib";
const std::string kTestPluginDir = std::string(USVSIM_BINARY_DIR) + "/tests/plugins";

class PluginHost : public ::testing::Test {
 protected:
  void SetUp() override { usvsim_test::fixtures::use_build_plugins(); }
};

usvsim_vessel_constants v2500() { return usvsim_test::v2500_like_constants(); }

usvsim_controller_input make_input(uint32_t k, double period) {
  usvsim_controller_input in{};
  in.struct_size = 0;  // the host fills the sizes
  in.step_index = k;
  in.t = k * period;
  in.period = period;
  in.u_ref = 1.4;
  in.xte = 0.5;
  in.psi = 0.1;
  in.psi_ref = -0.2;
  in.vessel = v2500();
  in.vessel.struct_size = 0;
  return in;
}

std::string load_error(const std::string& name, const std::string& cfg = "{}") {
  try {
    auto p = usvsim::ControllerPlugin::load(name, cfg);
  } catch (const usvsim::PluginError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

TEST_F(PluginHost, LoadsAdrcAndPidFromTheSearchPath) {
  for (const char* name : {"adrc", "pid"}) {
    auto plugin = usvsim::ControllerPlugin::load(name, "{}");
    ASSERT_NE(plugin, nullptr);
    EXPECT_EQ(plugin->name(), name);
    EXPECT_EQ(plugin->abi_version(), USVSIM_CONTROLLER_ABI_VERSION);
    EXPECT_EQ(plugin->path().filename().string(), std::string("usvsim_controller_") + name + ".so");
    plugin->reset(42);
    usvsim_controller_output out{};
    for (uint32_t k = 0; k < 20; ++k) {
      plugin->step(make_input(k, 0.05), out);
      EXPECT_EQ(out.flags, USVSIM_OUT_FORCES);
      // Speed below the setpoint: push forward; heading right of the setpoint: turn to
      // port (negative Mz); to starboard of the path: push to port.
      EXPECT_GT(out.fx, 0.0) << name << " tick " << k;
      EXPECT_LE(out.mz, 0.0) << name << " tick " << k;
      EXPECT_LE(out.fy, 0.0) << name << " tick " << k;
    }
    EXPECT_LT(out.mz, 0.0) << name;
    EXPECT_LT(out.fy, 0.0) << name;
    EXPECT_GE(out.n_diagnostics, 7u);
    EXPECT_LE(out.n_diagnostics, static_cast<uint32_t>(USVSIM_MAX_DIAGNOSTICS));
  }
  auto adrc = usvsim::ControllerPlugin::load("adrc", "{heading: {b0: 0.01}}");
  usvsim_controller_output out{};
  adrc->step(make_input(0, 0.05), out);
  bool has_z3 = false;
  for (uint32_t i = 0; i < out.n_diagnostics; ++i) {
    has_z3 = has_z3 || std::string(out.diag[i].name) == "heading.z3";
  }
  EXPECT_TRUE(has_z3);
}

TEST_F(PluginHost, ListsThePlugins) {
  bool adrc = false;
  bool pid = false;
  for (const auto& p : usvsim::list_plugins()) {
    if (p.shadowed || !p.compatible) continue;
    adrc = adrc || p.name == "adrc";
    pid = pid || p.name == "pid";
    EXPECT_EQ(p.abi_version, USVSIM_CONTROLLER_ABI_VERSION);
  }
  EXPECT_TRUE(adrc);
  EXPECT_TRUE(pid);
}

TEST_F(PluginHost, RejectsAnotherAbiMajorVersion) {
  const std::string path = kTestPluginDir + "/usvsim_controller_test_abi99.so";
  const std::string e = load_error(path);
  EXPECT_CONTAINS(e, path);
  EXPECT_CONTAINS(e, "built for controller ABI 99.0");
  EXPECT_CONTAINS(e, "this host implements ABI 1.4");
}

TEST_F(PluginHost, RejectsAShortDescriptor) {
  const std::string path = kTestPluginDir + "/usvsim_controller_test_short.so";
  const std::string e = load_error(path);
  EXPECT_CONTAINS(e, path);
  EXPECT_CONTAINS(e, "(ABI 1.4) declares a descriptor of 16 bytes");
  // A 1.4 host accepts the 1.0-1.2 descriptor (without copy_state), nothing shorter.
  EXPECT_CONTAINS(e, std::to_string(USVSIM_DESCRIPTOR_SIZE_1_0) + " bytes of host ABI 1.4");
}

TEST_F(PluginHost, ReportsTheMessageOfAFailingCreate) {
  const std::string path = kTestPluginDir + "/usvsim_controller_test_create_fails.so";
  const std::string e = load_error(path, "{x: 1}");
  EXPECT_CONTAINS(e, "'test_create_fails'");
  EXPECT_CONTAINS(e,
                  "failed to create its controller: test_create_fails: refusing to start "
                  "(config was {x: 1})");
}

TEST_F(PluginHost, NonFiniteOutputIsAnErrorNamingFieldAndTime) {
  const std::string path = kTestPluginDir + "/usvsim_controller_test_nan.so";
  for (const std::string cfg : {"{}", "{mode: thrust}"}) {
    auto plugin = usvsim::ControllerPlugin::load(path, cfg);
    usvsim_controller_output out{};
    plugin->step(make_input(0, 0.05), out);
    plugin->step(make_input(1, 0.05), out);
    try {
      plugin->step(make_input(2, 0.05), out);
      FAIL() << "NaN output accepted";
    } catch (const usvsim::PluginError& e) {
      EXPECT_CONTAINS(e.what(), "'test_nan'");
      EXPECT_CONTAINS(e.what(), cfg == "{}" ? "non-finite fy (nan)" : "non-finite thrust[1] (inf)");
      EXPECT_CONTAINS(e.what(), "at t = 0.100 s (tick 2)");
    }
  }
}

TEST_F(PluginHost, UnknownConfigKeyFailsCreateNamingTheKey) {
  for (const char* name : {"adrc", "pid"}) {
    const std::string e = load_error(name, "{heading: {b0: 0.01, bogus: 1}}");
    if (std::string(name) == "adrc") {
      EXPECT_CONTAINS(e, "unknown key 'heading.bogus'");
    } else {  // pid has no b0 either
      EXPECT_CONTAINS(e, "unknown key 'heading.b0'");
      EXPECT_CONTAINS(e, "unknown key 'heading.bogus'");
    }
    EXPECT_CONTAINS(e, "line 1, column 22");
    EXPECT_CONTAINS(e, std::string("controller plugin '") + name + "'");
  }
  // Block style, as the host re-emits a scenario's map; an out-of-range value.
  EXPECT_CONTAINS(load_error("adrc", "surge:\n  kp: -3\n"), "key 'surge.kp' must be > 0");
  EXPECT_CONTAINS(load_error("pid", "surge: {kp: 1e3}\nlaterall:\n  kp: 1\n"),
                  "unknown key 'laterall.kp' (valid sections: surge, heading, lateral)");
}

// ABI 1.1 appended fields; a plugin built against 1.0 (a frozen copy of the 1.0 structs in
// tests/plugins/test_plugin_abi10.c) loads and reads every 1.0 field at its 1.0 offset.
TEST_F(PluginHost, AnAbi10PluginStillLoadsAndReadsItsFields) {
  auto plugin =
      usvsim::ControllerPlugin::load(kTestPluginDir + "/usvsim_controller_test_abi10.so", "{}");
  EXPECT_EQ(plugin->abi_version(), (1u << 16u) | 0u);
  EXPECT_EQ(usvsim::abi_version_string(plugin->abi_version()), "1.0");
  EXPECT_EQ(usvsim::abi_version_string(USVSIM_CONTROLLER_ABI_VERSION), "1.4");
  plugin->reset(1);
  auto in = make_input(0, 0.05);
  in.path_length = 300.0;
  usvsim_controller_output out{};
  plugin->step(in, out);
  EXPECT_EQ(out.fx, 180.0);          // vessel.mass
  EXPECT_EQ(out.fy, 1.4);            // u_ref
  EXPECT_EQ(out.mz, 25.0 + 300.0);   // vessel.thrust_max[2] + path_length
  ASSERT_EQ(out.n_diagnostics, 2u);  // the host passed its longer 1.1 structs
  EXPECT_EQ(out.diag[0].value, static_cast<double>(sizeof(usvsim_controller_input)));
  EXPECT_EQ(out.diag[1].value, static_cast<double>(sizeof(usvsim_vessel_constants)));
  // The 1.1 fields lie after everything a 1.0 plugin reads.
  EXPECT_GE(offsetof(usvsim_controller_input, input_flags),
            offsetof(usvsim_controller_input, vessel) + offsetof(usvsim_vessel_constants, x_cg));
}

// ABI 1.4 appended config_keys to the descriptor; a plugin built for 1.3 (test_abi13 declares
// 1.3 and the 1.3 descriptor size, and keeps a trap that aborts where 1.4 put config_keys) loads,
// runs, still copies its state, and reports no key table.
TEST_F(PluginHost, AnAbi13PluginStillLoadsAndReportsNoKeyTable) {
  const std::string path = kTestPluginDir + "/usvsim_controller_test_abi13.so";
  auto plugin = usvsim::ControllerPlugin::load(path, "{}");
  EXPECT_EQ(usvsim::abi_version_string(plugin->abi_version()), "1.3");
  EXPECT_TRUE(plugin->can_copy_state());
  EXPECT_FALSE(plugin->config_keys().has_value());
  EXPECT_FALSE(usvsim::plugin_config_keys(path).has_value());
  plugin->reset(1);
  usvsim_controller_output out{};
  plugin->step(make_input(0, 0.05), out);
  EXPECT_EQ(out.fx, 1.0);
  EXPECT_EQ(USVSIM_DESCRIPTOR_SIZE_1_3,
            offsetof(usvsim_controller_descriptor, copy_state) + sizeof(void (*)()));
  // A 1.0 plugin has no table either.
  EXPECT_FALSE(
      usvsim::plugin_config_keys(kTestPluginDir + "/usvsim_controller_test_abi10.so").has_value());
}

// ABI 1.2 appended the 3-DOF model at the end of the input: the 1.1 layout (448 bytes of
// input, 216 of vessel constants, sizes of the 1.1 header) is a prefix of the 1.2 one, so a
// plugin built for 1.1 reads every field where it was. The realised-force test plugin is
// built as a 1.1 plugin (it declares ABI 1.1) and runs a whole scenario below.
TEST_F(PluginHost, TheAbi12ModelIsAppendedAfterThe11Layout) {
  EXPECT_EQ(offsetof(usvsim_controller_input, model), 448u);
  EXPECT_EQ(sizeof(usvsim_vessel_constants), 216u);
  EXPECT_EQ(offsetof(usvsim_controller_input, thrust_realised) +
                sizeof(usvsim_controller_input{}.thrust_realised),
            448u);
  auto plugin =
      usvsim::ControllerPlugin::load(kTestPluginDir + "/usvsim_controller_test_realised.so", "{}");
  EXPECT_EQ(usvsim::abi_version_string(plugin->abi_version()), "1.1");
}

// A telemetry CSV: its column names and its rows of numbers.
struct TelemetryCsv {
  std::vector<std::string> cols;
  std::vector<std::vector<double>> rows;
  size_t col(const std::string& name) const {
    for (size_t i = 0; i < cols.size(); ++i) {
      if (cols[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return size_t{0};
  }
};

TelemetryCsv read_telemetry(const std::filesystem::path& file) {
  TelemetryCsv csv;
  std::ifstream tel(file);
  std::string line;
  std::getline(tel, line);
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) csv.cols.push_back(c);
  }
  while (std::getline(tel, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) row.push_back(std::stod(c));
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

// The realised generalised force the host passes (ABI 1.1) is the recomposition of the
// thrusters' actual thrusts on the real geometry, computed here independently from the
// vessel asset, over a run with lags and saturation.
TEST_F(PluginHost, ATestPluginSeesTheRealisedForceOfTheActualThrusts) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(USVSIM_TEST_TMP) / "realised";
  fs::create_directories(dir);
  const fs::path scen = dir / "realised.yaml";
  {
    std::ofstream f(scen);
    f << "base: " << USVSIM_SOURCE_DIR << "/scenarios/paper/calm.yaml\n"
      << "simulation: {duration: 30, stop_at_path_end: false}\n"
      << "controller: {plugin: " << kTestPluginDir << "/usvsim_controller_test_realised.so}\n"
      << "allocation: {mixer: exact, delay_compensation: true}\n"
      << "output: {telemetry_rate: 20}\n";  // one row per controller tick (20 Hz)
  }
  const auto model = usvsim::compile(usvsim::load_scenario(scen));
  usvsim::RunOptions ro;
  ro.out_dir = dir / "out";
  const auto r = usvsim::run(model, ro);
  ASSERT_FALSE(r.failed) << r.failure_reason;

  // Geometry from the asset: positions relative to the CG, horizontal directions.
  const auto v = usvsim::load_vessel(fs::path(USVSIM_SOURCE_DIR) / "assets/vessels/v2500.yaml");
  ASSERT_EQ(v.thrusters.size(), 3u);

  const TelemetryCsv tel = read_telemetry(ro.out_dir / "telemetry.csv");
  const size_t c_thr[3] = {tel.col("thrust_stern_left[N]"), tel.col("thrust_stern_right[N]"),
                           tel.col("thrust_bow[N]")};
  const size_t c_fx = tel.col("fx_real[-]"), c_fy = tel.col("fy_real[-]"),
               c_mz = tel.col("mz_real[-]");
  const size_t c_flags = tel.col("flags[-]"), c_n = tel.col("n_realised[-]"),
               c_t0 = tel.col("thr0[-]");
  const std::vector<std::vector<double>>& rows = tel.rows;
  ASSERT_GT(rows.size(), 500u);
  // Row j (after tick 5 j) shows the diagnostics of the controller tick 5 (j - 1), which saw
  // the thrusts of row j - 1.
  double max_fx = 0.0, max_mz = 0.0, max_thr = 0.0;
  for (size_t j = 1; j < rows.size(); ++j) {
    const auto& prev = rows[j - 1];
    const auto& now = rows[j];
    double fx = 0.0, fy = 0.0, mz = 0.0;
    for (size_t i = 0; i < 3; ++i) {
      const double t = prev[c_thr[i]];
      const auto& th = v.thrusters[i];
      const double x = th.position_B.x() - v.r_cg_B.x();
      const double y = th.position_B.y() - v.r_cg_B.y();
      fx += t * th.direction_B.x();
      fy += t * th.direction_B.y();
      mz += x * t * th.direction_B.y() - y * t * th.direction_B.x();
    }
    // The V2500 asset has a 3-DOF reference model: the host passes it too (ABI 1.2).
    EXPECT_EQ(now[c_flags], static_cast<double>(USVSIM_IN_REALISED | USVSIM_IN_MODEL));
    EXPECT_EQ(now[c_n], 3.0);
    // The CSV holds 9 significant digits: 1e-6 of forces of O(100 N) is the rounding.
    EXPECT_NEAR(now[c_t0], prev[c_thr[0]], 1e-6 * (1.0 + std::abs(prev[c_thr[0]])));
    EXPECT_NEAR(now[c_fx], fx, 1e-5);
    EXPECT_NEAR(now[c_fy], fy, 1e-5);
    EXPECT_NEAR(now[c_mz], mz, 1e-5);
    max_fx = std::max(max_fx, std::abs(fx));
    max_mz = std::max(max_mz, std::abs(mz));
    max_thr = std::max(max_thr, std::abs(prev[c_thr[2]]));
  }
  // The run exercised the thrusters: large forces, and the bow thruster near its limit.
  EXPECT_GT(max_fx, 150.0);
  EXPECT_GT(max_mz, 10.0);
  EXPECT_GT(max_thr, 20.0);
}

TEST_F(PluginHost, NotFoundListsTheSearchPath) {
  const std::string e = load_error("no_such_controller");
  EXPECT_CONTAINS(e, "controller plugin 'no_such_controller' not found");
  EXPECT_CONTAINS(e, "usvsim_controller_no_such_controller.so");
  EXPECT_CONTAINS(e, kLibDir);
  EXPECT_CONTAINS(load_error("/nonexistent/usvsim_controller_x.so"), "does not exist");
}

// ---------------------------------------------------------------------------------------
// Closed loop on a simple planar model: diagonal mass (rigid + added), linear + quadratic
// damping, first-order thruster lags (tau 0.5 s stern, 0.25 s bow) with the V2500 limits,
// the study's mixer, a constant 8 N push to the east (from the west), and position noise of
// ~0.01 m. A straight path to the north from the origin; the cross-track error is the east
// offset; a line-of-sight law (lookahead 6 m) gives the heading setpoint. The parameters
// are plausible for a 2.5 m, 180 kg hull, not the V2500's: this checks signs, frames and
// that the default gains give a stable loop, not performance.

struct LoopResult {
  double max_abs_xte_late = 0.0;  // m, over the last 30 s
  double max_abs_psi_late = 0.0;  // rad
  double max_abs_du_late = 0.0;   // m/s
};

LoopResult run_loop(const std::string& plugin_name, bool delay_compensation) {
  auto plugin = usvsim::ControllerPlugin::load(plugin_name, "{}");
  plugin->reset(1);
  const auto vc = v2500();
  usvsim::DelayCompensatorParams dp;
  dp.enabled = delay_compensation;
  const double period = 0.05;
  usvsim::Allocator alloc(
      usvsim::MixerParams{vc.alpha_stern, vc.x_bow_thruster, vc.y_stern_thruster}, dp, period);
  const double m11 = 198.0, m22 = 324.0, m66 = 150.0;
  double x = 0.0, y = 4.0, psi = 30.0 * std::numbers::pi / 180.0;  // 4 m east, heading NE
  double u = 0.0, v = 0.0, r = 0.0;
  std::array<double, 3> thrust{};  // actual thrusts after the lags
  std::array<double, 3> cmd{};
  const std::array<double, 3> tau = {0.5, 0.5, 0.25};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.017, 0.017);  // sigma ~ 0.01 m
  const double dt = 0.01;
  const int sub = 5;
  LoopResult res;
  usvsim_controller_output out{};
  for (uint32_t k = 0; k < 2400; ++k) {  // 120 s
    usvsim_controller_input in{};
    in.step_index = k;
    in.t = k * period;
    in.period = period;
    in.x_N = x + noise(rng);
    in.y_N = y + noise(rng);
    in.psi = std::remainder(psi, 2.0 * std::numbers::pi);
    in.u = u;
    in.v = v;
    in.r = r;
    in.xte = in.y_N;
    in.path_heading = 0.0;
    in.psi_ref = std::atan2(-in.xte, 6.0);
    in.u_ref = 1.4;
    in.vessel = vc;
    plugin->step(in, out);
    cmd = alloc.allocate(out.fx, out.fy, out.mz);
    for (int s = 0; s < sub; ++s) {
      for (size_t i = 0; i < 3; ++i) {
        const double c = std::clamp(cmd[i], vc.thrust_min[i], vc.thrust_max[i]);
        thrust[i] += (c - thrust[i]) * (1.0 - std::exp(-dt / tau[i]));
      }
      const auto tau_B = usvsim::recompose(alloc.mixer(), thrust);
      // Disturbance: 8 N to the east in N, expressed in B.
      const double fe = 8.0;
      const double fdx = fe * std::sin(psi);
      const double fdy = fe * std::cos(psi);
      const double du = (tau_B[0] + fdx - 20.0 * u - 15.0 * u * std::abs(u) + m22 * v * r) / m11;
      const double dv = (tau_B[1] + fdy - 80.0 * v - 100.0 * v * std::abs(v) - m11 * u * r) / m22;
      const double dr = (tau_B[2] - 60.0 * r - 30.0 * r * std::abs(r)) / m66;
      u += dt * du;
      v += dt * dv;
      r += dt * dr;
      x += dt * (u * std::cos(psi) - v * std::sin(psi));
      y += dt * (u * std::sin(psi) + v * std::cos(psi));
      psi += dt * r;
    }
    if (in.t > 90.0) {
      res.max_abs_xte_late = std::max(res.max_abs_xte_late, std::abs(y));
      res.max_abs_psi_late =
          std::max(res.max_abs_psi_late, std::abs(std::remainder(psi, 2.0 * std::numbers::pi)));
      res.max_abs_du_late = std::max(res.max_abs_du_late, std::abs(u - 1.4));
    }
  }
  return res;
}

TEST_F(PluginHost, BothControllersHoldAStraightPathOnASimplePlant) {
  for (const char* name : {"adrc", "pid"}) {
    for (bool dc : {false, true}) {
      const LoopResult r = run_loop(name, dc);
      // Bounds: well above the noise (0.01 m) and the steady crab needed against the push,
      // far below the 4 m initial offset: an inverted sign or an unstable loop fails.
      EXPECT_LT(r.max_abs_xte_late, 0.25) << name << " delay_comp=" << dc;
      EXPECT_LT(r.max_abs_psi_late, 0.15) << name << " delay_comp=" << dc;
      EXPECT_LT(r.max_abs_du_late, 0.05) << name << " delay_comp=" << dc;
    }
  }
}

}  // namespace
