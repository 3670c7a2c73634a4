// The configuration keys a plugin reports (ABI 1.4, the descriptor's config_keys): every shipped
// plugin's table is well formed, it is what the plugin runs with when a key is not set (a run
// with no gains set and one with every key set to its table default are bit for bit the same),
// the host refuses a malformed table, and `usvsim plugins --config NAME` prints it (and reports
// a library that crashes while loading).
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <memory>
#include <set>
#include <string>

#include "usvsim/model.hpp"
#include "usvsim/plugin_host.hpp"
#include "usvsim/simulation.hpp"

#include "support/cli.hpp"
#include "support/fixtures.hpp"
#include "support/same_run.hpp"

namespace {

using usvsim_test::kBin;
using usvsim_test::slurp;
using usvsim_test::tmp;

const char* const kShipped[] = {"adrc", "adrc_model", "pid"};

std::string shortest(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

// The flow-style controller config that sets every key of `keys` to its default (channels
// nested as the plugins' reader expects: {realised_forces: 1, heading: {kp: 70, ...}, ...}).
std::string all_defaults_yaml(const usvsim::PluginConfigKeys& keys) {
  std::string top;
  std::string channels;
  std::string open;  // the channel being written
  for (const usvsim::PluginConfigKey& k : keys) {
    const size_t dot = k.key.find('.');
    if (dot == std::string::npos) {
      top += k.key + ": " + shortest(k.default_value) + ", ";
      continue;
    }
    const std::string ch = k.key.substr(0, dot);
    if (ch != open) {
      channels += (open.empty() ? "" : "}, ") + ch + ": {";
      open = ch;
    } else {
      channels += ", ";
    }
    channels += k.key.substr(dot + 1) + ": " + shortest(k.default_value);
  }
  return "{" + top + channels + (open.empty() ? "" : "}") + "}";
}

usvsim::RunResult run_with(const std::shared_ptr<const usvsim::Model>& model,
                           std::unique_ptr<usvsim::ControllerPlugin> plugin) {
  usvsim::RunOptions ro;
  ro.controller = std::move(plugin);
  return usvsim::run(model, ro);
}

TEST(PluginConfig, EveryShippedPluginReportsAWellFormedTable) {
  usvsim_test::fixtures::use_build_plugins();
  for (const char* name : kShipped) {
    SCOPED_TRACE(name);
    const auto keys = usvsim::plugin_config_keys(name);
    ASSERT_TRUE(keys.has_value());
    EXPECT_GE(keys->size(), 10u);
    std::set<std::string> seen;
    for (const usvsim::PluginConfigKey& k : *keys) {
      EXPECT_TRUE(seen.insert(k.key).second) << "duplicate " << k.key;
      EXPECT_TRUE(std::isfinite(k.default_value)) << k.key;
      EXPECT_FALSE(k.unit.empty()) << k.key;
      EXPECT_FALSE(k.doc.empty()) << k.key;
      if (k.kind == USVSIM_KEY_FLAG) {
        EXPECT_TRUE(k.default_value == 0.0 || k.default_value == 1.0) << k.key;
      }
    }
    // The loaded plugin reports the same table.
    const auto loaded = usvsim::ControllerPlugin::load(name, "{}")->config_keys();
    ASSERT_TRUE(loaded.has_value());
    ASSERT_EQ(loaded->size(), keys->size());
    for (size_t i = 0; i < keys->size(); ++i) EXPECT_EQ((*loaded)[i].key, (*keys)[i].key);
  }
}

// adrc_model documents "every key of adrc, same defaults": its table starts with adrc's.
TEST(PluginConfig, AdrcModelStartsWithTheKeysAndDefaultsOfAdrc) {
  usvsim_test::fixtures::use_build_plugins();
  const auto adrc = usvsim::plugin_config_keys("adrc");
  const auto model = usvsim::plugin_config_keys("adrc_model");
  ASSERT_TRUE(adrc && model);
  ASSERT_GT(model->size(), adrc->size());
  for (size_t i = 0; i < adrc->size(); ++i) {
    EXPECT_EQ((*model)[i].key, (*adrc)[i].key);
    EXPECT_EQ((*model)[i].default_value, (*adrc)[i].default_value) << (*adrc)[i].key;
  }
}

// The table is what the plugin runs with: 20 s of the calm paper case with no gains set and with
// every key of the table set to its default give the same metrics, bit for bit. One key off its
// default by 10 % changes them (the comparison can fail).
TEST(PluginConfig, NoKeysSetRunsExactlyAsEveryKeySetToItsTableDefault) {
  usvsim_test::fixtures::use_build_plugins();
  auto spec = usvsim_test::fixtures::paper_scenario("calm", "pid");
  spec.simulation.duration = 20.0;
  const auto model = usvsim::compile(spec);
  for (const char* name : kShipped) {
    SCOPED_TRACE(name);
    const auto keys = usvsim::plugin_config_keys(name);
    ASSERT_TRUE(keys.has_value());
    const std::string all = all_defaults_yaml(*keys);
    const auto a = run_with(model, usvsim::ControllerPlugin::load(name, "{}"));
    const auto b = run_with(model, usvsim::ControllerPlugin::load(name, all));
    ASSERT_FALSE(a.failed) << a.failure_reason;
    ASSERT_FALSE(b.failed) << b.failure_reason << " with " << all;
    usvsim_test::expect_same_metrics(a, b);
    // heading.kp (pid) / heading.wo (adrc, adrc_model) at 1.1 x its default.
    usvsim::PluginConfigKeys off = *keys;
    for (usvsim::PluginConfigKey& k : off) {
      if (k.key == "heading.kp" || k.key == "heading.wo") k.default_value *= 1.1;
    }
    const auto c = run_with(model, usvsim::ControllerPlugin::load(name, all_defaults_yaml(off)));
    ASSERT_FALSE(c.failed) << c.failure_reason;
    EXPECT_NE(a.metrics.control_effort_Ns, c.metrics.control_effort_Ns);
  }
}

TEST(PluginConfig, AMalformedTableIsAnErrorNamingTheKey) {
  const std::string path = (kBin / "tests/plugins/usvsim_controller_test_badkeys.so").string();
  try {
    (void)usvsim::plugin_config_keys(path);
    FAIL() << "a table with a duplicate key was accepted";
  } catch (const usvsim::PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("configuration key 'surge.kp' is listed twice"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// `usvsim plugins --config NAME`: one JSON object, one key a line, in the table's order, the
// defaults in their shortest round-trip form; an old plugin gives "keys": null; an unknown name
// is an error with a non-zero exit.
TEST(PluginConfig, CliPrintsTheTableAsJson) {
  usvsim_test::fixtures::use_build_plugins();
  const auto dir = tmp("cli");
  ASSERT_EQ(usvsim_test::usvsim("plugins --config pid", dir / "pid.json"), 0);
  const std::string out = slurp(dir / "pid.json");
  EXPECT_EQ(out.rfind("{\"plugin\": \"pid\", \"host_abi\": \"1.4\", \"keys\": [\n", 0), 0u) << out;
  size_t pos = 0;
  const auto keys = usvsim::plugin_config_keys("pid");
  ASSERT_TRUE(keys.has_value());
  for (const usvsim::PluginConfigKey& k : *keys) {
    const std::string line = "{\"key\": \"" + k.key + "\", \"kind\": \"" +
                             (k.kind == USVSIM_KEY_FLAG ? "flag" : "number") +
                             "\", \"default\": " + shortest(k.default_value) + ", \"unit\": \"" +
                             k.unit + "\", \"doc\": \"" + k.doc + "\"}";
    const size_t at = out.find(line, pos);
    ASSERT_NE(at, std::string::npos) << line << "\nin\n" << out;
    pos = at + line.size();
  }
  EXPECT_NE(out.find("\"key\": \"heading.kp\", \"kind\": \"number\", \"default\": 70,"),
            std::string::npos);
  EXPECT_EQ(out.substr(out.size() - 4), "\n]}\n");

  const std::string old = (kBin / "tests/plugins/usvsim_controller_test_abi10.so").string();
  ASSERT_EQ(usvsim_test::usvsim("plugins --config " + old, dir / "old.json"), 0);
  EXPECT_NE(slurp(dir / "old.json").find("\"keys\": null}"), std::string::npos);

  EXPECT_EQ(usvsim_test::usvsim("plugins --config no_such_plugin", dir / "unknown.txt"), 1);
  const std::string err = slurp(dir / "unknown.txt");
  EXPECT_NE(err.find("usvsim plugins --config: controller plugin 'no_such_plugin' not found"),
            std::string::npos)
      << err;
  EXPECT_EQ(err.find("\"keys\""), std::string::npos) << err;
}

// A library that crashes in its constructor, inside dlopen(), is probed in a child first: the
// command reports it and exits 1 instead of dying with it. (The signal's name is not checked:
// under ASan with abort_on_error the child ends with SIGABRT.)
TEST(PluginConfig, CliReportsAPluginThatCrashesWhileLoading) {
  const auto dir = tmp("cli_ctor");
  const std::string lib = (kBin / "tests/plugins/usvsim_controller_faulty_ctor.so").string();
  EXPECT_EQ(usvsim_test::usvsim("plugins --config " + lib, dir / "ctor.txt"), 1);
  const std::string err = slurp(dir / "ctor.txt");
  EXPECT_NE(err.find("usvsim plugins --config: '" + lib + "' crashed while loading: SIG"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find(" in dlopen"), std::string::npos) << err;
}

}  // namespace
