// The paper's sea-state-4 waves case in closed loop, both controllers, seeds 1-10: no capsize
// (docs/studies/capsize.md). Label regression: 20 full-route runs, about 25 s of CPU.
//
// With the Morison added-mass part at the section centroids and the vertical-plane Kirchhoff
// moments in (docs/studies/capsize.md) this case capsized in 2 of 50 runs (seeds 1-25) and in
// 12 of 200 in the 100-repetition Monte Carlo, some in open water in the first minute; with the
// hull model as it is, 0 of 50. The check is statistical: at a rate of about 4-6 % a run, 20 runs
// show at least one capsize with a probability of 56-71 %. So it catches such a roll error more
// often than not, and a systematic one (every run on its side) always. That variant of the
// model fails it: ADRC seed 9 capsizes in open water at t = 44 s.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "support/cli.hpp"

namespace {

using namespace usvsim_test;

TEST(ClosedLoopCapsize, PaperWavesCaseNeverCapsizesOverTenSeeds) {
  const std::filesystem::path dir = tmp("closed_loop_capsize");
  const int rc = usvsim("bench " + (kSrc / "scenarios/studies/capsize/suite.yaml").string() +
                            " --filter 'waves/*' --repeats 10 --jobs 2 --no-figures"
                            " --no-telemetry --quiet --out " +
                            (dir / "out").string(),
                        dir / "log.txt");
  const std::string results = slurp(dir / "out/results.csv");
  std::istringstream in(results);
  std::string line;
  std::getline(in, line);  // header
  int rows = 0, capsized = 0;
  while (std::getline(in, line)) {
    ++rows;
    if (line.find("capsized: ") != std::string::npos) {
      ++capsized;
      ADD_FAILURE() << line;
    }
  }
  EXPECT_EQ(rows, 20) << slurp(dir / "log.txt");
  EXPECT_EQ(capsized, 0);
  // bench exits 1 when a run fails (a capsize or a timeout); none should.
  EXPECT_EQ(rc, 0) << slurp(dir / "log.txt");
}

}  // namespace
