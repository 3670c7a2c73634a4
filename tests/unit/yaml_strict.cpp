// Strict YAML reading: duplicate keys and extra documents are errors with both lines;
// non-regular files (FIFO, /dev/zero) and oversized files are refused without hanging.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/scenario_files.hpp"
#include "usvsim/scenario.hpp"
#include "usvsim/yaml_reader.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

const fs::path kSrc = USVSIM_SOURCE_DIR;

using usvsim_test::first_error;
using usvsim_test::write;

const std::string kBase = "base: " + (kSrc / "scenarios/paper/calm.yaml").string() + "\n";

TEST(YamlStrict, DuplicateTopLevelKeyNamesBothLines) {
  const auto f = write("dup.yaml", kBase + "name: a\nseed: 3\nname: b\n");
  EXPECT_EQ(first_error(f),
            f.string() + ":4:1: error: duplicate key 'name' (first given at line 2)");
}

TEST(YamlStrict, DuplicateNestedKeyInFlowMap) {
  const auto f = write("dup2.yaml", kBase + "environment:\n  current: {speed: 0.1, speed: 0.2}\n");
  EXPECT_THAT(first_error(f), HasSubstr("dup2.yaml:3:25: error: duplicate key 'speed' (first given "
                                        "at line 3)"));
}

TEST(YamlStrict, SecondDocumentIsAnError) {
  const auto f = write("two.yaml", kBase + "name: a\n---\nname: b\n");
  EXPECT_THAT(first_error(f), HasSubstr("two.yaml:4:1: error: a second YAML document"));
  EXPECT_THAT(first_error(f), HasSubstr("the first starts at line 1"));
}

TEST(YamlStrict, NonRegularFilesAreRefused) {
  EXPECT_THAT(first_error("/dev/zero"), HasSubstr("/dev/zero: error: not a regular file"));
  const fs::path fifo = fs::path(USVSIM_TEST_TMP) / "fifo.yaml";
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(first_error(fifo), HasSubstr("not a regular file"));  // returns: no hang
}

TEST(YamlStrict, OversizedFileIsRefused) {
  const auto f = write("big.yaml", kBase + "# " + std::string(5u << 20, 'x') + "\n");
  EXPECT_THAT(first_error(f), HasSubstr("file too large"));
}

TEST(MissionOverlay, WaypointsOverABaseRouteNeedRouteNull) {
  const auto bad = write("wp_bad.yaml", kBase + "mission: {waypoints: [[0, 0], [50, 0]]}\n");
  EXPECT_THAT(first_error(bad),
              HasSubstr("the base scenario sets route 'paper'; write `route: ~`"));
  const auto good =
      write("wp_good.yaml", kBase + "mission: {route: ~, waypoints: [[0, 0], [50, 0]]}\n");
  const auto spec = usvsim::load_scenario(good);
  ASSERT_TRUE(spec.mission.has_value());
  EXPECT_TRUE(spec.mission->route.empty());
  ASSERT_EQ(spec.mission->waypoints.size(), 2u);
  EXPECT_EQ(spec.mission->waypoints[1].x(), 50.0);
}

// Reproducers found by tests/fuzz (also in tests/fuzz/corpus): yaml-cpp's InvalidNode
// escaped instead of a ConfigError with the file's name.
TEST(YamlStrict, SuiteWithoutListsIsAConfigError) {
  for (const char* text : {"", "name: x\ncases:\n  - {name: a, scenario: calm.yaml}\n"}) {
    const auto f = write("suite_bad.yaml", text);
    try {
      (void)usvsim::load_suite(f);
      ADD_FAILURE() << "no error for: " << text;
    } catch (const usvsim::ConfigError& e) {
      EXPECT_THAT(e.diagnostics().front().str(), HasSubstr("suite_bad.yaml"));
      EXPECT_THAT(e.diagnostics().back().str(), HasSubstr("missing required key"));
    }
  }
}

TEST(YamlStrict, ThrustCommandWithoutThrustIsAConfigError) {
  const auto f = write("nothrust.yaml",
                       "base: " + (kSrc / "scenarios/manoeuvres/zigzag.yaml").string() +
                           "\nthrust_program:\n  commands:\n    - {t: 0, thruzt: [1, 1, 0]}\n");
  EXPECT_THAT(first_error(f), HasSubstr("nothrust.yaml:4:"));
  EXPECT_THAT(first_error(f), HasSubstr("missing required key 'thrust'"));
}

TEST(YamlStrict, NulAndControlCharactersAreRefusedWithTheirPosition) {
  const auto f = write("nul.yaml", kBase + "name: a" + std::string(1, '\0') + "b\n");
  EXPECT_EQ(first_error(f),
            f.string() + ":2:8: error: control character 0x00 in the file (a YAML file is text)");
}

// yaml-cpp 0.7 never returns from these (found by tests/fuzz): refused before parsing.
TEST(YamlStrict, CommaStartingADocumentIsASyntaxErrorNotAHang) {
  for (const std::string text : {",\n", "# c\n , a\n", "a: 1\n---\n,\n", "%YAML 1.2\n---\n,\n"}) {
    const auto f = write("comma.yaml", text);
    EXPECT_THAT(first_error(f), HasSubstr("a document cannot start with ','")) << text;
  }
}

