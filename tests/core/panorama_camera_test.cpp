#include "core/panorama_camera.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <tuple>

#include "core/angles.h"
#include "core/error.h"

namespace semloc {
namespace {

using ::testing::HasSubstr;

class PanoramaCameraRoundTrip
    : public ::testing::TestWithParam<std::tuple<PanoramaModel, int, int>> {
 protected:
  PanoramaCamera Camera() const {
    PanoramaCamera camera;
    camera.model = std::get<0>(GetParam());
    camera.width = std::get<1>(GetParam());
    camera.height = std::get<2>(GetParam());
    camera.min_elevation = DegToRad(-30);
    camera.max_elevation = DegToRad(60);
    return camera;
  }
};

TEST_P(PanoramaCameraRoundTrip, ColumnCentreBearingMatchesDesignFormula) {
  const PanoramaCamera camera = Camera();
  for (int u = 0; u < camera.width; ++u) {
    const double expected = WrapAngle(kPi - kTwoPi * (u + 0.5) / camera.width);
    EXPECT_NEAR(AngleDifference(camera.BearingOfColumn(u), expected), 0.0, 1e-12) << u;
    EXPECT_EQ(camera.ColumnOfBearing(camera.BearingOfColumn(u)), u);
  }
}

TEST_P(PanoramaCameraRoundTrip, BearingToColumnToBearingIsExact) {
  const PanoramaCamera camera = Camera();
  for (double b = -kPi; b < kPi; b += 0.001) {
    const double x = camera.XOfBearing(b);
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, camera.width);
    EXPECT_NEAR(AngleDifference(camera.BearingOfX(x), b), 0.0, 1e-9);
  }
}

TEST_P(PanoramaCameraRoundTrip, PixelToRayToPixelIsExact) {
  const PanoramaCamera camera = Camera();
  for (int v = 0; v < camera.height; v += 7) {
    for (int u = 0; u < camera.width; u += 13) {
      const double x = u + 0.25, y = v + 0.75;
      const Eigen::Vector3d ray = camera.RayOfPixel(x, y);
      EXPECT_NEAR(ray.norm(), 1.0, 1e-12);
      const auto pixel = camera.PixelOfRay(ray);
      ASSERT_TRUE(pixel.has_value()) << u << "," << v;
      EXPECT_NEAR(pixel->x(), x, 1e-7);
      EXPECT_NEAR(pixel->y(), y, 1e-7);
    }
  }
}

TEST_P(PanoramaCameraRoundTrip, RowsSpanTheElevationRangeTopToBottom) {
  const PanoramaCamera camera = Camera();
  EXPECT_NEAR(camera.ElevationOfY(0.0), camera.max_elevation, 1e-12);
  EXPECT_NEAR(camera.ElevationOfY(camera.height), camera.min_elevation, 1e-12);
  EXPECT_GT(camera.ElevationOfRow(0), camera.ElevationOfRow(camera.height - 1));
}

INSTANTIATE_TEST_SUITE_P(ModelsAndSizes, PanoramaCameraRoundTrip,
                         ::testing::Combine(::testing::Values(PanoramaModel::kCylindrical,
                                                              PanoramaModel::kEquirectangular),
                                            ::testing::Values(64, 360, 2048, 3001),
                                            ::testing::Values(32, 512)));

TEST(PanoramaCamera, CentreColumnLooksForwardAndLeftHalfShowsTheLeft) {
  PanoramaCamera camera;
  camera.width = 2048;
  EXPECT_NEAR(camera.BearingOfX(1024.0), 0.0, 1e-12);
  EXPECT_GT(camera.BearingOfColumn(512), 0.0);   // Left half: positive bearings (left).
  EXPECT_LT(camera.BearingOfColumn(1536), 0.0);  // Right half.
  const Eigen::Vector3d left = camera.RayOfPixel(512.0, camera.height / 2.0);
  EXPECT_NEAR(left.y(), 1.0, 1e-6);  // Robot frame: y is left.
}

TEST(PanoramaCamera, SeamSitsBetweenLastAndFirstColumn) {
  PanoramaCamera camera;
  camera.width = 100;
  EXPECT_EQ(camera.ColumnOfBearing(kPi - 1e-9), 0);
  EXPECT_EQ(camera.ColumnOfBearing(-kPi + 1e-9), 99);
  EXPECT_EQ(camera.ColumnOfBearing(-kPi), 0);  // -pi is the seam itself: first column.
}

TEST(PanoramaCamera, RayOutsideVerticalFieldHasNoPixel) {
  PanoramaCamera camera;
  camera.min_elevation = DegToRad(-30);
  camera.max_elevation = DegToRad(30);
  EXPECT_FALSE(camera.PixelOfRay({1.0, 0.0, 1.0}).has_value());  // 45 deg up.
  EXPECT_FALSE(camera.PixelOfRay({0.0, 0.0, 1.0}).has_value());  // Straight up.
  EXPECT_TRUE(camera.PixelOfRay({1.0, 0.0, 0.5}).has_value());
}

TEST(PanoramaCamera, ValidateReportsEveryViolation) {
  PanoramaCamera camera;
  camera.width = 0;
  camera.height = -3;
  camera.min_elevation = DegToRad(10);
  camera.max_elevation = DegToRad(5);
  const std::string errors = camera.Validate();
  EXPECT_THAT(errors, HasSubstr("PanoramaCamera.width = 0: must be > 0"));
  EXPECT_THAT(errors, HasSubstr("PanoramaCamera.height = -3: must be > 0"));
  EXPECT_THAT(errors, HasSubstr("must be < max_elevation_deg"));
}

TEST(PanoramaModel, ParsesNamesAndRejectsOthersNamingTheKey) {
  EXPECT_EQ(ParsePanoramaModel("equirectangular"), PanoramaModel::kEquirectangular);
  try {
    ParsePanoramaModel("fisheye", "sensors.panorama.model");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("sensors.panorama.model = fisheye"));
    EXPECT_THAT(e.what(), HasSubstr("cylindrical or equirectangular"));
  }
}

}  // namespace
}  // namespace semloc
