#include "sim/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <tuple>

#include "core/angles.h"
#include "core/annotations.h"
#include "core/error.h"
#include "sim/simulator.h"
#include "tests/support/test_scenes.h"

namespace semloc::sim {
namespace {

using testing::AddLandmark;
using testing::EmptyScene;
using testing::MaybeDump;
using testing::TempDir;
using testing::WriteBoxObj;

constexpr double kCubeDistance = 3.0;  // metres from the camera centre to the cube centre.
constexpr double kCameraHeight = 1.6;

// Distance along `direction` (unit) from `origin` to the axis-aligned box, or +inf.
double RayBoxDistance(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                      const Eigen::Vector3d& box_min, const Eigen::Vector3d& box_max) {
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(direction[axis]) < 1e-12) {
      if (origin[axis] < box_min[axis] || origin[axis] > box_max[axis]) {
        return std::numeric_limits<double>::infinity();
      }
      continue;
    }
    double t0 = (box_min[axis] - origin[axis]) / direction[axis];
    double t1 = (box_max[axis] - origin[axis]) / direction[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  if (t_near > t_far || t_near <= 0.0) return std::numeric_limits<double>::infinity();
  return t_near;
}

PanoramaCamera CameraOf(PanoramaModel model) {
  PanoramaCamera camera;
  camera.model = model;
  return camera;
}

// A scene with one unit cube landmark centred at `bearing_world` (world frame), 3 m from the
// camera centre of a robot at the origin, at camera height.
struct CubeScene {
  scenes::SceneDescription scene = EmptyScene();
  Eigen::Vector3d centre;
  int instance_id = 0;

  // The cube is turned by `yaw` about its centre (yaw = bearing_world: a face looks at the
  // camera).
  CubeScene(double bearing_world, double yaw) {
    const auto folder = TempDir("cube");
    scenes::MeshRef cube{.path = WriteBoxObj(folder, "cube", Eigen::Vector3d::Ones())};
    centre = Eigen::Vector3d(kCubeDistance * std::cos(bearing_world),
                             kCubeDistance * std::sin(bearing_world), kCameraHeight);
    instance_id = AddLandmark(scene, "cube", cube, centre, yaw);
  }
};

class RendererModelTest : public ::testing::TestWithParam<PanoramaModel> {};

TEST_P(RendererModelTest, RangeEqualsAnalyticRayBoxDistanceWithinOneCentimetre) {
  // An oblique view of the cube (two faces visible), from a turned robot.
  const Pose2 pose{0.0, 0.0, 0.4};
  CubeScene cube(pose.yaw + DegToRad(30.0), 0.0);
  World world(cube.scene);
  PanoramaRenderer renderer(world);
  const PanoramaCamera camera = CameraOf(GetParam());
  const Panorama panorama = renderer.Render(pose, kCameraHeight, camera);
  ASSERT_EQ(panorama.Validate(), "");
  MaybeDump(panorama, "cube_range_" + ToString(camera.model));

  const Eigen::Vector3d origin(pose.x, pose.y, kCameraHeight);
  const Eigen::Matrix3d R_world_camera =
      Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5);
  long hits = 0, within = 0, within_mm = 0, background_wrong = 0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d ray = R_world_camera * camera.RayOfPixel(u + 0.5, v + 0.5);
      const double expected = RayBoxDistance(origin, ray, cube.centre - half, cube.centre + half);
      const float range = panorama.range.at(u, v);
      if (std::isfinite(expected)) {
        ++hits;
        if (std::abs(range - expected) <= 0.01) ++within;
        if (std::abs(range - expected) <= 0.001) ++within_mm;
      } else if (std::isfinite(range)) {
        ++background_wrong;
      }
    }
  }
  ASSERT_GT(hits, 1000);
  EXPECT_GE(static_cast<double>(within) / hits, 0.99) << within << " of " << hits;
  // Away from the silhouette the range is exact to a millimetre (the resampling moves each
  // sample along the surface to the panorama pixel's own ray).
  EXPECT_GE(static_cast<double>(within_mm) / hits, 0.98) << within_mm << " of " << hits;
  // Only silhouette pixels may disagree about hitting the cube at all.
  EXPECT_LT(background_wrong, hits / 100);
}

