// What the loader and the CLI refuse or report, as a user meets it (docs/RELIABILITY.md): a
// capsized vessel ends its run as failed (run and bench), validate checks the path's clearance from
// the quays, `usvsim plugins` survives a library whose constructor crashes, the CLI range checks of
// render, verify and path, CSV escaping of case names in results.csv and summary.csv.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

using namespace usvsim_test;

// The V2500 with its CG moved `cg_y` m to starboard (an imposed heel: the hull floats listed),
// and an optional `capsize:` section.
fs::path listing_vessel(const fs::path& dir, double cg_y, const std::string& capsize) {
  std::string v = slurp(kSrc / "assets/vessels/v2500.yaml");
  const std::string cg = "cg: [-0.1659, 0.0, -0.05]";
  const auto at = v.find(cg);
  EXPECT_NE(at, std::string::npos) << "the V2500's cg line changed";
  v.replace(at, cg.size(), "cg: [-0.1659, " + std::to_string(cg_y) + ", -0.05]");
  if (!capsize.empty()) v += "\ncapsize: " + capsize + "\n";
  const fs::path f = dir / "listing.yaml";
  std::ofstream(f) << v;
  return f;
}

fs::path listing_scenario(const fs::path& dir, double cg_y, const std::string& capsize) {
  const fs::path vessel = listing_vessel(dir, cg_y, capsize);
  const fs::path f = dir / "listing_case.yaml";
  std::ofstream(f) << "base: " << (kSrc / "scenarios/paper/calm.yaml").string()
                   << "\nname: listing\nvessel: " << vessel.string() << "\n";
  return f;
}

// ---- capsize

// CG 0.3 m off the centreline: the V2500 floats at about 55 deg of heel. With a capsize limit
// of 45 deg that is a capsize; with the default 60 deg it is not (the limit decides, and the
// default does not flag a listing but upright boat).
TEST(Capsize, RunFailsWithTheReasonAndKeepsTelemetry) {
  const fs::path dir = tmp("capsize_run");
  const fs::path sc = listing_scenario(dir, 0.3, "{roll_deg: 45, time: 2}");
  const int rc = usvsim("run " + sc.string() + " --duration 20 --out " + (dir / "out").string(),
                        dir / "log.txt");
  const std::string log = slurp(dir / "log.txt");
  EXPECT_EQ(rc, 1) << log;
  EXPECT_THAT(log, HasSubstr("capsized: roll 5"));
  const auto j = nlohmann::json::parse(slurp(dir / "out/summary.json"));
  EXPECT_TRUE(j["failed"].get<bool>());
  EXPECT_FALSE(j["completed"].get<bool>());
  const std::string reason = j["failure_reason"].get<std::string>();
  EXPECT_THAT(reason, HasSubstr("capsized: roll "));
  EXPECT_THAT(reason, HasSubstr("(beyond 45 deg for 2.00 s)"));
  // It stopped at the capsize (2 s after the heel passed 45 deg), not at --duration.
  EXPECT_LT(j["sim_time_s"].get<double>(), 10.0);
  // Telemetry kept up to the failure, complete lines, the last row beyond the limit.
  const int rows = wellformed_rows(dir / "out/telemetry.csv");
  EXPECT_GE(rows, 20);
  const std::string tel = slurp(dir / "out/telemetry.csv");
  const auto last_start = tel.rfind('\n', tel.size() - 2) + 1;
  std::istringstream last(tel.substr(last_start));
  std::string field;
  for (int i = 0; i <= 4; ++i) std::getline(last, field, ',');  // t, x, y, z, roll
  EXPECT_GT(std::abs(std::stod(field)), 45.0 * 3.14159265358979 / 180.0) << field;
}

TEST(Capsize, DefaultLimitsDoNotFlagAListingBoat) {
  const fs::path dir = tmp("capsize_default");
  const fs::path sc = listing_scenario(dir, 0.3, "");
  const int rc = usvsim("run " + sc.string() + " --duration 8 --out " + (dir / "out").string(),
                        dir / "log.txt");
  const auto j = nlohmann::json::parse(slurp(dir / "out/summary.json"));
  EXPECT_FALSE(j["failed"].get<bool>()) << slurp(dir / "log.txt");
  EXPECT_EQ(rc, 0) << slurp(dir / "log.txt");
}

