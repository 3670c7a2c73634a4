// The telemetry CSV writer (usvsim/telemetry.hpp): the header, the 9-significant-digit rows, a
// file that always ends on a line boundary, the shared spool a supervisor recovers rows from,
// checked I/O, rows that do not allocate, and write_file_checked's replace-by-rename.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <memory>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/alloc_counter.hpp"
#include "support/cli.hpp"
#include "usvsim/telemetry.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using usvsim::TelemetryWriter;
using usvsim_test::slurp;

namespace {

fs::path here(const std::string& name) {
  return usvsim_test::tmp(::testing::UnitTest::GetInstance()->current_test_info()->name()) / name;
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::vector<double> fields_of(const std::string& line) {
  std::vector<double> out;
  std::istringstream in(line);
  std::string f;
  while (std::getline(in, f, ',')) out.push_back(std::strtod(f.c_str(), nullptr));
  return out;
}

TEST(CsvField, QuotesOnlyWhatNeedsQuoting) {
  EXPECT_EQ(usvsim::csv_field("x[m]"), "x[m]");
  EXPECT_EQ(usvsim::csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(usvsim::csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(usvsim::csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(usvsim::csv_field(""), "");
}

TEST(TelemetryWriter, HeaderThenOneLinePerRow) {
  const fs::path f = here("t.csv");
  TelemetryWriter w;
  w.open(f, {"t[s]", "x[m]", "odd,name"});
  EXPECT_TRUE(w.is_open());
  EXPECT_EQ(w.columns(), 3U);
  const double r1[] = {0.0, 1.5, -2.0};
  const double r2[] = {0.05, -0.0, 1e-300};
  w.row(r1);
  w.row(r2);
  w.close();
  EXPECT_FALSE(w.is_open());
  const auto lines = lines_of(slurp(f));
  ASSERT_EQ(lines.size(), 3U);
  EXPECT_EQ(lines[0], "t[s],x[m],\"odd,name\"");
  EXPECT_EQ(lines[1], "0,1.5,-2");
  EXPECT_EQ(lines[2], "0.05,0,1e-300");  // negative zero is written as 0
}

TEST(TelemetryWriter, ValuesRoundTripToNineSignificantDigits) {
  // %.9g keeps 9 significant digits: the text is within half a unit of the 9th digit, a
  // relative error of at most 5e-9 of the value (plus the last bit of strtod's rounding).
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> expo(-30, 30);
  constexpr size_t kCols = 16;
  constexpr size_t kRows = 500;
  std::vector<double> all;
  const fs::path f = here("t.csv");
  TelemetryWriter w;
  w.open(f, std::vector<std::string>(kCols, "v"));
  for (size_t r = 0; r < kRows; ++r) {
    double row[kCols];
    for (double& v : row) v = mant(rng) * std::pow(10.0, expo(rng));
    all.insert(all.end(), row, row + kCols);
    w.row(row);
  }
  w.close();
  const auto lines = lines_of(slurp(f));
  ASSERT_EQ(lines.size(), kRows + 1U);
  size_t k = 0;
  for (size_t r = 1; r <= kRows; ++r) {
    const auto v = fields_of(lines[r]);
    ASSERT_EQ(v.size(), kCols) << lines[r];
    for (const double x : v) {
      const double want = all[k++];
      EXPECT_LE(std::abs(x - want), 5e-9 * std::abs(want) * (1.0 + 1e-12)) << want;
    }
  }
}

TEST(TelemetryWriter, TheFileAlwaysEndsOnALineBoundary) {
  // Far more rows than the 64 KiB buffer holds: the writer flushes whole lines only, so the
  // file on disk ends with '\n' at every moment, not only after close().
  const fs::path f = here("t.csv");
  TelemetryWriter w;
  w.open(f, std::vector<std::string>(8, "v"));
  const double row[] = {1.0 / 3.0, 2.0 / 3.0, -1.0 / 7.0, 1e5 / 3.0, 3.14159, 2.71828, -1e-7, 42.0};
  int checked = 0;
  for (int r = 0; r < 20000; ++r) {
    w.row(row);
    if (r % 997 == 0) {
      const std::string s = slurp(f);
      ASSERT_FALSE(s.empty());
      EXPECT_EQ(s.back(), '\n') << "after row " << r;
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
  // Some rows reached the disk before close: the buffer flushed on its own.
  EXPECT_GT(lines_of(slurp(f)).size(), 1000U);
  w.close();
  EXPECT_EQ(usvsim_test::wellformed_rows(f), 20000);
}

// A writer in a child process with the shared spool: whatever kills the child (here SIGKILL,
// which no handler sees), its rows are in the spool and the parent puts them into the file.
TEST(TelemetrySpool, TheSupervisorWritesTheRowsOfAKilledWriter) {
  const fs::path f = here("t.csv");
  void* mem = mmap(nullptr, sizeof(usvsim::TelemetrySpool), PROT_READ | PROT_WRITE,
                   MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(mem, MAP_FAILED);
  auto* spool = static_cast<usvsim::TelemetrySpool*>(mem);
  std::memset(mem, 0, sizeof(usvsim::TelemetrySpool));
  // 3000 rows of 26 bytes: the spool flushes once (64 KiB) and holds the rest.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    usvsim::set_telemetry_spool(spool);
    TelemetryWriter w;
    w.open(f, {"i", "x"});
    for (int i = 0; i < 3000; ++i) {
      const double row[] = {static_cast<double>(i), 0.125};
      w.row(row);
    }
    kill(getpid(), SIGKILL);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  const auto before = lines_of(slurp(f)).size();
  EXPECT_LT(before, 3001U);  // some rows were only in the spool
  EXPECT_TRUE(usvsim::recover_telemetry(*spool, f));
  EXPECT_EQ(usvsim_test::wellformed_rows(f), 3000);
  const auto lines = lines_of(slurp(f));
  EXPECT_EQ(lines.back(), "2999,0.125");
  EXPECT_FALSE(usvsim::recover_telemetry(*spool, f));  // recovered once: the spool is free
  munmap(mem, sizeof(usvsim::TelemetrySpool));
}

// A writer whose descriptor was closed under it (as by a plugin): the flush fails naming the
// reason and keeps the rows in the spool; it does not write into whatever file took the number.
TEST(TelemetrySpool, AClosedDescriptorKeepsTheRowsForTheSupervisor) {
  const fs::path f = here("t.csv");
  const fs::path other = here("other.txt");
  auto spool = std::make_unique<usvsim::TelemetrySpool>();
  usvsim::set_telemetry_spool(spool.get());
  {
    TelemetryWriter w;
    w.open(f, {"a", "b"});
    const double row[] = {1.0, 2.0};
    for (int i = 0; i < 5; ++i) w.row(row);
    // Close the writer's descriptor and open another file, which gets the same number.
    int closed = -1;
    for (const auto& e : fs::directory_iterator("/proc/self/fd")) {
      std::error_code ec;
      if (fs::read_symlink(e.path(), ec) == fs::absolute(f))
        closed = std::stoi(e.path().filename());
    }
    ASSERT_GE(closed, 0);
    ::close(closed);
    const int fd = ::open(other.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ASSERT_EQ(fd, closed);
    try {
      w.close();
      ADD_FAILURE() << "close succeeded";
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), HasSubstr("closed the host's descriptors"));
      EXPECT_THAT(e.what(), HasSubstr(f.string()));
    }
    ::close(fd);
  }
  usvsim::set_telemetry_spool(nullptr);
  EXPECT_EQ(slurp(other), "");
  EXPECT_EQ(spool->lost_descriptor, 1);
  EXPECT_TRUE(usvsim::recover_telemetry(*spool, f));
  EXPECT_EQ(usvsim_test::wellformed_rows(f), 5);
}

TEST(TelemetryWriter, RowsDoNotAllocate) {
  const fs::path f = here("t.csv");
  TelemetryWriter w;
  w.open(f, std::vector<std::string>(40, "v"));
  std::vector<double> row(40, -1.234567891e-5);
  const long before = g_allocs.load();
  for (int r = 0; r < 5000; ++r) w.row(row.data());  // crosses several buffer flushes
  EXPECT_EQ(g_allocs.load() - before, 0);
  w.close();
}

TEST(TelemetryWriter, OpeningInAMissingFolderNamesTheFile) {
  TelemetryWriter w;
  const fs::path f = here("no/such/folder/t.csv");
  try {
    w.open(f, {"a"});
    ADD_FAILURE() << "open succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(f.string()));
    EXPECT_THAT(e.what(), HasSubstr("errno"));
  }
  EXPECT_FALSE(w.is_open());
}

TEST(TelemetryWriter, AFullDiskIsAnErrorNamingTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  TelemetryWriter w;
  // The header is written at open: /dev/full refuses it with ENOSPC.
  EXPECT_THROW(
      {
        try {
          w.open("/dev/full", {"a", "b"});
        } catch (const std::runtime_error& e) {
          EXPECT_THAT(e.what(), HasSubstr("/dev/full"));
          throw;
        }
      },
      std::runtime_error);
  EXPECT_THROW(usvsim::write_file_checked("/dev/full", "x"), std::runtime_error);
  EXPECT_THROW(usvsim::write_file_checked("", "x"), std::runtime_error);
}

TEST(WriteFileChecked, WritesAndTruncates) {
  const fs::path f = here("s.json");
  usvsim::write_file_checked(f, "a long first text");
  usvsim::write_file_checked(f, "short");
  EXPECT_EQ(slurp(f), "short");
}

// The files in `dir` (names only).
std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// A write that fails part-way (a full disk; here the file size limit, RLIMIT_FSIZE, which fails
// the write with EFBIG the same way at the same place) leaves the previous file whole, or no
// file, and no temporary file. In a child process, so that the limit stays there.
TEST(WriteFileChecked, AFailedWriteNeverLeavesATruncatedFile) {
  const fs::path dir = here("");
  const fs::path old_file = dir / "summary.json";
  const fs::path new_file = dir / "verify.json";
  usvsim::write_file_checked(old_file, "{\"previous\": true}\n");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit lim{4096, 4096};
    if (setrlimit(RLIMIT_FSIZE, &lim) != 0) _exit(10);
    const std::string big(100000, 'x');
    int failures = 0;
    for (const fs::path& f : {old_file, new_file}) {
      try {
        usvsim::write_file_checked(f, big);
      } catch (const std::runtime_error& e) {
        if (std::string(e.what()).find("cannot write " + f.string()) != std::string::npos) {
          ++failures;
        }
      }
    }
    _exit(failures == 2 ? 0 : 11);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10: setrlimit failed, 11: a write did not fail";
  EXPECT_EQ(slurp(old_file), "{\"previous\": true}\n");
  EXPECT_FALSE(fs::exists(new_file));
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"summary.json"});
}

// A symbolic link (as to /dev/stdout or /dev/full) is written through: the link stays.
TEST(WriteFileChecked, ALinkIsWrittenThrough) {
  const fs::path dir = here("");
  usvsim::write_file_checked(dir / "target.json", "old");
  fs::create_symlink(dir / "target.json", dir / "link.json");
  usvsim::write_file_checked(dir / "link.json", "new");
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_EQ(slurp(dir / "target.json"), "new");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"link.json", "target.json"}));
}

}  // namespace
