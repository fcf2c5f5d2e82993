#include "detection/class_bands.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace semloc::detection {
namespace {

TEST(SetClassBands, BandsFromHeightsFromTheNearestMatchToTheRange) {
  const PanoramaCamera camera;  // 2048 x 512, -45..45 deg.
  std::vector<SoftTemplate> templates(3);
  templates[0].class_name = "clock";
  templates[1].class_name = "bin";
  templates[2].class_name = "own";
  templates[2].band = ElevationBand{-0.1, 0.1};
  const std::map<std::string, ClassHeightRange> heights = {{"clock", {5.0, 5.5}},
                                                           {"bin", {0.4, 0.4}}};
  const SoftDetectorOptions soft;  // blocks of 4 px.
  ClassBandOptions options;
  options.heights["bin"] = {0.3, 0.5};  // replaces the given range.
  const auto bands = SetClassBands(templates, options, heights, camera, 1.6, soft, 14.0, 20.0);
  ASSERT_EQ(bands.size(), 3u);
  // Nearest match at template size: 14 m x the smallest scale 0.5 = 7 m; margin half a block.
  const double y0 = camera.YOfElevation(0.0);
  const double margin = camera.ElevationOfY(y0) - camera.ElevationOfY(y0 + 2.0);
  ASSERT_GT(margin, 0.0);
  const ElevationBand clock = ElevationBandOfHeights({5.0, 5.5}, 1.6, 7.0, 20.0, margin);
  ASSERT_TRUE(templates[0].band.has_value());
  EXPECT_NEAR(templates[0].band->min_elevation, clock.min_elevation, 1e-9);
  EXPECT_NEAR(templates[0].band->max_elevation, clock.max_elevation, 1e-9);
  EXPECT_NEAR(templates[0].band->min_elevation, std::atan2(3.4, 20.0) - margin, 1e-9);
  EXPECT_NEAR(templates[1].band->max_elevation, std::atan2(0.5 - 1.6, 20.0) + margin, 1e-9);
  EXPECT_NEAR(templates[1].band->min_elevation, std::atan2(0.3 - 1.6, 7.0) - margin, 1e-9);
  EXPECT_EQ(templates[2].band->min_elevation, -0.1);  // a template's own band stays.
  EXPECT_EQ(bands[2].max_elevation, 0.1);

  // Off: templates untouched, the options' band for those without one.
  std::vector<SoftTemplate> plain(1);
  plain[0].class_name = "clock";
  const auto off = SetClassBands(plain, {.enabled = false}, heights, camera, 1.6, soft, 14.0, 20.0);
  EXPECT_FALSE(plain[0].band.has_value());
  EXPECT_EQ(off[0].min_elevation, soft.band_min_elevation);
  // A class without a height range is an error.
  plain[0].class_name = "payphone";
  EXPECT_THROW(SetClassBands(plain, {}, heights, camera, 1.6, soft, 14.0, 20.0), InputError);
}

}  // namespace
}  // namespace semloc::detection