TEST(Capsize, BadLimitsAreConfigErrors) {
  const fs::path dir = tmp("capsize_bad");
  const fs::path sc = listing_scenario(dir, 0.0, "{roll_deg: 200}");
  EXPECT_EQ(usvsim("validate " + sc.string(), dir / "log.txt"), 2);
  EXPECT_THAT(slurp(dir / "log.txt"), HasSubstr("capsize.roll_deg: expected a number in (0, 180]"));
  listing_scenario(dir, 0.0, "{roll_deg: 60, tim: 2}");
  EXPECT_EQ(usvsim("validate " + sc.string(), dir / "log.txt"), 2);
  EXPECT_THAT(slurp(dir / "log.txt"), HasSubstr("unknown key 'capsize.tim'"));
}

// In bench the capsized run is a failed row with the reason, the others complete; case names
// with a comma and a quote are CSV-escaped in results.csv and summary.csv.
TEST(Capsize, BenchRecordsAFailedRowAndEscapesCaseNames) {
  const fs::path dir = tmp("capsize_bench");
  const fs::path sc = listing_scenario(dir, 0.3, "{roll_deg: 45, time: 2}");
  std::ofstream(dir / "suite.yaml")
      << "name: capsize\nrepetitions: 1\nseed: 1\ncases:\n"
      << "  - {name: 'calm, \"plain\"', scenario: " << (kSrc / "scenarios/paper/calm.yaml").string()
      << "}\n"
      << "  - {name: listing, scenario: " << sc.string() << "}\n"
      << "controllers:\n  - {name: adrc, file: "
      << (kSrc / "scenarios/paper/controllers/adrc.yaml").string() << "}\n";
  const int rc =
      usvsim("bench " + (dir / "suite.yaml").string() +
                 " --duration 12 --jobs 2 --no-figures --quiet --out " + (dir / "out").string(),
             dir / "log.txt");
  EXPECT_EQ(rc, 1) << slurp(dir / "log.txt");  // a run failed
  const std::string results = slurp(dir / "out/results.csv");
  std::istringstream in(results);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 2u) << results;
  // RFC 4180: the field quoted, its quotes doubled.
  EXPECT_EQ(rows[0].rfind("\"calm, \"\"plain\"\"\",adrc,0,", 0), 0u) << rows[0];
  EXPECT_THAT(rows[0], HasSubstr(",0,,runs/")) << rows[0];  // not failed, no reason
  EXPECT_EQ(rows[1].rfind("listing,adrc,0,", 0), 0u) << rows[1];
  EXPECT_THAT(rows[1], HasSubstr(",0,1,capsized: roll ")) << rows[1];
  const std::string summary = slurp(dir / "out/summary.csv");
  EXPECT_THAT(summary, HasSubstr("\n\"calm, \"\"plain\"\"\",adrc,")) << summary;
}

// ---- validate: clearance of the path from the quays (assets/maps/derde_haven.yaml)

fs::path waypoint_scenario(const fs::path& dir, const std::string& name,
                           const std::string& waypoints, const std::string& extra = "") {
  const fs::path f = dir / (name + ".yaml");
  std::ofstream(f) << "base: " << (kSrc / "scenarios/paper/calm.yaml").string()
                   << "\nname: " << name << "\nmission:\n  route: ~\n  waypoints:\n"
                   << waypoints << extra;
  return f;
}

