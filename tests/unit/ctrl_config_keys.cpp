// The plugins' key tables (usvsim/blocks/config_keys.hpp, ABI 1.4): a KeyTable reads a config
// with the table's defaults, refuses a key it does not list (a bug of the plugin), and builds
// the ABI struct the descriptor's config_keys returns.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "usvsim/blocks/blocks.hpp"

namespace {

using usvsim::blocks::Bounds;
using usvsim::blocks::Config;
using usvsim::blocks::KeyTable;

constexpr std::array kA = {usvsim::blocks::number_key("surge.kp", 2.5, "1/s", "gain"),
                           usvsim::blocks::flag_key("surge.enabled", true, "switch")};
constexpr std::array kB = {usvsim::blocks::number_key("tau", 0.0, "s", "time constant")};
constexpr auto kAB = usvsim::blocks::concat_keys(kA, kB);

// Looked up at compile time: a key missing from the table would not compile here.
static_assert(KeyTable(kA).default_of("surge.kp", USVSIM_KEY_NUMBER) == 2.5);
static_assert(KeyTable(usvsim::blocks::kAdrcKeys).default_of("heading.wf", USVSIM_KEY_NUMBER) ==
              usvsim::blocks::kPrefilterWf);

TEST(ConfigKeys, AbsentKeysTakeTheTableDefaultAndSetKeysTheirValue) {
  const KeyTable keys(kA);
  Config none = Config::parse("{}");
  EXPECT_EQ(keys.number(none, "surge.kp", Bounds::positive()), 2.5);
  EXPECT_TRUE(keys.flag(none, "surge.enabled"));
  Config set = Config::parse("{surge: {kp: 4, enabled: false}}");
  EXPECT_EQ(keys.number(set, "surge.kp", Bounds::positive()), 4.0);
  EXPECT_FALSE(keys.flag(set, "surge.enabled"));
  set.finish();  // both keys were read
}

TEST(ConfigKeys, AKeyNotInTheTableOrOfTheOtherKindIsAPluginBug) {
  const KeyTable keys(kA);
  Config cfg = Config::parse("{}");
  EXPECT_THROW((void)keys.number(cfg, "surge.ki", Bounds::any()), std::logic_error);
  EXPECT_THROW((void)keys.number(cfg, "surge.enabled", Bounds::any()), std::logic_error);
  EXPECT_THROW((void)keys.flag(cfg, "surge.kp"), std::logic_error);
}

TEST(ConfigKeys, ConcatKeepsTheOrderAndTheTableDescribesTheArray) {
  const KeyTable keys(kAB);
  ASSERT_EQ(keys.size(), 3u);
  EXPECT_STREQ(keys[0].key, "surge.kp");
  EXPECT_STREQ(keys[2].key, "tau");
  const usvsim_config_table t = keys.table();
  EXPECT_EQ(t.struct_size, sizeof(usvsim_config_table));
  EXPECT_EQ(t.key_size, sizeof(usvsim_config_key));
  EXPECT_EQ(t.n_keys, 3u);
  EXPECT_EQ(t.keys, kAB.data());
  EXPECT_EQ(t.keys[1].kind, USVSIM_KEY_FLAG);
  EXPECT_EQ(t.keys[1].default_value, 1.0);
}

// The shared ADRC table: heading_defaults() (used by the unit tests of the loops) is the table's.
TEST(ConfigKeys, HeadingDefaultsComeFromTheAdrcTable) {
  const KeyTable keys(usvsim::blocks::kAdrcKeys);
  const auto g = usvsim::blocks::heading_defaults();
  EXPECT_EQ(g.wo, keys.default_of("heading.wo", USVSIM_KEY_NUMBER));
  EXPECT_EQ(g.h1, keys.default_of("heading.h1", USVSIM_KEY_NUMBER));
  EXPECT_EQ(g.r0, keys.default_of("heading.r0", USVSIM_KEY_NUMBER));
  EXPECT_EQ(g.wf, usvsim::blocks::kPrefilterWf);
  EXPECT_TRUE(std::isnan(g.b0));  // derived at the first step, not in the table
}

}  // namespace
