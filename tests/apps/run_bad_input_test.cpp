#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "apps/cli.h"
#include "tests/support/run_cli.h"

namespace semloc::cli {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kSource = SEMLOC_SOURCE_DIR;
const std::string kStation = kSource + "/scenes/station.yaml";

using Result = test_support::CliResult;
using test_support::RunSemloc;

TEST(SemlocRunBadInput, ZeroParticlesExitsTwoNamingTheFlag) {
  const Result r = RunSemloc({"run", "--detector", "oracle", "--particles", "0"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--particles = 0: must be > 0"));
}

TEST(SemlocRunBadInput, TooManyParticlesOrStepsExitTwoBeforeAllocating) {
  const Result r = RunSemloc({"run", kStation, "--detector", "oracle", "--particles", "20000000",
                              "--initial-particles", "30000000", "--steps", "100000000"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--particles = 20000000: must be <= 10000000"));
  EXPECT_THAT(r.err, HasSubstr("--initial-particles = 30000000: must be <= 10000000"));
  EXPECT_THAT(r.err, HasSubstr("--steps = 100000000: must be <= 1000000"));
}

// Malformed numbers in the flags of several subcommands: each exits 2 naming the flag and what
// it expects, in words (CLI11's own range checks printed the largest double in 300 digits, and
// an unsigned flag took "-1" as 2^64 - 1).
TEST(SemlocBadNumbers, EachExitsTwoNamingTheFlagAndWhatItExpects) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"render", kStation, "--width", "abc", "--out", "/nonexistent/x"},
       "--width: expected a number > 0, got abc"},
      {{"dataset", kStation, "--frames", "-3", "--out", "/nonexistent/x"},
       "--frames: expected a number > 0, got -3"},
      {{"dataset", kStation, "--seed", "-1", "--out", "/nonexistent/x"},
       "--seed: expected a whole number >= 0, got -1"},
      {{"run", kStation, "--seed", "1x"}, "--seed: expected a whole number >= 0, got 1x"},
      {{"detect-eval", kStation, "--stride", "0"}, "--stride: expected a number > 0, got 0"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = RunSemloc(args);
    EXPECT_EQ(r.status, kExitBadInput) << args[0] << " " << args[2];
    EXPECT_THAT(r.err, HasSubstr(message)) << args[0] << " " << args[2];
  }
}

// An --out that cannot be written is a bad flag found before the run, not after it.
TEST(SemlocRunBadInput, AnOutThatIsAFileExitsTwoBeforeRunning) {
  const fs::path file = fs::temp_directory_path() / "semloc_run_out_is_a_file";
  std::ofstream(file) << "mine\n";
  const Result r = RunSemloc({"run", kStation, "--detector", "oracle", "--out", file.string()});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err,
              HasSubstr("--out = " + file.string() + ": a folder to write into (this is a file)"));
  EXPECT_EQ(r.out, "") << "nothing was run";
  std::ifstream in(file);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "mine\n");
}

TEST(SemlocRunBadInput, ReportsEveryBadFlagAtOnce) {
  const Result r =
      RunSemloc({"run", "--detector", "hard", "--localizer", "ekf", "--particles", "0", "--steps",
                 "0", "--injection", "2", "--sigma=-1", "--gain", "0", "--soft-stretch", "median"});
  EXPECT_EQ(r.status, kExitBadInput);
  for (const char* flag : {"--localizer = ekf", "--particles = 0", "--steps = 0", "--injection = 2",
                           "--sigma", "--gain = 0", "--soft-stretch = median"}) {
    EXPECT_THAT(r.err, HasSubstr(flag));
  }
}