TEST(QuayClearance, WaypointOnLandIsReportedAtTheWaypoint) {
  const fs::path dir = tmp("quay_land");
  // Waypoint 2 lies 10 m inside the north quay (x >= 150).
  const fs::path f = waypoint_scenario(dir, "land",
                                       "    - [30, 40]\n    - [30, 200]\n    - [160, 200]\n"
                                       "    - [100, 100]\n");
  EXPECT_EQ(usvsim("validate " + f.string(), dir / "log.txt"), 2);
  const std::string log = slurp(dir / "log.txt");
  EXPECT_THAT(log, HasSubstr(f.string() + ":8:7: error: mission.waypoints: waypoint 2 "
                                          "(160.00, 200.00) is on land: inside quay north_quay"));
  EXPECT_EQ(usvsim("run " + f.string() + " --out " + (dir / "o").string(), dir / "log2.txt"), 2);
  EXPECT_FALSE(fs::exists(dir / "o/telemetry.csv"));
}

TEST(QuayClearance, LegCrossingAQuayIsReportedWithItsCrossing) {
  const fs::path dir = tmp("quay_cross");
  // The leg along x = 140 from y = 300 to 420 runs through the north jetty (x 125..150,
  // y 395..405): the crossing is reported, where the path enters the jetty and how far along.
  const fs::path f = waypoint_scenario(dir, "cross",
                                       "    - [30, 40]\n    - [30, 300]\n    - [140, 300]\n"
                                       "    - [140, 420]\n");
  EXPECT_EQ(usvsim("validate " + f.string(), dir / "log.txt"), 2);
  const std::string log = slurp(dir / "log.txt");
  EXPECT_THAT(log, HasSubstr(f.string() + ":8:7: error: mission.waypoints: the path crosses "
                                          "quay north_jetty at (140.00, 395.00)"));
  EXPECT_THAT(log, HasSubstr("458.27 m along the path"));
  EXPECT_THAT(log, HasSubstr("on the leg from waypoint 2 (140.00, 300.00) to waypoint 3 "
                             "(140.00, 420.00)"));
  EXPECT_THAT(log, HasSubstr("must keep 2.50 m from every quay"));
  // With no clearance required the crossing itself is the first offending point.
  const fs::path g = waypoint_scenario(dir, "cross0",
                                       "    - [30, 40]\n    - [30, 300]\n    - [140, 300]\n"
                                       "    - [140, 420]\n",
                                       "  quay_clearance: 0\n");
  EXPECT_EQ(usvsim("validate " + g.string(), dir / "log.txt"), 2);
  EXPECT_THAT(slurp(dir / "log.txt"), HasSubstr("the path crosses quay north_jetty"));
}

// A quay thinner than any sampling step between two samples of the path (0.1 m, 0.03 m past a
// whole metre of the leg) and a clearance below half such a step are still a crossing.
TEST(QuayClearance, ALegThroughAThinQuayIsACrossing) {
  const fs::path dir = tmp("quay_thin");
  const fs::path map = dir / "thin_map.yaml";
  std::ofstream(map) << "name: thin\nquays:\n  - name: wall\n"
                        "    vertices: [[40.03, 100], [40.13, 100], [40.13, 200], [40.03, 200]]\n";
  const fs::path f = dir / "thin.yaml";
  std::ofstream(f) << "base: " << (kSrc / "scenarios/paper/calm.yaml").string()
                   << "\nname: thin\nmission:\n  map: " << map.string()
                   << "\n  route: ~\n  quay_clearance: 0.01\n  waypoints:\n    - [0, 150]\n"
                      "    - [80, 150]\n";
  EXPECT_EQ(usvsim("validate " + f.string(), dir / "log.txt"), 2);
  EXPECT_THAT(slurp(dir / "log.txt"),
              HasSubstr(f.string() + ":8:7: error: mission.waypoints: the path crosses quay "
                                     "wall at (40.03, 150.00)"));
}

