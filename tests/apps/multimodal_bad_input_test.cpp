// `semloc multimodal eval|train` refuse bad flags and scenes they cannot use before any work,
// naming each flag or key, with exit status 2 and no output folder.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "apps/cli.h"
#include "tests/support/run_cli.h"

namespace semloc {
namespace multimodal_bad_input {

using test_support::RunSemloc;
using ::testing::HasSubstr;

const std::string kStationScene = std::string(SEMLOC_SOURCE_DIR) + "/scenes/station.yaml";

std::filesystem::path OutDir() {
  return std::filesystem::temp_directory_path() / "semloc_multimodal_bad_input";
}

TEST(MultimodalBadInput, ZeroViewsOneFoldAndNoNegativesExitTwoNamingEveryFlag) {
  std::filesystem::remove_all(OutDir());
  const auto r = RunSemloc({"multimodal", "eval", "--out", OutDir().string(), "--views", "0",
                            "--folds", "1", "--negatives", "0", "--detector-scenes", "0"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--views = 0: must be >= 1"));
  EXPECT_THAT(r.err, HasSubstr("--folds = 1: must be >= 2"));
  EXPECT_THAT(r.err, HasSubstr("--negatives = 0: must be >= 1"));
  EXPECT_THAT(r.err, HasSubstr("--detector-scenes = 0: must be >= 1"));
  EXPECT_FALSE(std::filesystem::exists(OutDir()));
}

TEST(MultimodalBadInput, MoreFoldsThanScenesExitTwo) {
  const auto r = RunSemloc(
      {"multimodal", "eval", "--out", OutDir().string(), "--views", "30", "--folds", "4"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--folds = 4: must be >= 2 and <= the evaluated scenes (3)"));
}

TEST(MultimodalBadInput, ViewsNotAMultipleOfViewsPerSceneExitTwo) {
  const auto r = RunSemloc({"multimodal", "eval", "--out", OutDir().string(), "--views", "25"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--views = 25: expected a multiple of --views-per-scene (10)"));
}

TEST(MultimodalBadInput, AnUnknownClassExitsTwoNamingIt) {
  const auto r =
      RunSemloc({"multimodal", "train", "--out", OutDir().string(), "--classes", "mug,teapot,mug"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--classes = teapot: expected mug, cup, monitor, clock, "
                               "door_handle or ski_boot"));
  EXPECT_THAT(r.err, HasSubstr("--classes = mug: listed twice"));
}

TEST(MultimodalBadInput, AnUnknownSearchAndANegativeSlackExitTwoNamingThem) {
  std::filesystem::remove_all(OutDir());
  const auto r = RunSemloc({"multimodal", "eval", "--out", OutDir().string(), "--search", "greedy",
                            "--cascade-slack", "-1"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--search = greedy: expected exact, cascade or calibrated"));
  EXPECT_THAT(r.err, HasSubstr("--cascade-slack = -1: must be >= 0"));
  EXPECT_FALSE(std::filesystem::exists(OutDir()));
}

TEST(MultimodalBadInput, ASceneWithoutCameraOrTiltingLaserExitsTwoNamingTheKeys) {
  std::filesystem::remove_all(OutDir());
  const auto r = RunSemloc({"multimodal", "eval", kStationScene, "--out", OutDir().string()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("sensors.camera = missing"));
  EXPECT_THAT(r.err, HasSubstr("sensors.tilting_laser = missing"));
  EXPECT_FALSE(std::filesystem::exists(OutDir()));
}

TEST(MultimodalBadInput, AMissingSceneFileExitsTwoNamingIt) {
  const auto r =
      RunSemloc({"multimodal", "train", "no/such/office.yaml", "--out", OutDir().string()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("no/such/office.yaml"));
}

TEST(MultimodalBadInput, ABadCameraOverrideExitsTwoNamingTheKey) {
  const auto r = RunSemloc(
      {"multimodal", "eval", "--out", OutDir().string(), "--set", "sensors.camera.width=0"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("sensors.camera.width = 0"));
}

}  // namespace multimodal_bad_input
}  // namespace semloc