TEST_P(RendererModelTest, SamePoseRendersByteIdenticalImagesAndAnnotations) {
  CubeScene cube(DegToRad(20.0), 0.0);
  testing::AddBox(cube.scene, Eigen::Vector3d(0.2, 6, 4), Eigen::Vector3d(-4, 0, 2), "brick");
  Simulator simulator(cube.scene);
  const PanoramaCamera camera = CameraOf(GetParam());
  const Pose2 pose{0.3, -0.2, 0.7};
  const RenderedFrame first = simulator.Render(pose, camera);
  simulator.Render(Pose2{1.0, 1.0, -2.0}, camera);  // something else in between.
  const RenderedFrame second = simulator.Render(pose, camera);
  EXPECT_TRUE(first.panorama.rgb == second.panorama.rgb);
  EXPECT_TRUE(first.panorama.range == second.panorama.range);
  EXPECT_TRUE(first.panorama.class_id == second.panorama.class_id);
  EXPECT_TRUE(first.panorama.instance_id == second.panorama.instance_id);
  EXPECT_EQ(AnnotationsToJson(first.annotations), AnnotationsToJson(second.annotations));
}

INSTANTIATE_TEST_SUITE_P(BothModels, RendererModelTest,
                         ::testing::Values(PanoramaModel::kCylindrical,
                                           PanoramaModel::kEquirectangular),
                         [](const auto& info) { return ToString(info.param); });

// (model, bearing of the cube in the robot frame in degrees, robot yaw in degrees).
using ColumnCase = std::tuple<PanoramaModel, double, double>;
class CubeColumnTest : public ::testing::TestWithParam<ColumnCase> {};

TEST_P(CubeColumnTest, CubeAppearsAtTheColumnsOfItsBearings) {
  const auto [model, bearing_deg, yaw_deg] = GetParam();
  const double bearing = DegToRad(bearing_deg);
  const Pose2 pose{0.0, 0.0, WrapAngle(DegToRad(yaw_deg))};
  CubeScene cube(pose.yaw + bearing, pose.yaw + bearing);
  Simulator simulator(cube.scene);
  const PanoramaCamera camera = CameraOf(model);
  const RenderedFrame frame = simulator.Render(pose, camera);
  MaybeDump(frame.panorama,
            "cube_column_" + ToString(model) + "_" + std::to_string(static_cast<int>(bearing_deg)));

  // The centre column at the horizon shows the cube.
  const int centre_column = camera.ColumnOfBearing(bearing);
  const int horizon_row = static_cast<int>(std::floor(camera.YOfElevation(0.0)));
  EXPECT_EQ(frame.panorama.instance_id.at(centre_column, horizon_row), cube.instance_id);
  EXPECT_EQ(frame.panorama.class_id.at(centre_column, horizon_row), 1);

  // The silhouette spans the bearings of the front face's vertical edges.
  // (The cube's face looks at the camera.)
  const double half_angle = std::atan2(0.5, kCubeDistance - 0.5);
  ASSERT_EQ(frame.annotations.landmarks.size(), 1u);
  const LandmarkAnnotation& annotation = frame.annotations.landmarks[0];
  const int expected_u0 = camera.ColumnOfBearing(bearing + half_angle);
  const int expected_u1 = camera.ColumnOfBearing(bearing - half_angle);
  auto circular_distance = [&](int a, int b) {
    const int d = std::abs(a - b) % camera.width;
    return std::min(d, camera.width - d);
  };
  EXPECT_LE(circular_distance(annotation.box[0], expected_u0), 1) << annotation.box[0];
  EXPECT_LE(circular_distance(annotation.box[2], expected_u1), 1) << annotation.box[2];
  if (std::abs(bearing_deg) == 180.0) {
    EXPECT_LT(annotation.box[2], annotation.box[0]) << "the box must wrap across the seam";
  } else {
    EXPECT_LT(annotation.box[0], annotation.box[2]);
  }

  // Every cube pixel lies in the box's columns, and carries the cube's class.
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      if (frame.panorama.instance_id.at(u, v) != cube.instance_id) {
        ASSERT_EQ(frame.panorama.class_id.at(u, v), 0);
        continue;
      }
      ASSERT_EQ(frame.panorama.class_id.at(u, v), 1);
      ASSERT_LE(circular_distance(u, centre_column),
                circular_distance(expected_u0, centre_column) + 1);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BearingsAndModels, CubeColumnTest,
                         ::testing::Combine(::testing::Values(PanoramaModel::kCylindrical,
                                                              PanoramaModel::kEquirectangular),
                                            ::testing::Values(0.0, 90.0, -90.0, 180.0),
                                            ::testing::Values(0.0, 123.0)),
                         [](const auto& info) {
                           auto name = [](double deg) {
                             return (deg < 0 ? "minus" : "") +
                                    std::to_string(static_cast<int>(std::abs(deg)));
                           };
                           return ToString(std::get<0>(info.param)) + "_bearing_" +
                                  name(std::get<1>(info.param)) + "_yaw_" +
                                  name(std::get<2>(info.param));
                         });