// A start position on land (`initial` in the south quay of the Derde Haven) is refused at the
// key, by validate and run alike.
TEST(QuayClearance, StartOnLandIsRefusedAtInitial) {
  const fs::path dir = tmp("start_land");
  const fs::path f = dir / "land.yaml";
  std::ofstream(f) << "base: " << (kSrc / "scenarios/paper/calm.yaml").string()
                   << "\nname: land\ninitial: {x: -20, y: 100}\n";
  EXPECT_EQ(usvsim("validate " + f.string(), dir / "log.txt"), 2);
  EXPECT_THAT(slurp(dir / "log.txt"),
              HasSubstr(f.string() + ":3:14: error: initial: the start position (-20.00, 100.00) "
                                     "is on land: inside quay south_quay"));
  EXPECT_EQ(usvsim("run " + f.string() + " --out " + (dir / "o").string(), dir / "log2.txt"), 2);
  EXPECT_FALSE(fs::exists(dir / "o/telemetry.csv"));
  // In the water it runs (validate: ok).
  std::ofstream(f) << "base: " << (kSrc / "scenarios/paper/calm.yaml").string()
                   << "\nname: water\ninitial: {x: 20, y: 100}\n";
  EXPECT_EQ(usvsim("validate " + f.string(), dir / "log.txt"), 0) << slurp(dir / "log.txt");
}

TEST(QuayClearance, TheFilletedCornerIsChecked) {
  const fs::path dir = tmp("quay_corner");
  // Around the end of the north jetty (x 125..150, y 395..405): both legs keep 5 m from it and
  // waypoint 2 (120, 410) 7.07 m from its corner (125, 405), but the fillet cuts the corner
  // towards it: its midpoint lies R (sqrt 2 - 1) from the waypoint along the bisector, 7.07 -
  // 0.414 R from the jetty's corner: 0.86 m with R = 15 m (too close), 5.4 m with R = 4 m.
  const std::string wps = "    - [30, 300]\n    - [120, 300]\n    - [120, 410]\n    - [140, 410]\n";
  const fs::path f = waypoint_scenario(dir, "corner", wps, "  turning_radius: 15\n");
  EXPECT_EQ(usvsim("validate " + f.string(), dir / "log.txt"), 2);
  const std::string log = slurp(dir / "log.txt");
  EXPECT_THAT(log, HasSubstr("of quay north_jetty")) << log;
  EXPECT_THAT(log, HasSubstr("in the turn at waypoint 2 (120.00, 410.00)")) << log;
  EXPECT_THAT(log, HasSubstr(f.string() + ":8:7:")) << log;  // waypoint 2's line
  const fs::path g = waypoint_scenario(dir, "corner4", wps, "  turning_radius: 4\n");
  EXPECT_EQ(usvsim("validate " + g.string(), dir / "log.txt"), 0) << slurp(dir / "log.txt");
}

TEST(QuayClearance, MapRouteIsReportedAtTheRouteKey) {
  const fs::path dir = tmp("quay_route");
  const fs::path f = dir / "route.yaml";
  std::ofstream(f) << "base: " << (kSrc / "scenarios/paper/calm.yaml").string()
                   << "\nname: route\nmission:\n  quay_clearance: 40\n";
  EXPECT_EQ(usvsim("validate " + f.string(), dir / "log.txt"), 2);
  const std::string log = slurp(dir / "log.txt");
  // The paper route keeps 25 m: it is the base file's `route: paper` that is reported.
  EXPECT_THAT(log, HasSubstr("base.yaml:"));
  EXPECT_THAT(log, HasSubstr("mission.route 'paper': the path comes within 25.00 m of quay"));
  EXPECT_THAT(log, HasSubstr("derde_haven.yaml:"));  // the waypoint's line in the map
}

