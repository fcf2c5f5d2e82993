// `semloc sr-eval` refuses bad flags, bad camera specs and scenes it cannot use before rendering.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "apps/cli.h"
#include "tests/support/run_cli.h"

namespace semloc {
namespace {

using test_support::RunSemloc;
using ::testing::HasSubstr;

const std::string kOfficeScene = std::string(SEMLOC_SOURCE_DIR) + "/scenes/office.yaml";
const std::string kStationScene = std::string(SEMLOC_SOURCE_DIR) + "/scenes/station.yaml";

std::string OutDir() {
  return (std::filesystem::temp_directory_path() / "semloc_sr_eval_bad_input").string();
}

TEST(SrEvalBadInput, ZeroViewsAndBadMrfOptionsExitTwoNamingEveryFlag) {
  const auto r = RunSemloc({"sr-eval", kOfficeScene, "--out", OutDir(), "--views", "0", "--k", "0",
                            "--lambda", "-1", "--tolerance", "0"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--views = 0: must be >= 1"));
  EXPECT_THAT(r.err, HasSubstr("--k = 0: must be > 0"));
  EXPECT_THAT(r.err, HasSubstr("--lambda = -1: must be > 0 (metres)"));
  EXPECT_THAT(r.err, HasSubstr("--tolerance = 0: must be > 0"));
}

TEST(SrEvalBadInput, AnUnknownStartExitsTwoNamingIt) {
  const auto r = RunSemloc({"sr-eval", kOfficeScene, "--out", OutDir(), "--start", "cubic"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--start = cubic: expected linear, nearest or first_order"));
}

TEST(SrEvalBadInput, ASceneWithoutCameraOrTiltingLaserExitsTwoNamingTheKeys) {
  const auto r = RunSemloc({"sr-eval", kStationScene, "--out", OutDir()});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("sensors.camera = missing"));
  EXPECT_THAT(r.err, HasSubstr("sensors.tilting_laser = missing"));
}

TEST(SrEvalBadInput, ABadCameraSpecExitsTwoNamingTheKey) {
  const auto r = RunSemloc({"sr-eval", kOfficeScene, "--out", OutDir(), "--set",
                            "sensors.camera.hfov_deg=200", "--set", "sensors.camera.width=0"});
  EXPECT_EQ(r.status, cli::kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("sensors.camera.hfov_deg = 200: expected a number in (0, 180)"));
  EXPECT_THAT(r.err, HasSubstr("sensors.camera.width = 0"));
}

}  // namespace
}  // namespace semloc