TEST(PanoramaRenderer, RenderIntoReusedImagesEqualsAFreshRender) {
  CubeScene cube(DegToRad(40.0), 0.3);
  World world(cube.scene);
  PanoramaRenderer renderer(world);
  PanoramaCamera small;
  small.width = 512;
  small.height = 128;
  const Pose2 pose{0.2, 0.1, -0.4};
  Panorama reused;
  renderer.RenderInto(Pose2{1, 1, 1}, kCameraHeight, small, reused);  // other size, other pose.
  renderer.RenderInto(pose, kCameraHeight, PanoramaCamera{}, reused);
  const Panorama fresh = renderer.Render(pose, kCameraHeight, PanoramaCamera{});
  ASSERT_EQ(reused.Validate(), "");
  EXPECT_TRUE(reused.rgb == fresh.rgb);
  EXPECT_TRUE(reused.range == fresh.range);
  EXPECT_TRUE(reused.class_id == fresh.class_id);
  EXPECT_TRUE(reused.instance_id == fresh.instance_id);
}

TEST(PanoramaRenderer, RejectsInvalidOptions) {
  World world(EmptyScene());
  RendererOptions options;
  options.side_views = 5;
  EXPECT_THROW(PanoramaRenderer(world, options), InputError);
}

TEST(PanoramaRenderer, NothingHitGivesInfiniteRangeAndZeroIds) {
  World world(EmptyScene());
  PanoramaRenderer renderer(world);
  PanoramaCamera camera;
  camera.width = 256;
  camera.height = 64;
  const Panorama panorama = renderer.Render(Pose2{}, kCameraHeight, camera);
  for (float r : panorama.range.data) ASSERT_TRUE(std::isinf(r) && r > 0);
  for (auto id : panorama.instance_id.data) ASSERT_EQ(id, 0);
  for (auto id : panorama.class_id.data) ASSERT_EQ(id, 0);
}

TEST(PanoramaRenderer, WideElevationRangeUsesUpAndDownViewsWithExactRange) {
  // A camera seeing +-70 degrees needs the up and down views; a floor and ceiling box test it.
  scenes::SceneDescription scene = EmptyScene();
  testing::AddBox(scene, Eigen::Vector3d(20, 20, 0.2), Eigen::Vector3d(0, 0, -0.1));  // floor
  testing::AddBox(scene, Eigen::Vector3d(20, 20, 0.2), Eigen::Vector3d(0, 0, 4.1));   // ceiling
  World world(scene);
  PanoramaRenderer renderer(world);
  PanoramaCamera camera;
  camera.width = 1024;
  camera.height = 512;
  camera.model = PanoramaModel::kEquirectangular;
  camera.min_elevation = DegToRad(-70);
  camera.max_elevation = DegToRad(70);
  const Panorama panorama = renderer.Render(Pose2{0.5, 0.5, 0.3}, kCameraHeight, camera);
  MaybeDump(panorama, "floor_ceiling");
  long checked = 0, within = 0;
  for (int v = 0; v < camera.height; ++v) {
    const double elevation = camera.ElevationOfRow(v);
    if (std::abs(elevation) < DegToRad(30)) continue;  // walls are 10 m away, floor is near.
    const double height = elevation > 0 ? 4.0 - kCameraHeight : kCameraHeight;
    const double expected = height / std::abs(std::sin(elevation));
    for (int u = 0; u < camera.width; ++u) {
      ++checked;
      if (std::abs(panorama.range.at(u, v) - expected) <= 0.01) ++within;
    }
  }
  EXPECT_GE(static_cast<double>(within) / checked, 0.999) << within << " of " << checked;
}

}  // namespace
}  // namespace semloc::sim