// `usvsim path` resolves the mission with the same code as compile() (mission.hpp): the same
// clearance problem, but as a warning, with the path still printed (so the user sees where).
TEST(QuayClearance, PathShowsTheSameProblemAsAWarning) {
  const fs::path dir = tmp("quay_path");
  const std::string wps = "    - [30, 300]\n    - [120, 300]\n    - [120, 410]\n    - [140, 410]\n";
  const fs::path f = waypoint_scenario(dir, "corner", wps, "  turning_radius: 15\n");
  EXPECT_EQ(usvsim("validate " + f.string(), dir / "validate.txt"), 2);
  EXPECT_EQ(usvsim("path " + f.string(), dir / "path.txt"), 0) << slurp(dir / "path.txt");
  const std::string log = slurp(dir / "path.txt");
  EXPECT_THAT(log, HasSubstr("usvsim path: warning: " + f.string() +
                             ":8:7: error: "
                             "mission.waypoints: the path comes within"));
  EXPECT_THAT(log, HasSubstr("in the turn at waypoint 2 (120.00, 410.00)"));
  EXPECT_THAT(log, HasSubstr("\"kind\": \"route\""));
  // --radius overrides the scenario's radius exactly as in the run: 4 m clears the jetty.
  EXPECT_EQ(usvsim("path " + f.string() + " --radius 4", dir / "path4.txt"), 0);
  EXPECT_THAT(slurp(dir / "path4.txt"), Not(HasSubstr("usvsim path: warning")));
}

TEST(QuayClearance, EveryShippedScenarioValidates) {
  const fs::path dir = tmp("quay_shipped");
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(kSrc / "scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    // Controller fragments are overlays for suites, not scenarios.
    if (e.path().parent_path().filename() == "controllers") continue;
    EXPECT_EQ(usvsim("validate " + e.path().string(), dir / "log.txt"), 0)
        << e.path() << "\n"
        << slurp(dir / "log.txt");
    ++n;
  }
  EXPECT_GE(n, 10);
}

// ---- usvsim plugins with a library whose constructor crashes (tests/plugins/faulty_plugin.c)

TEST(PluginsListing, CrashingConstructorFailsOnlyItsEntry) {
  const fs::path dir = tmp("plugins");
  const int rc = usvsim("plugins", dir / "log.txt");
  const std::string log = slurp(dir / "log.txt");
  EXPECT_EQ(rc, 0) << log;
  EXPECT_THAT(log, HasSubstr("faulty_ctor"));
  EXPECT_THAT(log, HasSubstr("usvsim_controller_faulty_ctor.so' crashed while loading: SIGSEGV "
                             "in dlopen"));
  // The listing went on past it: plugins after it (by name) are listed, and the footer.
  EXPECT_THAT(log, HasSubstr("faulty_segv"));
  EXPECT_THAT(log, HasSubstr("host controller ABI"));
  EXPECT_THAT(log, HasSubstr("adrc "));
}

// ---- CLI range checks of render, verify and path: the messages of run and bench

