// Suite files: parsing, the sweep expansion, and the messages for suites that do not fit.
#include "stress/suite.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/support/scene_files.h"

namespace semloc::stress {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kStation = std::string(SEMLOC_SOURCE_DIR) + "/scenes/station.yaml";

std::filesystem::path Write(const std::string& name, const std::string& text) {
  return test_support::WriteTempFile("semloc_suite_test", name, text);
}

std::string LoadError(const std::filesystem::path& path) {
  try {
    LoadSuite(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kTwoSweeps =
    "format: semloc-suite/1\nname: t\ncases:\n"
    "  - name: a\n    scene: " +
    kStation +
    "\n"
    "    transforms:\n"
    "      - remove_landmarks: {count: [0, 2, 4]}\n"
    "      - move_landmarks: {count: 1, distance_m: {from: 1, to: 2, step: 0.5}}\n"
    "    run: {detectors: [oracle, soft], first_frames: [0, 10]}\n"
    "    seeds: {first: 7, count: 2}\n"
    "    expect: {min_success_rate: 0.5}\n";

TEST(Suite, ParsesCasesWithTheirDefaultsFilledIn) {
  const Suite suite = LoadSuite(Write("ok.yaml", kTwoSweeps));
  ASSERT_EQ(suite.cases.size(), 1u);
  const SuiteCase& c = suite.cases[0];
  EXPECT_EQ(suite.name, "t");
  EXPECT_EQ(c.seeds, (std::vector<std::uint64_t>{7, 8}));
  EXPECT_EQ(c.run.detectors.size(), 2u);
  EXPECT_EQ(c.run.particles, 2000);  // the default.
  ASSERT_EQ(c.transforms.size(), 2u);
  EXPECT_EQ(c.transforms[1].params[1].values.size(), 3u);  // 1, 1.5, 2.
  EXPECT_EQ(*c.expect.min_success_rate, 0.5);
  EXPECT_FALSE(c.expect.max_lost_rate.has_value());
}

TEST(Suite, ExpandsTheSweepsWithTheLastParameterFastest) {
  const std::vector<RunSpec> runs = ExpandSuite(LoadSuite(Write("ok.yaml", kTwoSweeps)));
  // 3 counts x 3 distances groups, 2 seeds, 2 start frames.
  ASSERT_EQ(runs.size(), 36u);
  EXPECT_EQ(runs[0].label, "remove_landmarks.count=0 move_landmarks.distance_m=1");
  EXPECT_EQ(runs[4].label, "remove_landmarks.count=0 move_landmarks.distance_m=1.5");
  EXPECT_EQ(runs[35].label, "remove_landmarks.count=4 move_landmarks.distance_m=2");
  EXPECT_EQ(runs[35].group, 8);
  EXPECT_EQ(runs[1].first_frame, 10);
  EXPECT_EQ(runs[2].seed, 8u);
  EXPECT_EQ(runs[35].index, 35);
}

TEST(Suite, NamesFileLineAndKnownKeysForAnUnknownKey) {
  const std::string error = LoadError(Write("typo.yaml",
                                            "format: semloc-suite/1\nname: t\ncases:\n"
                                            "  - name: a\n    scene: " +
                                                kStation + "\n    seed: [1]\n"));
  EXPECT_THAT(error, HasSubstr("typo.yaml:6: cases[0].seed: unknown key; known keys of a case"));
  EXPECT_THAT(error, HasSubstr("seeds"));
}

TEST(Suite, NamesAnUnknownTransformAndListsTheKnownOnes) {
  const std::string error =
      LoadError(Write("transform.yaml",
                      "format: semloc-suite/1\nname: t\ncases:\n"
                      "  - name: a\n    scene: " +
                          kStation + "\n    transforms:\n      - mirror: {}\n"));
  EXPECT_THAT(error, HasSubstr("transform.yaml:7"));
  EXPECT_THAT(error, HasSubstr("mirror: expected a transform: symmetrize, lattice"));
}

TEST(Suite, ReportsEveryBadValueAtOnce) {
  const std::string error =
      LoadError(Write("values.yaml",
                      "format: semloc-suite/1\nname: t\ncases:\n"
                      "  - name: a\n    scene: " +
                          kStation +
                          "\n    transforms:\n      - remove_landmarks: {count: -1}\n"
                          "      - odometry: {slip: 2}\n"
                          "    run: {particles: 0, detectors: laser}\n"
                          "    expect: {min_success_rate: 1.5}\n"));
  EXPECT_THAT(error, HasSubstr("count = -1: expected a whole number in [0, 100000]"));
  EXPECT_THAT(error, HasSubstr("slip = 2: expected a number in [0, 0.95]"));
  EXPECT_THAT(error, HasSubstr("particles = 0: expected a whole number >= 1"));
  EXPECT_THAT(error, HasSubstr("detectors = laser: expected soft, hard, oracle or features"));
  EXPECT_THAT(error, HasSubstr("min_success_rate = 1.5"));
}

TEST(Suite, RequiresTheFormatAMissingParameterAndAnExistingScene) {
  EXPECT_THAT(LoadError(Write("format.yaml", "format: semloc-scene/1\nname: t\ncases: []\n")),
              HasSubstr("format = semloc-scene/1: expected semloc-suite/1"));
  const std::string error = LoadError(Write("missing.yaml",
                                            "format: semloc-suite/1\nname: t\ncases:\n"
                                            "  - name: a\n    scene: nowhere.yaml\n"
                                            "    transforms:\n      - symmetrize:\n"));
  EXPECT_THAT(error, HasSubstr("nowhere.yaml not found"));
  EXPECT_THAT(error, HasSubstr("symmetrize.centre: missing; expected a point [x, y]"));
}

TEST(Suite, RefusesAMapTransformAfterAWorldOnlyOne) {
  const std::string error =
      LoadError(Write("order.yaml",
                      "format: semloc-suite/1\nname: t\ncases:\n"
                      "  - name: a\n    scene: " +
                          kStation +
                          "\n    transforms:\n      - remove_landmarks: {count: 1}\n"
                          "      - symmetrize: {centre: [44, 20.5]}\n"));
  EXPECT_THAT(error, HasSubstr("order.yaml:8"));
  EXPECT_THAT(error, HasSubstr("before the world-only ones"));
}

TEST(Suite, RefusesRepeatedCaseNames) {
  const std::string error = LoadError(Write("twice.yaml",
                                            "format: semloc-suite/1\nname: t\ncases:\n"
                                            "  - {name: a, scene: " +
                                                kStation +
                                                "}\n"
                                                "  - {name: a, scene: " +
                                                kStation + "}\n"));
  EXPECT_THAT(error, HasSubstr("twice.yaml:5: cases[1].name = a: expected a case name not used"));
}

// Swept lists multiply: six lists of 59 values shared through an alias would be 4.2e10 runs,
// which ExpandSuite used to try to hold. Refused from the counts, at once.
TEST(Suite, RefusesASweepBombFromTheRunCount) {
  std::string values = "[1";
  for (int i = 2; i < 60; ++i) values += ", " + std::to_string(i);
  values += "]";
  const std::string error = LoadError(
      Write("sweep_bomb.yaml",
            "format: semloc-suite/1\nname: t\ncases:\n  - name: a\n    scene: " + kStation +
                "\n    transforms:\n"
                "      - remove_landmarks: {count: &v " +
                values +
                "}\n"
                "      - move_landmarks: {count: *v, distance_m: *v}\n"
                "      - add_objects: {count: *v}\n"
                "      - swap_landmarks: {count: *v}\n"
                "      - crowd: {count: *v}\n"));
  EXPECT_THAT(error, HasSubstr("sweep_bomb.yaml:4: cases: expected at most 100000 runs in a "
                               "suite"));
  EXPECT_THAT(error, HasSubstr("these cases make 4.22e+10"));
}

TEST(Suite, ReportsAnInvalidCaseNameOnceNotAsARepeat) {
  const std::string error = LoadError(Write("names.yaml",
                                            "format: semloc-suite/1\nname: t\ncases:\n"
                                            "  - {name: g0.3, scene: " +
                                                kStation +
                                                "}\n"
                                                "  - {name: G1, scene: " +
                                                kStation + "}\n"));
  EXPECT_THAT(error, HasSubstr("cases[0].name = g0.3: expected a name of lower-case letters"));
  EXPECT_THAT(error, HasSubstr("cases[1].name = G1: expected a name of lower-case letters"));
  EXPECT_THAT(error, Not(HasSubstr("not used before")));
}

TEST(Suite, ReadsTheFilterSettingsAndRefusesASmallerFirstCloud) {
  const Suite suite =
      LoadSuite(Write("filter.yaml",
                      "format: semloc-suite/1\nname: t\ncases:\n"
                      "  - name: a\n    scene: " +
                          kStation +
                          "\n    run: {particles: 1000, initial_particles: "
                          "50000, gain: 2, tempering: 0, initial_modes: likelihood}\n"));
  ASSERT_EQ(suite.cases.size(), 1u);
  EXPECT_EQ(*suite.cases[0].run.initial_particles, 50000);
  EXPECT_EQ(*suite.cases[0].run.gain, 2.0);
  EXPECT_EQ(*suite.cases[0].run.tempering, 0.0);
  EXPECT_EQ(*suite.cases[0].run.initial_modes, localization::ResetModes::kLikelihood);
  const std::string error =
      LoadError(Write("small.yaml",
                      "format: semloc-suite/1\nname: t\ncases:\n"
                      "  - name: a\n    scene: " +
                          kStation +
                          "\n    run: {particles: 1000, initial_particles: 10, gain: 0, "
                          "initial_modes: best}\n"));
  EXPECT_THAT(error,
              HasSubstr("initial_particles = 10: expected a particle count >= particles (1000)"));
  EXPECT_THAT(error, HasSubstr("gain = 0: expected a number > 0"));
  EXPECT_THAT(error, HasSubstr("initial_modes = best: expected grid or likelihood"));
}

}  // namespace
}  // namespace semloc::stress
