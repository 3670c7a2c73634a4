// Output names derived from names in files stay one path component inside their folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "usvsim/bench.hpp"

namespace {

using usvsim::safe_file_component;

TEST(SafeFileComponent, KeepsOrdinaryNames) {
  EXPECT_EQ(safe_file_component("current_waves"), "current_waves");
  EXPECT_EQ(safe_file_component("adrc-v2.1"), "adrc-v2.1");
}

TEST(SafeFileComponent, DotsSlashesNulAndAbsolutePathsCannotEscape) {
  const std::string nul("a\0b", 3);
  for (const std::string& hostile :
       {std::string(".."), std::string("."), std::string("../../../escape"),
        std::string("/etc/passwd"), std::string("a/b"), std::string("a\\b"), nul, std::string(""),
        std::string(".hidden"), std::string("x/../../y"), std::string("caf\xc3\xa9"),
        std::string(300, 'a')}) {
    const std::string s = safe_file_component(hostile);
    ASSERT_FALSE(s.empty()) << hostile;
    EXPECT_EQ(s.find('/'), std::string::npos) << hostile;
    EXPECT_EQ(s.find('\0'), std::string::npos) << hostile;
    EXPECT_NE(s.front(), '.') << hostile;  // never "." or ".." or hidden
    EXPECT_LE(s.size(), 100u) << hostile;
    const std::filesystem::path p = std::filesystem::path("/out") / s;
    EXPECT_EQ(p.parent_path(), std::filesystem::path("/out")) << hostile;
    EXPECT_EQ(p.lexically_normal(), p) << hostile;
  }
  EXPECT_EQ(safe_file_component("../../../escape"), "_._.._.._escape");
  EXPECT_EQ(safe_file_component("/etc/passwd"), "_etc_passwd");
  EXPECT_EQ(safe_file_component(nul), "a_b");
}

TEST(PlanBench, HostileSuiteNamesGiveDistinctFoldersInsideOut) {
  usvsim::SuiteSpec suite;
  suite.repetitions = 1;
  suite.cases = {{"../../../escape", "calm.yaml"}, {"_._.._.._escape", "calm.yaml"}};
  suite.controllers = {{"/abs/ctrl", "adrc.yaml"}, {"_abs_ctrl", "pid.yaml"}};
  usvsim::BenchOptions opt;
  opt.out_dir = "/x/out";
  const auto runs = usvsim::plan_bench(suite, opt);
  ASSERT_EQ(runs.size(), 4u);
  for (size_t i = 0; i < runs.size(); ++i) {
    const auto rel = runs[i].run_dir.lexically_relative(opt.out_dir);
    EXPECT_FALSE(rel.empty());
    EXPECT_NE(rel.begin()->string(), "..") << runs[i].run_dir;
    EXPECT_EQ(runs[i].run_dir.lexically_normal(), runs[i].run_dir);
    for (size_t j = 0; j < i; ++j) EXPECT_NE(runs[i].run_dir, runs[j].run_dir);
  }
}

}  // namespace