TEST(CliRanges, RenderVerifyPathRefuseBadValues) {
  const fs::path dir = tmp("cli");
  const std::string sc = (kSrc / "scenarios/paper/calm.yaml").string();
  const std::string zz = (kSrc / "scenarios/manoeuvres/zigzag.yaml").string();
  struct Case {
    std::string args, message;
  };
  std::vector<Case> cases = {
      {"run " + sc + " --seed 18446744073709551616 --out " + (dir / "o").string(),
       "--seed: must be an integer in [0, 9223372036854775807] (got '18446744073709551616')"},
      {"run " + sc + " --seed 1e23 --out " + (dir / "o").string(),
       "--seed: must be an integer in [0, 9223372036854775807] (got '1e23')"},
      {"run " + sc + " --seed 0x10 --out " + (dir / "o").string(), "--seed: must be an integer"},
      {"verify " + zz + " --out ''", "verify: --out must not be empty"},
      {"path --from 0,0,0 --to 10,0,0 --radius inf", "path: --radius must be a finite number"},
      {"path --from 0,0,0 --to 10,0,0 --radius -1", "path: --radius must be a finite number"},
      {"path --from 0,0,0 --to 10,0,0 --radius 3 --speed nan",
       "path: --speed must be a finite number of m/s > 0"},
      {"path --from 0,0,0 --to 10,0,0 --radius 3 --speed inf",
       "path: --speed must be a finite number of m/s > 0"},
      {"path --from 0,0 --to 10,0,0 --radius 3", "path: --from: expected X,Y,PSI_DEG"},
      {"path " + sc + " -o ''", "path: --output must not be empty"},
      {"path " + sc + " --plot ''", "path: --plot must not be empty"},
  };
  usvsim("--help", dir / "help.txt");
  if (slurp(dir / "help.txt").find("render") != std::string::npos) {
    const std::vector<Case> render = {
        {"render " + sc + " --duration inf",
         "render: --duration must be a finite number of "
         "seconds in (0, 86400] (got inf)"},
        {"render " + sc + " --duration -1", "render: --duration must be a finite number"},
        {"render " + sc + " --start nan",
         "render: --start must be a finite number of seconds >= 0"},
        {"render " + sc + " --fps 0", "render: --fps must be a finite number in [1, 240]"},
        {"render " + sc + " --msaa 99", "render: --msaa must be an integer in [0, 16]"},
        {"render " + sc + " --top-span inf", "render: --top-span must be a finite number of m > 0"},
        {"render " + sc + " --seed -1", "--seed: must be an integer in [0, 9223372036854775807]"},
        {"render " + sc + " --out ''", "render: --out must not be empty"},
        {"render " + sc + " --frames ''", "render: --frames must not be empty"},
        {"render " + sc + " --duration 1e18",
         "render: --duration must be a finite number of seconds in (0, 86400] (got 1e+18)"},
        {"render " + sc + " --start 86000 --duration 1000",
         "render: --start + --duration must be at most 86400 s (got 87000 s)"},
        {"render " + sc + " --start 100000", "render: --start 100000 s is not before the end"},
        {"render " + sc + " --seed 1e23", "--seed: must be an integer in"},
    };
    cases.insert(cases.end(), render.begin(), render.end());
  }
  for (const auto& c : cases) {
    EXPECT_EQ(usvsim(c.args, dir / "log.txt"), 2) << c.args;
    EXPECT_THAT(slurp(dir / "log.txt"), HasSubstr(c.message)) << c.args;
  }
  // The same wording as run's own check.
  usvsim("run " + sc + " --duration inf --out " + (dir / "o").string(), dir / "log.txt");
  EXPECT_THAT(
      slurp(dir / "log.txt"),
      HasSubstr("run: --duration must be a finite number of seconds in (0, 86400] (got inf)"));
  EXPECT_FALSE(fs::exists(dir / "o"));
}

}  // namespace

// One exit-code convention for every command: 0 ok (and --help), 2 for bad input, whether the
// scenario is bad or the command line is (CLI11's own parse-error codes, 105/106/109, are
// mapped to 2), 1 only for a run that failed or an output that could not be written.
TEST(ExitCodes, CommandLineErrorsAreBadInputInEveryCommand) {
  const auto dir = tmp("exit_codes");
  const auto log = dir / "log.txt";
  const std::string calm = (kSrc / "scenarios/paper/calm.yaml").string();
  const std::string suite = (kSrc / "scenarios/paper/suite.yaml").string();
  EXPECT_EQ(usvsim("--help", log), 0);
  EXPECT_EQ(usvsim("run --help", log), 0);
  for (const std::string& args : std::vector<std::string>{
           "no-such-command", "run", "run " + calm + " --no-such-option",
           "run " + calm + " --duration abc", "validate", "bench " + suite + " --shards abc",
           "bench " + suite + " --jobs x", "render " + calm + " --fps abc",
           "render " + calm + " --overlay fancy", "verify --no-such-option",
           "path " + calm + " --no-such-option", "plugins --bogus"})
    EXPECT_EQ(usvsim(args, log), 2) << args << "\n" << slurp(log);
}