// yaml-cpp 0.7's LoadAll hands out empty documents forever when a ',' follows a complete
// top-level document (found by tests/fuzz in CI: a 10 s timeout, 1.5 GB): each is now an
// error at the comma, after at most two documents are parsed.
TEST(YamlStrict, CommaAfterACompleteDocumentIsASyntaxErrorNotAHang) {
  struct Case {
    std::string text;
    int line, col;
  };
  for (const Case& c : std::vector<Case>{{"[a]\n,\n", 2, 1},
                                         {"{name: a} ,\n", 1, 11},
                                         {"\"x\" ,\n", 1, 5},
                                         {"name: a\n...\n,\n", 3, 1}}) {
    const auto f = write("comma2.yaml", c.text);
    EXPECT_EQ(first_error(f), f.string() + ":" + std::to_string(c.line) + ":" +
                                  std::to_string(c.col) +
                                  ": error: YAML syntax error: ',' after the end of the document "
                                  "(outside any flow collection)")
        << c.text;
  }
}

// Eight lines of ten aliases each expand to 10^8 nodes: refused after 10^5 instead of a walk
// of 11 s (and exponentially more with each further line).
TEST(YamlStrict, AliasExpansionIsBounded) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 8; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) text += (j ? ", *a" : "*a") + std::to_string(i - 1);
    text += "]\n";
  }
  const auto f = write("laughs.yaml", text);
  EXPECT_THAT(first_error(f), HasSubstr("laughs.yaml: error: the document expands to more than "
                                        "100000 nodes"));
  // A modest use of aliases is still read (and then checked like any other key).
  const auto g = write("alias_ok.yaml", kBase +
                                            "x-current: &c {speed: 0.2, from_deg: 0}\n"
                                            "environment:\n  current: *c\n");
  EXPECT_THAT(first_error(g), HasSubstr("unknown key 'x-current'"));  // got past the bound
}

// A large flat document is refused at the node where it passes the bound, by the event parser
// before any tree is built, and the message says what was counted (not aliases).
TEST(YamlStrict, HugeFlatListIsRefusedAtTheBound) {
  std::string text = "name: x\nlist:\n";
  for (int i = 0; i < 150000; ++i) text += "  - " + std::to_string(i) + "\n";
  const auto f = write("flat.yaml", text);
  const std::string e = first_error(f);
  EXPECT_THAT(e, HasSubstr("flat.yaml:99998:5: error: more than 100000 nodes (values, lists, "
                           "maps) in the document"));
  EXPECT_THAT(e, Not(HasSubstr("alias")));
}

// Files a scenario refers to (base, vessel, map) that are not regular files say so, instead
// of "does not exist".
TEST(YamlStrict, ReferencedNonRegularFilesSayWhatTheyAre) {
  const fs::path fifo = fs::path(USVSIM_TEST_TMP) / "ref_fifo.yaml";
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(first_error(write("basefifo.yaml", "base: " + fifo.string() + "\nname: x\n")),
              HasSubstr("base: file '" + fifo.string() + "' is not a regular file (a FIFO)"));
  EXPECT_THAT(first_error(write("vzero.yaml", kBase + "vessel: /dev/zero\n")),
              HasSubstr("vessel: file '/dev/zero' is not a regular file (a device)"));
  EXPECT_THAT(first_error(write("vdir.yaml", kBase + "vessel: /tmp\n")),
              HasSubstr("is not a regular file (a folder)"));
  EXPECT_THAT(first_error(write("vnone.yaml", kBase + "vessel: nowhere.yaml\n")),
              HasSubstr("vessel: file 'nowhere.yaml' does not exist"));
}

// C1 controls (U+0080..U+009F), NEL among them, are control characters in names, written raw
// or as a YAML escape.
TEST(YamlStrict, C1ControlCharactersInNamesAreRefused) {
  EXPECT_THAT(first_error(write("nel.yaml", kBase + "name: \"a\\u0085b\"\n")),
              HasSubstr("nel.yaml:2:7: error: name: expected a text string, got control "
                        "character U+0085 at byte 1"));
  EXPECT_THAT(first_error(write("csi.yaml", kBase + "name: a\xc2\x9b[31mb\n")),
              HasSubstr("control character U+009B at byte 1"));
  EXPECT_THAT(first_error(write("c80.yaml", kBase + "name: \"\\x80\"\n")),
              HasSubstr("control character U+0080 at byte 0"));
  // U+00A0 (no-break space) and U+00E9 are text.
  EXPECT_EQ(first_error(write("nbsp.yaml", kBase + "name: caf\xc3\xa9\xc2\xa0x\n")), "");
  EXPECT_THAT(usvsim::string_value_problem("\xc2\x9f").value_or(""), HasSubstr("U+009F"));
  EXPECT_FALSE(usvsim::string_value_problem("\xc2\xa0"));
}

TEST(YamlStrict, ShippedScenariosStillLoad) {
  for (const char* s : {"calm", "current", "waves", "current_waves"}) {
    EXPECT_NO_THROW(
        (void)usvsim::load_scenario(kSrc / "scenarios/paper" / (std::string(s) + ".yaml"),
                                    {kSrc / "scenarios/paper/controllers/adrc.yaml"}))
        << s;
  }
}

}  // namespace

namespace {

// A controller config whose key is a map (a flow map typed with a comma for a colon) is a
// positioned error, not a yaml-cpp conversion exception.
TEST(StrictYaml, AControllerConfigKeyThatIsAMapIsAnError) {
  const auto f = write("config_map_key.yaml",
                       kBase + "controller:\n  plugin: pid\n  config: {surge, {kp: 800}}\n");
  EXPECT_THAT(first_error(f),
              HasSubstr("controller parameter names must be plain keys, not lists or maps"));
}

}  // namespace
