// Nothing is written outside --out, whatever the names in the suite (.., absolute paths,
// slashes, NUL); bad CLI values are refused with exit 2. Drives the CLI.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/cli.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

using namespace usvsim_test;

TEST(OutputPaths, BenchWithHostileNamesWritesOnlyInsideOut) {
  // dir/a/b/c/out is --out; case "../../../escape" would land in dir/a/b/escape, and the
  // controller named by an absolute path in that path itself, were the names not reduced.
  const fs::path dir = tmp("hostile");
  const fs::path out = dir / "a/b/c/out";
  fs::create_directories(out.parent_path());
  std::ofstream(dir / "suite.yaml")
      << "name: hostile\nrepetitions: 1\nseed: 1\ncases:\n"
      << "  - {name: ../../../escape, scenario: " << (kSrc / "scenarios/paper/calm.yaml").string()
      << "}\n  - {name: \"sl/ash/..\", scenario: " << (kSrc / "scenarios/paper/calm.yaml").string()
      << "}\ncontrollers:\n  - {name: " << (dir / "abs").string()
      << ", file: " << (kSrc / "scenarios/paper/controllers/adrc.yaml").string() << "}\n";
  const int rc = usvsim("bench " + (dir / "suite.yaml").string() +
                            " --duration 1 --no-figures -q --out " + out.string(),
                        dir / "log.txt");
  ASSERT_EQ(rc, 0) << slurp(dir / "log.txt");
  // Everything that exists under dir: the suite, the log, and a/b/c/out/...
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const fs::path rel = e.path().lexically_relative(dir);
    const std::string r = rel.string();
    const bool ok = r == "suite.yaml" || r == "log.txt" || r == "a" || r == "a/b" || r == "a/b/c" ||
                    r.rfind("a/b/c/out", 0) == 0;
    EXPECT_TRUE(ok) << "written outside --out: " << e.path();
  }
  EXPECT_FALSE(fs::exists(dir / "abs"));
  EXPECT_FALSE(fs::exists(dir / "a/b/escape"));
  // A NUL in a name (a YAML escape) is refused with its position, before anything is written
  // (it is not sanitised: names must be valid UTF-8 text).
  std::ofstream(dir / "nul.yaml") << "name: nul\nrepetitions: 1\ncases:\n"
                                  << "  - {name: \"nul\\0byte/..\", scenario: "
                                  << (kSrc / "scenarios/paper/calm.yaml").string()
                                  << "}\ncontrollers:\n  - {name: adrc, file: "
                                  << (kSrc / "scenarios/paper/controllers/adrc.yaml").string()
                                  << "}\n";
  EXPECT_EQ(usvsim("bench " + (dir / "nul.yaml").string() + " --no-figures -q --out " +
                       (dir / "nul_out").string(),
                   dir / "nul_log.txt"),
            2);
  EXPECT_THAT(slurp(dir / "nul_log.txt"),
              HasSubstr("nul.yaml:4:12: error: cases[0].name: expected a text string, got control "
                        "character 0x00"));
  EXPECT_FALSE(fs::exists(dir / "nul_out"));
  EXPECT_TRUE(fs::exists(out / "results.csv"));
  int runs = 0;
  for (const auto& e : fs::recursive_directory_iterator(out / "runs")) {
    if (e.path().filename() == "telemetry.csv") ++runs;
  }
  EXPECT_EQ(runs, 2);
}

TEST(OutputPaths, EmptyOutAndBadCliValuesAreRefused) {
  const fs::path dir = tmp("cli");
  const std::string sc = (kSrc / "scenarios/paper/calm.yaml").string();
  const std::string ctrl = (kSrc / "scenarios/paper/controllers/adrc.yaml").string();
  const std::string suite = (kSrc / "scenarios/paper/suite.yaml").string();
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"run " + sc + " --out ''", "--out must not be empty"},
      {"run " + sc + " --duration inf --out " + (dir / "o").string(),
       "--duration must be a finite"},
      {"run " + sc + " --duration nan --out " + (dir / "o").string(),
       "--duration must be a finite"},
      {"run " + sc + " --duration -5 --out " + (dir / "o").string(), "--duration must be a finite"},
      {"run " + sc + " --duration 0 --out " + (dir / "o").string(), "--duration must be a finite"},
      {"run " + sc + " --seed -1 --out " + (dir / "o").string(),
       "--seed: must be an integer in [0, 9223372036854775807]"},
      {"bench " + suite + " --out ''", "--out must not be empty"},
      {"bench " + suite + " --repeats 0 --out " + (dir / "b").string(),
       "--repeats must be an integer in [1, 100000]"},
      {"bench " + suite + " --duration inf --out " + (dir / "b").string(),
       "--duration must be a finite"},
      {"bench " + suite + " --timeout -1 --out " + (dir / "b").string(),
       "--timeout must be a finite"},
  };
  (void)ctrl;
  for (const auto& c : cases) {
    EXPECT_EQ(usvsim(c.args, dir / "log.txt"), 2) << c.args;
    EXPECT_THAT(slurp(dir / "log.txt"), HasSubstr(c.message)) << c.args;
  }
  EXPECT_FALSE(fs::exists(dir / "o"));
  EXPECT_FALSE(fs::exists(dir / "b"));
}

}  // namespace