namespace {

// `usvsim ARGS` with standard output to `out` (a file or /dev/full) and standard error to `log`.
int usvsim_stdout_to(const std::string& args, const std::string& out, const fs::path& log) {
  const std::string cmd = "USVSIM_PLUGIN_PATH=" + plugin_path() + " " +
                          (kBin / "bin/usvsim").string() + " " + args + " > " + out + " 2> " +
                          log.string();
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

}  // namespace

// An output that cannot be written is an error in every command: a message naming the file (or
// standard output) and exit status 1, the code of a failed run and of every output error.
TEST(ExitCodes, StandardOutputWriteErrorsFailEveryCommand) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  const auto dir = tmp("stdout_full");
  const auto log = dir / "log.txt";
  const std::string calm = (kSrc / "scenarios/paper/calm.yaml").string();
  for (const std::string& args : std::vector<std::string>{
           "validate " + calm, "plugins", "plugins --search-path", "plugins --config pid",
           "path " + calm, "run " + calm + " --duration 1 --out " + (dir / "run").string(),
           "--help", "run --help"}) {
    EXPECT_EQ(usvsim_stdout_to(args, "/dev/null", log), 0) << args << "\n" << slurp(log);
    EXPECT_EQ(usvsim_stdout_to(args, "/dev/full", log), 1) << args << "\n" << slurp(log);
    EXPECT_THAT(slurp(log), HasSubstr("cannot write standard output: No space left on device"))
        << args;
  }
}

TEST(ExitCodes, OutputFileWriteErrorsFailVerifyAndPath) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  const auto dir = tmp("file_full");
  const auto log = dir / "log.txt";
  const fs::path sc = dir / "spin.yaml";
  std::ofstream(sc) << "base: " << (kSrc / "scenarios/manoeuvres/spin.yaml").string()
                    << "\nsimulation: {duration: 3}\n";
  const fs::path out = dir / "verify";
  EXPECT_EQ(usvsim("verify " + sc.string() + " --out " + out.string(), log), 0) << slurp(log);
  for (const char* file : {"verify.json", "verify_tracks.csv"}) {
    fs::remove_all(out);
    fs::create_directories(out);
    fs::create_symlink("/dev/full", out / file);
    EXPECT_EQ(usvsim("verify " + sc.string() + " --out " + out.string(), log), 1) << file;
    EXPECT_THAT(slurp(log), HasSubstr("cannot write " + (out / file).string())) << slurp(log);
  }
  const std::string calm = (kSrc / "scenarios/paper/calm.yaml").string();
  EXPECT_EQ(usvsim("path " + calm + " --output /dev/full", log), 1);
  EXPECT_THAT(slurp(log), HasSubstr("cannot write /dev/full: No space left on device"));
  // A regular file that cannot be completed keeps its previous content (temporary file and
  // rename): here a folder where the file should be is refused and nothing is left behind.
  fs::create_directories(dir / "p/taken.json");
  EXPECT_EQ(usvsim("path " + calm + " --output " + (dir / "p/taken.json").string(), log), 1);
  EXPECT_THAT(slurp(log), HasSubstr("cannot write " + (dir / "p/taken.json").string()));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "p"), fs::directory_iterator{}), 1);
}

// A controller config the plugin refuses is bad input in `run` as in `validate`: exit 2 and the
// same diagnostic at the scenario's position, before any output is written.
TEST(ExitCodes, APluginConfigThePluginRefusesIsBadInputInRun) {
  const auto dir = tmp("plugin_config");
  const auto log = dir / "log.txt";
  for (const std::string& controller :
       {std::string("controller:\n  plugin: adrc\n  config:\n    heading: {wox: 3}\n"),
        std::string("controller: {plugin: test_create_fails}\n"),
        std::string("controller: {plugin: no_such_plugin}\n")}) {
    const fs::path f = dir / "s.yaml";
    std::ofstream(f) << "base: " << (kSrc / "scenarios/paper/calm.yaml").string() << "\n"
                     << controller;
    EXPECT_EQ(usvsim("validate " + f.string(), log), 2) << slurp(log);
    std::string diagnostic = slurp(log);
    diagnostic = diagnostic.substr(0, diagnostic.find('\n'));
    fs::remove_all(dir / "out");
    EXPECT_EQ(usvsim("run " + f.string() + " --duration 2 --out " + (dir / "out").string(), log), 2)
        << controller << slurp(log);
    EXPECT_THAT(slurp(log), HasSubstr(diagnostic)) << controller;
    EXPECT_FALSE(fs::exists(dir / "out/summary.json")) << controller;
  }
}
