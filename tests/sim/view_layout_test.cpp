#include "sim/internal/view_layout.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numeric>
#include <tuple>

#include "core/angles.h"

namespace semloc::sim::internal {
namespace {

// (side views, model, elevation limit in degrees).
using LayoutCase = std::tuple<int, PanoramaModel, double>;
class ViewLayoutTest : public ::testing::TestWithParam<LayoutCase> {
 protected:
  PanoramaCamera Camera() const {
    PanoramaCamera camera;
    camera.width = 720;
    camera.height = 240;
    camera.model = std::get<1>(GetParam());
    camera.min_elevation = -DegToRad(std::get<2>(GetParam()));
    camera.max_elevation = DegToRad(std::get<2>(GetParam()));
    return camera;
  }
  ViewLayout Layout() const {
    ViewLayoutOptions options;
    options.side_views = std::get<0>(GetParam());
    return MakeViewLayout(Camera(), options);
  }
};

TEST_P(ViewLayoutTest, EveryPanoramaPixelTakesItsValueFromExactlyOneAtlasPixel) {
  const PanoramaCamera camera = Camera();
  const ViewLayout layout = Layout();
  const std::uint64_t total =
      std::accumulate(layout.atlas_weights.begin(), layout.atlas_weights.end(), std::uint64_t{0});
  EXPECT_EQ(total, static_cast<std::uint64_t>(camera.width) * camera.height);
}

TEST_P(ViewLayoutTest, NearestAtlasPixelLooksAlongThePanoramaPixelsRay) {
  const PanoramaCamera camera = Camera();
  const ViewLayout layout = Layout();
  const int up_down = std::get<2>(GetParam()) > 60.0 ? 2 : 0;  // max_side_elevation.
  EXPECT_EQ(layout.views.size(), static_cast<size_t>(std::get<0>(GetParam()) + up_down));
  double worst_px = 0.0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const cv::Vec2s xy = layout.nearest_xy.at<cv::Vec2s>(v, u);
      const PerspectiveView* view = nullptr;
      for (const PerspectiveView& candidate : layout.views) {
        if (xy[0] >= candidate.atlas_x && xy[0] < candidate.atlas_x + candidate.width) {
          view = &candidate;
        }
      }
      ASSERT_NE(view, nullptr);
      ASSERT_LT(xy[1], view->height);
      // The ray through the atlas pixel's centre, back in the camera frame.
      const Eigen::Vector3d eye((xy[0] - view->atlas_x + 0.5 - view->cx) / view->focal_x_px,
                                (xy[1] + 0.5 - view->cy) / view->focal_y_px, -1.0);
      const Eigen::Vector3d ray = view->R_eye_camera.transpose() * eye.normalized();
      const double angle = std::acos(std::min(1.0, ray.dot(camera.RayOfPixel(u + 0.5, v + 0.5))));
      // In half pixel diagonals at the view centre, where the view's pixels are largest.
      const double half_diagonal = 0.5 * std::hypot(1.0 / view->focal_x_px, 1.0 / view->focal_y_px);
      worst_px = std::max(worst_px, angle / half_diagonal);
    }
  }
  EXPECT_LE(worst_px, 1.0 + 1e-6);
}

TEST_P(ViewLayoutTest, ViewsAreProperRotations) {
  for (const PerspectiveView& view : Layout().views) {
    EXPECT_NEAR(view.R_eye_camera.determinant(), 1.0, 1e-12);
    EXPECT_TRUE((view.R_eye_camera * view.R_eye_camera.transpose())
                    .isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  }
}

INSTANTIATE_TEST_SUITE_P(Layouts, ViewLayoutTest,
                         ::testing::Combine(::testing::Values(4, 6, 8),
                                            ::testing::Values(PanoramaModel::kCylindrical,
                                                              PanoramaModel::kEquirectangular),
                                            ::testing::Values(30.0, 45.0, 60.0, 75.0)),
                         [](const auto& info) {
                           return std::to_string(std::get<0>(info.param)) + "_views_" +
                                  ToString(std::get<1>(info.param)) + "_" +
                                  std::to_string(static_cast<int>(std::get<2>(info.param))) +
                                  "_deg";
                         });

TEST(ViewLayout, UpAndDownViewsTakeOverBeyondTheSideViewLimit) {
  PanoramaCamera camera;
  camera.width = 720;
  camera.height = 480;
  camera.model = PanoramaModel::kEquirectangular;
  camera.min_elevation = DegToRad(-80);
  camera.max_elevation = DegToRad(80);
  ViewLayoutOptions options;
  options.max_side_elevation = DegToRad(45);
  const ViewLayout layout = MakeViewLayout(camera, options);
  ASSERT_EQ(layout.views.size(), 6u);
  const std::uint64_t total =
      std::accumulate(layout.atlas_weights.begin(), layout.atlas_weights.end(), std::uint64_t{0});
  EXPECT_EQ(total, static_cast<std::uint64_t>(camera.width) * camera.height);
  // The top row (80 deg up) samples the up view, the horizon a side view.
  const cv::Vec2s top = layout.nearest_xy.at<cv::Vec2s>(0, 100);
  EXPECT_GE(top[0], layout.views[4].atlas_x);
  EXPECT_LT(top[0], layout.views[4].atlas_x + layout.views[4].width);
  const cv::Vec2s horizon = layout.nearest_xy.at<cv::Vec2s>(camera.height / 2, 100);
  EXPECT_LT(horizon[0], layout.views[4].atlas_x);
}

TEST(ViewLayout, ForwardSideViewLooksAlongTheRobotsX) {
  const ViewLayout layout = MakeViewLayout(PanoramaCamera{}, ViewLayoutOptions{});
  const Eigen::Vector3d eye = layout.views[0].R_eye_camera * Eigen::Vector3d::UnitX();
  EXPECT_TRUE(eye.isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
  const Eigen::Vector3d left = layout.views[0].R_eye_camera * Eigen::Vector3d::UnitY();
  EXPECT_TRUE(left.isApprox(Eigen::Vector3d(-1, 0, 0), 1e-12)) << "robot left is image left";
}

}  // namespace
}  // namespace semloc::sim::internal
