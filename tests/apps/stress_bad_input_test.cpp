// `semloc stress` refuses bad flags, suites and shard folders with exit status 2, naming the
// flag, file, line or key, before any run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "apps/cli.h"
#include "stress/results_table.h"
#include "tests/support/run_cli.h"
#include "tests/support/scene_files.h"

namespace semloc {
namespace stress_bad_input {

using test_support::RunSemloc;
using ::testing::HasSubstr;

const std::string kCiSuite = std::string(SEMLOC_SOURCE_DIR) + "/suites/ci.yaml";

// One folder per test: ctest runs them as separate processes, side by side.
std::filesystem::path OutDir() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::filesystem::temp_directory_path() / "semloc_stress_bad_input" / test->name();
}

TEST(StressBadInput, NoSuiteExitsTwo) {
  const auto r = RunSemloc({"stress"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("SUITE: missing; expected a semloc-suite/1 file"));
}

TEST(StressBadInput, BadShardAndJobsExitTwoNamingBothFlags) {
  std::filesystem::remove_all(OutDir());
  const auto r =
      RunSemloc({"stress", kCiSuite, "--shard", "3/2", "--jobs", "0", "--out", OutDir().string()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--shard = 3/2: expected I/N with 1 <= I <= N"));
  EXPECT_THAT(r.err, HasSubstr("--jobs = 0: must be >= 1"));
  EXPECT_FALSE(std::filesystem::exists(OutDir()));
}

TEST(StressBadInput, ASuiteWithATypoExitsTwoNamingFileLineAndKey) {
  const auto suite = test_support::WriteTempFile(
      "semloc_stress_bad_input_suites", "typo.yaml",
      "format: semloc-suite/1\nname: t\ncases:\n  - name: a\n    scene: " +
          std::string(SEMLOC_SOURCE_DIR) + "/scenes/station.yaml\n    run: {particle: 10}\n");
  std::filesystem::remove_all(OutDir());
  const auto r = RunSemloc({"stress", suite.string(), "--out", OutDir().string()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("typo.yaml:6: cases[0].run.particle: unknown key; known keys of "
                               "run: detectors, localizer, particles"));
  EXPECT_FALSE(std::filesystem::exists(OutDir()));
}

TEST(StressBadInput, AMissingSuiteFileExitsTwo) {
  const auto r = RunSemloc({"stress", "no_such_suite.yaml"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("no_such_suite.yaml: cannot read file"));
}

TEST(StressBadInput, MergingAFolderThatIsNoShardExitsTwo) {
  std::filesystem::create_directories(OutDir() / "empty");
  const auto r = RunSemloc(
      {"stress", "merge", (OutDir() / "empty").string(), "--out", (OutDir() / "m").string()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("shard.json: expected a shard.json written by semloc stress"));
}

TEST(StressBadInput, SearchingAnUnknownCaseOrSamplerExitsTwo) {
  const auto r = RunSemloc({"stress", "search", kCiSuite, "--case", "nope", "--sampler", "grid",
                            "--out", (OutDir() / "s").string()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--sampler = grid: expected random, halton or cem"));
}

TEST(StressBadInput, SearchingWithAZeroBudgetExitsTwo) {
  const auto r = RunSemloc({"stress", "search", kCiSuite, "--case", "station_removed", "--budget",
                            "0", "--out", (OutDir() / "s").string()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--budget = 0: must be >= 1"));
}

TEST(StressBadInput, SearchingACaseWithoutASweepExitsTwo) {
  const auto r = RunSemloc(
      {"stress", "search", kCiSuite, "--case", "kidnapped", "--out", (OutDir() / "s").string()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("cases.kidnapped.transforms: expected a swept numeric parameter"));
}

// A shard folder as RunShard leaves it, with no rows.
void FakeShard(const std::filesystem::path& dir, const std::string& spec) {
  std::filesystem::create_directories(dir);
  std::ifstream suite(kCiSuite, std::ios::binary);
  std::stringstream text;
  text << suite.rdbuf();
  std::string escaped;
  for (char c : text.str()) {
    if (c == '\n') {
      escaped += "\\n";
    } else if (c == '"' || c == '\\') {
      escaped += std::string("\\") + c;
    } else {
      escaped += c;
    }
  }
  std::ofstream(dir / "shard.json")
      << "{\"format\": \"semloc-stress-shard/1\", \"suite\": \"" << kCiSuite << "\", \"shard\": \""
      << spec << "\", \"wall_s\": 0, \"suite_text\": \"" << escaped << "\"}\n";
  std::ofstream(dir / "results.csv") << stress::ResultsCsvHeader() << "\n";
}

TEST(StressBadInput, MergingWithAShardMissingExitsTwoNamingIt) {
  FakeShard(OutDir() / "a", "1/2");
  const auto r =
      RunSemloc({"stress", "merge", (OutDir() / "a").string(), "--out", (OutDir() / "m").string()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("shards = 1 of 2: expected every shard; missing 2"));
  EXPECT_FALSE(std::filesystem::exists(OutDir() / "m" / "results.csv"));
}

TEST(StressBadInput, MergingIntoAShardsOwnFolderExitsTwoAndKeepsIt) {
  FakeShard(OutDir() / "a", "1/1");
  const auto r =
      RunSemloc({"stress", "merge", (OutDir() / "a").string(), "--out", (OutDir() / "a").string()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("expected a folder other than the shards'"));
  EXPECT_TRUE(std::filesystem::exists(OutDir() / "a" / "shard.json"));
}

TEST(StressBadInput, ARunThatCannotBeSetUpExitsTwoNamingTheCaseAndLeavesNoResults) {
  const auto suite = test_support::WriteTempFile(
      "semloc_stress_bad_input_suites", "too_many.yaml",
      "format: semloc-suite/1\nname: t\ncases:\n  - name: gone\n    scene: " +
          std::string(SEMLOC_SOURCE_DIR) +
          "/scenes/station.yaml\n    transforms:\n      - remove_landmarks: {count: 1000}\n");
  std::filesystem::remove_all(OutDir());
  const auto r = RunSemloc({"stress", suite.string(), "--out", OutDir().string()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("cases.gone = seed 1 frame 0: expected a run that can be set up"));
  EXPECT_THAT(r.err, HasSubstr("remove_landmarks.count = 1000: expected a count in [0, 26]"));
  EXPECT_FALSE(std::filesystem::exists(OutDir() / "results.csv"));
  EXPECT_FALSE(std::filesystem::exists(OutDir() / "junit.xml"));
}

}  // namespace stress_bad_input
}  // namespace semloc
