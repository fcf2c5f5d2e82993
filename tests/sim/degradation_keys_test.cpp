// The `degradations:` scene keys (scenes/README.md) reach DegradationModel, bad values are
// reported with file:line, and the shipped scenes degrade mildly.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "scenes/scene.h"
#include "sim/degradation.h"
#include "tests/support/scene_files.h"

namespace semloc::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path WriteScene(const std::string& name, const std::string& text) {
  return test_support::WriteTempFile("semloc_sim_degrade_test", name, text);
}

// Four lines; a scene's own keys start on line 5.
const std::string kHeader =
    "format: semloc-scene/1\nname: degrade-keys\nfloor: {min: [0, 0], max: [4, 4]}\n"
    "ceiling_height: 3\n";

std::string LoadError(const std::string& name, const std::string& text) {
  return test_support::SceneLoadError(WriteScene(name, text));
}

const std::string kEveryKey =
    "degradations:\n"
    "  exposure_time_s: 0.02\n"
    "  max_motion_blur_px: 32\n"
    "  gaussian_sigma: 1.5\n"
    "  shot_noise_scale: 0.25\n"
    "  exposure_gain: 0.9\n"
    "  exposure_ev: -0.5\n"
    "  gamma: 1.1\n"
    "  downsample_factor: 1.5\n"
    "  lighting_variation: 0.08\n"
    "  lighting_cycles: 3\n";

void ExpectEveryKey(const DegradationModel& options) {
  EXPECT_EQ(options.exposure_time_s, 0.02);
  EXPECT_EQ(options.max_motion_blur_px, 32.0);
  EXPECT_EQ(options.gaussian_sigma, 1.5);
  EXPECT_EQ(options.shot_noise_scale, 0.25);
  EXPECT_EQ(options.exposure_gain, 0.9);
  EXPECT_EQ(options.exposure_ev, -0.5);
  EXPECT_EQ(options.gamma, 1.1);
  EXPECT_EQ(options.downsample_factor, 1.5);
  EXPECT_EQ(options.lighting_variation, 0.08);
  EXPECT_EQ(options.lighting_cycles, 3);
}

TEST(DegradationKeys, EveryKeyReachesTheOptions) {
  const scenes::SceneDescription scene =
      scenes::LoadScene(WriteScene("every_key.yaml", kHeader + kEveryKey));
  const DegradationModel options = scene.degradations;
  ExpectEveryKey(options);
  EXPECT_EQ(options.Validate(), "");
}

TEST(DegradationKeys, AbsentSectionMeansNoDegradation) {
  const scenes::SceneDescription scene = scenes::LoadScene(WriteScene("none.yaml", kHeader));
  EXPECT_TRUE(scene.degradations.IsIdentity());
}

TEST(DegradationKeys, SceneToYamlWritesThemBack) {
  const scenes::SceneDescription scene =
      scenes::LoadScene(WriteScene("every_key.yaml", kHeader + kEveryKey));
  const scenes::SceneDescription again =
      scenes::LoadScene(WriteScene("resolved.yaml", scenes::SceneToYaml(scene)));
  ExpectEveryKey(again.degradations);
}

TEST(DegradationKeys, ReportsBadKeysAndValuesWithFileAndLine) {
  const std::string error = LoadError("bad_degradations.yaml", kHeader +
                                                                   "degradations:\n"
                                                                   "  gausian_sigma: 2\n"
                                                                   "  gamma: 0\n"
                                                                   "  downsample_factor: 0.5\n"
                                                                   "  lighting_variation: 1\n"
                                                                   "  lighting_cycles: 0\n"
                                                                   "  exposure_time_s: -1\n"
                                                                   "  max_motion_blur_px: x\n");
  EXPECT_THAT(error, HasSubstr("bad_degradations.yaml:6: degradations.gausian_sigma: unknown key; "
                               "known keys of degradations: exposure_time_s"));
  EXPECT_THAT(error, HasSubstr("bad_degradations.yaml:7: degradations.gamma = 0: expected a "
                               "number > 0"));
  EXPECT_THAT(error, HasSubstr("bad_degradations.yaml:8: degradations.downsample_factor = 0.5: "
                               "expected a number >= 1"));
  EXPECT_THAT(error, HasSubstr("bad_degradations.yaml:9: degradations.lighting_variation = 1: "
                               "expected a number in [0, 1)"));
  EXPECT_THAT(error, HasSubstr("bad_degradations.yaml:10: degradations.lighting_cycles = 0"));
  EXPECT_THAT(error, HasSubstr("bad_degradations.yaml:11: degradations.exposure_time_s = -1: "
                               "expected a number >= 0"));
  EXPECT_THAT(error, HasSubstr("bad_degradations.yaml:12: degradations.max_motion_blur_px = x"));
}

TEST(DegradationKeys, RejectsASectionThatIsNotAMap) {
  EXPECT_THAT(LoadError("list.yaml", kHeader + "degradations: [1, 2]\n"),
              HasSubstr("list.yaml:5: degradations = [1, 2]: expected a map of image degradation "
                        "settings"));
}

// Mild: visible noise and blur, but nothing a detector should not cope with.
void ExpectMild(const DegradationModel& options) {
  EXPECT_EQ(options.Validate(), "");
  EXPECT_FALSE(options.IsIdentity());
  EXPECT_GT(options.gaussian_sigma, 0.0);
  EXPECT_LE(options.gaussian_sigma, 3.0);
  EXPECT_LE(options.shot_noise_scale, 0.5);
  EXPECT_GT(options.exposure_time_s, 0.0);
  EXPECT_LE(options.exposure_time_s, 0.03);
  EXPECT_LE(options.downsample_factor, 1.5);
  EXPECT_LE(options.lighting_variation, 0.15);
  EXPECT_NEAR(options.gamma, 1.0, 0.15);
}

TEST(DegradationKeys, ShippedScenesDegradeMildly) {
  for (const char* name : {"station.yaml", "office.yaml"}) {
    SCOPED_TRACE(name);
    const scenes::SceneDescription scene =
        scenes::LoadScene(fs::path(SEMLOC_SOURCE_DIR) / "scenes" / name, {.check_meshes = false});
    ExpectMild(scene.degradations);
  }
}

}  // namespace
}  // namespace semloc::sim
