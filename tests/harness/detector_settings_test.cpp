#include "harness/detector_settings.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/angles.h"
#include "core/error.h"
#include "scenes/scene.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kStation = fs::path(SEMLOC_SOURCE_DIR) / "scenes" / "station.yaml";

fs::path WriteFile(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / ("semloc_settings_" + name);
  std::ofstream(path) << text;
  return path;
}

std::string ReadError(const fs::path& path) {
  try {
    ReadDetectorSettings(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DetectorSettings, DefaultsAreSemlocsSoftOptionsWithoutPerClassThresholds) {
  const DetectorSettings settings;
  EXPECT_EQ(settings.soft.sigma_px, 1.5);
  EXPECT_EQ(settings.soft.min_mask_coverage, 0.75);
  EXPECT_DOUBLE_EQ(RadToDeg(settings.soft.band_min_elevation), -8.0);
  EXPECT_DOUBLE_EQ(RadToDeg(settings.soft.band_max_elevation), 20.0);
  EXPECT_TRUE(settings.hard.thresholds.empty());
  EXPECT_TRUE(settings.class_bands.enabled);
  EXPECT_EQ(settings.cut.distance_m, 14.0);
  EXPECT_EQ(settings.Validate(), "");
}

TEST(DetectorSettings, TheStationShipsItsHeldOutHardThresholds) {
  const DetectorSettings settings = DetectorSettingsOf(scenes::LoadScene(kStation));
  EXPECT_EQ(settings.hard.thresholds.at("clock"), 0.64);
  EXPECT_EQ(settings.hard.thresholds.at("trashcan"), 0.76);
  EXPECT_EQ(settings.hard.thresholds.at("payphone"), 0.51);
  EXPECT_EQ(settings.hard.thresholds.at("ticket_machine"), 0.55);
  EXPECT_EQ(settings.soft.sigma_px, 1.5);  // what the file does not give keeps the default.
}

TEST(DetectorSettings, AFileChangesOnlyTheKeysItGives) {
  const fs::path path = WriteFile("partial.yaml",
                                  "format: semloc-detector-settings/1\n"
                                  "soft: {block_px: 5, band_deg: [-10, 15]}\n"
                                  "conditioning: {tophat_width_deg: 0, stretch: threshold}\n"
                                  "templates: {distance_m: 16}\n"
                                  "peaks: {threshold: 0.4}\n");
  const DetectorSettings settings = ReadDetectorSettings(path);
  EXPECT_EQ(settings.soft.block_px, 5);
  EXPECT_EQ(settings.soft.sigma_px, 1.5);
  EXPECT_DOUBLE_EQ(RadToDeg(settings.soft.band_min_elevation), -10.0);
  EXPECT_EQ(settings.conditioning.tophat_width, 0.0);
  EXPECT_EQ(settings.conditioning.stretch, detection::ContrastStretch::kToThreshold);
  EXPECT_EQ(settings.cut.distance_m, 16.0);
  EXPECT_EQ(settings.peak_threshold, 0.4);
}

TEST(DetectorSettings, ReportsEveryBadKeyAndValueWithFileAndLine) {
  const fs::path path = WriteFile("bad.yaml",
                                  "format: semloc-detector-settings/1\n"
                                  "hard:\n"
                                  "  thresholds: {clock: 1.5}\n"
                                  "  nms: 3\n"
                                  "soft: {sigma_px: -1}\n");
  const std::string error = ReadError(path);
  EXPECT_THAT(error, HasSubstr(path.string() + ":3: hard.thresholds.clock = 1.5: expected a "
                                               "number in [0, 1]"));
  EXPECT_THAT(error, HasSubstr(path.string() + ":4: hard.nms: unknown key; known keys: "));
  EXPECT_THAT(error, HasSubstr(path.string() + ":5: soft.sigma_px = -1: expected a number > 0"));
}

TEST(DetectorSettings, RejectsAnotherFormatAndAMissingFile) {
  EXPECT_THAT(ReadError(WriteFile("format.yaml", "format: semloc-scene/1\n")),
              HasSubstr("format = semloc-scene/1: expected semloc-detector-settings/1"));
  EXPECT_THAT(ReadError("/nonexistent/settings.yaml"),
              HasSubstr("/nonexistent/settings.yaml: file not found"));
}

}  // namespace
}  // namespace semloc::harness
