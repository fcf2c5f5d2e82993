#include "localization/grid_localizer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/bearings.h"
#include "core/error.h"
#include "localization/metrics.h"
#include "scenes/scene.h"

namespace semloc::localization {
namespace {

scenes::SceneDescription Office() {
  scenes::LoadSceneOptions options;
  options.check_meshes = false;
  return scenes::LoadScene(std::string(SEMLOC_SOURCE_DIR) + "/scenes/office.yaml", options);
}

// Oracle bearings: every landmark within `range_m` of the pose, bearing of its map position
// with N(0, sigma^2) noise. Seed 001's camera sits on the robot's vertical axis.
LabelledBearings OracleBearings(const ObjectMap& map, const Pose2& pose, double sigma,
                                double range_m, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, sigma);
  LabelledBearings bearings;
  for (const Landmark& l : map.landmarks) {
    const Eigen::Vector2d xy = l.xyz_world.head<2>();
    if ((xy - Eigen::Vector2d(pose.x, pose.y)).norm() > range_m) continue;
    bearings.push_back({l.class_id, WrapAngle(pose.BearingTo(xy) + noise(rng)), 1.0});
  }
  return bearings;
}

TEST(GridLocalizer, OfficeOracleBearingsWithOneDegreeNoiseGiveCentimetreAndSubDegreeErrors) {
  const scenes::SceneDescription scene = Office();
  const ObjectMap map = scene.MakeObjectMap();
  GridLocalizer localizer(GridLocalizerOptions{}, map, scene.floor_min, scene.floor_max);
  std::mt19937_64 rng(2024);
  const std::vector<Pose2> poses = scene.TrajectoryFramePoses();
  ASSERT_GE(poses.size(), 10u);
  double position = 0.0, heading = 0.0, ms = 0.0;
  for (const Pose2& truth : poses) {
    const GridLocalizerResult result =
        localizer.Locate(OracleBearings(map, truth, DegToRad(1.0), 15.0, rng));
    const PoseError error = ComputePoseError(result.best.pose, truth);
    position += error.position_m / poses.size();
    heading += error.heading / poses.size();
    ms = std::max(ms, result.ms);
  }
  RecordProperty("mean_position_error_m", std::to_string(position));
  RecordProperty("mean_heading_error_deg", std::to_string(RadToDeg(heading)));
  std::printf("office, %zu poses: mean position error %.3f m, heading %.3f deg, max %.1f ms\n",
              poses.size(), position, RadToDeg(heading), ms);
  EXPECT_LE(position, 0.10);
  EXPECT_LE(heading, DegToRad(1.0));
}

TEST(GridLocalizer, ExactBearingsGiveThePoseToAMillimetre) {
  const scenes::SceneDescription scene = Office();
  const ObjectMap map = scene.MakeObjectMap();
  GridLocalizer localizer(GridLocalizerOptions{}, map, scene.floor_min, scene.floor_max);
  std::mt19937_64 rng(1);
  const Pose2 truth{3.33, 6.71, DegToRad(-123.4)};
  const GridLocalizerResult result = localizer.Locate(OracleBearings(map, truth, 0.0, 15.0, rng));
  EXPECT_NEAR(result.best.pose.x, truth.x, 1e-3);
  EXPECT_NEAR(result.best.pose.y, truth.y, 1e-3);
  EXPECT_NEAR(AngleDifference(result.best.pose.yaw, truth.yaw), 0.0, DegToRad(0.05));
  EXPECT_EQ(result.best.num_inliers, result.num_measurements);
  EXPECT_EQ(result.cost_map.size(), 100u * 100u);
}

TEST(GridLocalizer, NoInstanceTakesTwoMeasurements) {
  ObjectMap map;
  map.class_names = {"a"};
  map.landmarks = {{1, 1, {5, 0, 0}, 0}, {2, 1, {0, 5, 0}, 0}};
  GridLocalizer localizer(GridLocalizerOptions{}, map, {-1, -1}, {6, 6});
  // Both measurements point at landmark 1 from the origin.
  const GridPose pose = localizer.Evaluate({0, 0, 0}, {{1, 0.0, 1.0}, {1, 0.001, 1.0}});
  EXPECT_EQ(pose.num_inliers, 1);
  EXPECT_THAT(pose.association, ::testing::UnorderedElementsAre(0, 1));
}

TEST(GridLocalizer, ARangeEstimateOnlyTakesInstancesAtThatRange) {
  ObjectMap map;
  map.class_names = {"a"};
  map.landmarks = {{1, 1, {2, 0, 0}, 0}, {2, 1, {0, 6, 0}, 0}};
  GridLocalizer localizer(GridLocalizerOptions{}, map, {-1, -1}, {7, 7});
  // Pointing at landmark 1 (2 m away) but estimated 6 m away: nothing at that range there.
  const GridPose far = localizer.Evaluate({0, 0, 0}, {{1, 0.0, 1.0, 6.0}});
  EXPECT_EQ(far.num_inliers, 0);
  const GridPose near = localizer.Evaluate({0, 0, 0}, {{1, 0.0, 1.0, 2.5}});
  EXPECT_EQ(near.association, std::vector<int>{1});
  // Facing landmark 2 the 6 m estimate fits, and the search finds that heading.
  const GridPose turned = localizer.Evaluate({0, 0, DegToRad(90.0)}, {{1, 0.0, 1.0, 6.0}});
  EXPECT_EQ(turned.association, std::vector<int>{2});
}

TEST(GridLocalizer, WithoutARangeToleranceRangesAreIgnored) {
  ObjectMap map;
  map.class_names = {"a"};
  map.landmarks = {{1, 1, {2, 0, 0}, 0}};
  GridLocalizerOptions options;
  options.range_tolerance = std::numeric_limits<double>::infinity();
  GridLocalizer localizer(options, map, {-1, -1}, {3, 3});
  EXPECT_EQ(localizer.Evaluate({0, 0, 0}, {{1, 0.0, 1.0, 6.0}}).num_inliers, 1);
}

TEST(GridLocalizer, SymmetricMapReturnsTheMirrorPoseAsRunnerUp) {
  // Point-symmetric about (5, 5): the pose turned by 180 deg about the centre fits equally.
  ObjectMap map;
  map.class_names = {"a", "b"};
  map.landmarks = {
      {1, 1, {1, 1, 0}, 0}, {2, 1, {9, 9, 0}, 0}, {3, 2, {1, 9, 0}, 0}, {4, 2, {9, 1, 0}, 0}};
  GridLocalizer localizer(GridLocalizerOptions{}, map, {0, 0}, {10, 10});
  std::mt19937_64 rng(3);
  const Pose2 truth{3.0, 4.0, 0.5};
  const GridLocalizerResult result = localizer.Locate(OracleBearings(map, truth, 0.0, 20.0, rng));
  ASSERT_FALSE(result.runner_ups.empty());
  std::vector<Pose2> two = {result.best.pose, result.runner_ups.front().pose};
  std::sort(two.begin(), two.end(), [](const Pose2& a, const Pose2& b) { return a.x < b.x; });
  EXPECT_NEAR(two[0].x, 3.0, 0.01);
  EXPECT_NEAR(two[1].x, 7.0, 0.01);
  EXPECT_NEAR(two[1].y, 6.0, 0.01);
}

TEST(GridLocalizer, SoftHeatmapPeaksLocalizeLikeTheirBearings) {
  const scenes::SceneDescription scene = Office();
  const ObjectMap map = scene.MakeObjectMap();
  GridLocalizer localizer(GridLocalizerOptions{}, map, scene.floor_min, scene.floor_max);
  std::mt19937_64 rng(8);
  const Pose2 truth{6.2, 3.1, DegToRad(40)};
  // Keep peaks of one class at least 3 deg apart, as the heatmap's resolution requires.
  LabelledBearings bearings = OracleBearings(map, truth, 0.0, 15.0, rng);
  const auto heatmaps =
      HeatmapsFromBearings(bearings, static_cast<int>(map.class_names.size()), 720, DegToRad(1.0));
  const GridLocalizerResult result = localizer.Locate(heatmaps, 0.5, DegToRad(3.0));
  const PoseError error = ComputePoseError(result.best.pose, truth);
  EXPECT_LT(error.position_m, 0.10);
  EXPECT_LT(error.heading, DegToRad(1.0));
}

TEST(GridLocalizerInput, RejectsBadOptionsAndAMapWithoutLandmarks) {
  ObjectMap empty;
  empty.class_names = {"a"};
  GridLocalizerOptions options;
  options.cell_m = 0.0;
  options.range_tolerance = 0.0;
  try {
    GridLocalizer localizer(options, empty, {0, 0}, {1, 1});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "GridLocalizerOptions.cell_m = 0: must be > 0 (metres)\n"
                 "GridLocalizerOptions.range_tolerance = 0: must be > 0 (infinity: ignore)\n"
                 "ObjectMap: no landmarks: the grid localizer needs at least one");
  }
}

}  // namespace
}  // namespace semloc::localization