TEST(SemlocRunBadInput, APanoramaSizeWithADatasetExitsTwo) {
  const Result r = RunSemloc({"run", "--dataset", "/nonexistent", "--width", "512"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--width = 512: a replay's panoramas have the size"));
}

TEST(SemlocRunBadInput, AMapSceneWithADatasetAndAFullInitialResetExitTwo) {
  const Result r = RunSemloc(
      {"run", "--dataset", "/nonexistent", "--map-scene", kStation, "--initial-reset", "1"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--map-scene = " + kStation +
                               ": a replay localizes in its "
                               "dataset's map"));
  EXPECT_THAT(r.err, HasSubstr("--initial-reset = 1: must be in [0, 1)"));
}

TEST(SemlocRunBadInput, AFirstCloudSmallerThanTheFilterExitsTwo) {
  const Result r = RunSemloc({"run", kStation, "--detector", "oracle", "--particles", "100",
                              "--initial-particles", "5", "--steps", "1"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--initial-particles = 5: must be 0 (num_particles) or >= "
                               "num_particles (100)"));
}

TEST(SemlocRunBadInput, UnknownInitialModesExitTwo) {
  const Result r = RunSemloc({"run", kStation, "--initial-modes", "best", "--steps", "1"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--initial-modes = best: expected grid or likelihood"));
}

TEST(SemlocRunBadInput, OracleFaultsOutOfRangeExitTwoNamingTheFlags) {
  const Result r = RunSemloc({"run", kStation, "--detector", "oracle", "--oracle-miss", "1.5",
                              "--oracle-confusion", "-1"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--oracle-miss = 1.5"));
  EXPECT_THAT(r.err, HasSubstr("--oracle-confusion = -1"));
}

TEST(SemlocRunBadInput, NegativeParticlesExitsTwo) {
  const Result r = RunSemloc({"run", "--detector", "oracle", "--particles=-5"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--particles = -5"));
}

TEST(SemlocRunBadInput, NonPositiveSigmaExitsTwo) {
  for (const char* sigma : {"0", "-2"}) {
    const Result r = RunSemloc({"run", "--detector", "oracle", std::string("--sigma=") + sigma});
    EXPECT_EQ(r.status, kExitBadInput) << sigma;
    EXPECT_THAT(r.err, HasSubstr("--sigma")) << sigma;
    EXPECT_THAT(r.err, HasSubstr("> 0")) << sigma;
  }
}

TEST(SemlocRunBadInput, InjectionOutsideZeroOneExitsTwoNamingTheFlag) {
  for (const char* injection : {"1", "1.5", "-0.1"}) {
    const Result r =
        RunSemloc({"run", "--detector", "oracle", std::string("--injection=") + injection});
    EXPECT_EQ(r.status, kExitBadInput) << injection;
    EXPECT_THAT(r.err, HasSubstr("--injection")) << injection;
    EXPECT_THAT(r.err, HasSubstr("must be in [0, 1)")) << injection;
  }
}

TEST(SemlocRunBadInput, SensorResetShareOutsideZeroOneExitsTwoNamingTheFlag) {
  const Result r = RunSemloc({"run", "--detector", "oracle", "--sensor-reset", "2"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--sensor-reset"));
  EXPECT_THAT(r.err, HasSubstr("in [0, 1]"));
}

TEST(SemlocRunBadInput, FeatureDetectorWithAMissingDatabaseExitsTwoNamingIt) {
  const Result r = RunSemloc({"run", "--detector", "features", "--db", "/nowhere/office.db"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("/nowhere/office.db: missing"));
}

TEST(SemlocRunBadInput, UnknownDetectorExitsTwoListingTheDetectors) {
  const Result r = RunSemloc({"run", "--detector", "sonar"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--detector = sonar: expected soft, hard, features or oracle"));
}

TEST(SemlocRunBadInput, UnknownLocalizerExitsTwo) {
  const Result r = RunSemloc({"run", "--detector", "oracle", "--localizer", "ekf"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--localizer = ekf: expected pf or grid"));
}

TEST(SemlocRunBadInput, MapWithoutLandmarksExitsTwo) {
  const fs::path dir = fs::temp_directory_path() / "semloc_loop_empty_map";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "empty.yaml")
      << "format: semloc-scene/1\nname: empty\nfloor: {min: [0, 0], max: [10, 10]}\n"
         "ceiling_height: 3\nclasses:\n  clock: {mesh: "
      << kSource << "/scenes/assets/clock.obj}\nobjects: []\n"
      << "trajectory: {waypoints: [[2, 2], [8, 2]], speed: 1.0, frame_spacing: 2.0}\n";
  const Result r = RunSemloc({"run", (dir / "empty.yaml").string(), "--detector", "oracle"});
  EXPECT_EQ(r.status, kExitBadInput) << r.err;
  EXPECT_THAT(r.err, HasSubstr("objects = []: a map with at least one landmark"));
}

TEST(SemlocRunBadInput, IncompleteDatasetFolderExitsTwoNamingTheFile) {
  const fs::path dir = fs::temp_directory_path() / "semloc_loop_incomplete_dataset";
  fs::remove_all(dir);
  fs::create_directories(dir / "rgb");
  std::ofstream(dir / "groundtruth.txt") << "0 0 0 1.6 0 0 0 1\n";
  const Result r = RunSemloc({"run", "--dataset", dir.string(), "--detector", "oracle"});
  EXPECT_EQ(r.status, kExitBadInput) << r.err;
  EXPECT_THAT(r.err, HasSubstr("meta.json"));
}

TEST(SemlocRunBadInput, SceneAndDatasetTogetherExitTwo) {
  const Result r = RunSemloc({"run", kStation, "--dataset", "/nonexistent"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--dataset"));
}

TEST(SemlocRunBadInput, PoseOutsideTheFloorExitsTwo) {
  const fs::path dir = fs::temp_directory_path() / "semloc_loop_pose_outside";
  const Result r = RunSemloc({"render", kStation, "--pose", "100,20,0", "--out", dir.string()});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--pose = 100,20,0: expected a position on the floor"));
}

TEST(SemlocRunBadInput, KidnapStepBeyondTheRunExitsTwo) {
  const Result r =
      RunSemloc({"run", "--detector", "oracle", "--steps", "10", "--kidnap-step", "30"});
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--kidnap-step = 30: must be in [2, 10]"));
}

}  // namespace
}  // namespace semloc::cli
