// The scene keys of the robot, its odometry and clutter (scenes/README.md), and a settled scene
// written back with SceneToYaml.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "core/angles.h"
#include "core/error.h"
#include "scenes/scene.h"
#include "sim/odometry.h"
#include "sim/robot.h"
#include "sim/settling.h"
#include "tests/support/scene_files.h"

namespace semloc::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kAssets = SEMLOC_SOURCE_DIR "/scenes/assets/";

fs::path WriteRobotScene(const std::string& name, const std::string& text) {
  return test_support::WriteTempFile("semloc_sim_motion_test", name, text);
}

std::string Header() {
  return "format: semloc-scene/1\nname: motion-keys\nfloor: {min: [0, 0], max: [4, 4]}\n"
         "ceiling_height: 3\nclasses:\n  mug: {mesh: " +
         kAssets + "mug.obj}\n";
}

std::string RobotSceneError(const std::string& name, const std::string& text) {
  return test_support::SceneLoadError(WriteRobotScene(name, text));
}

TEST(SceneKeys, RobotFootprintWheelBaseAndOdometryReachTheRobotModel) {
  const scenes::SceneDescription scene = scenes::LoadScene(WriteRobotScene(
      "robot.yaml", Header() + "robot: {camera_height: 1.2, footprint_radius: 0.25, wheel_base: "
                               "0.4, odometry: {rate_hz: 20, sigma_v: 0.03, sigma_w_deg: 2}}\n"));
  const RobotModel& robot = scene.robot;
  EXPECT_EQ(robot.camera_height_m, 1.2);
  EXPECT_EQ(robot.footprint_radius_m, 0.25);
  EXPECT_EQ(robot.wheel_base_m, 0.4);
  EXPECT_EQ(robot.odometry.rate_hz, 20.0);
  EXPECT_EQ(robot.odometry.sigma_v_mps, 0.03);
  EXPECT_NEAR(robot.odometry.sigma_w_radps, DegToRad(2.0), 1e-15);
}

TEST(SceneKeys, ReportsBadRobotAndClutterValuesWithFileAndLine) {
  const std::string error = RobotSceneError(
      "bad.yaml", Header() +
                      "robot: {footprint_radius: 0, odometry: {sigma_v: -1}}\n"
                      "clutter:\n"
                      "  - {class: mugg, region: {min: [1, 1], max: [2, 2]}, drop_z: 1}\n"
                      "  - {class: mug, mesh: a.obj, region: {min: [1, 1], max: [2, 2]}, "
                      "drop_z: 1}\n"
                      "  - {class: mug, region: {min: [1, 1], max: [9, 2]}, drop_z: 5, "
                      "orientation: sideways}\n");
  EXPECT_THAT(error, HasSubstr("bad.yaml:7: robot.footprint_radius = 0: expected a number > 0"));
  EXPECT_THAT(error, HasSubstr("bad.yaml:7: robot.odometry.sigma_v = -1: expected a number >= 0"));
  EXPECT_THAT(error,
              HasSubstr("bad.yaml:9: clutter[0].class = mugg: expected one of the classes: mug"));
  EXPECT_THAT(error, HasSubstr("bad.yaml:10: clutter[1]"));
  EXPECT_THAT(error, HasSubstr("exactly one of class: NAME or mesh: FILE"));
  EXPECT_THAT(error, HasSubstr("clutter[2].region.max = [9, 2]: expected a point on the floor"));
  EXPECT_THAT(error, HasSubstr("clutter[2].drop_z = 5: expected a number > 0 and below"));
  EXPECT_THAT(error, HasSubstr("clutter[2].orientation = sideways: expected random or upright"));
}

// A settled scene written with SceneToYaml loads back with the clutter at its resting poses
// (roll and pitch included) and no clutter left to settle.
TEST(SceneKeys, SettledClutterRoundTripsThroughSceneToYaml) {
  const scenes::SceneDescription scene = scenes::LoadScene(WriteRobotScene(
      "clutter.yaml", Header() +
                          "clutter:\n"
                          "  - {class: mug, count: 2, region: {min: [1, 1], max: [3, 3]}, "
                          "drop_z: 0.3}\n"
                          "  - {mesh: " +
                          kAssets +
                          "cup.obj, region: {min: [1, 1], max: [3, 3]}, drop_z: 0.5, "
                          "orientation: upright, scale: 1.5}\n"));
  ASSERT_EQ(scene.clutter.size(), 2u);
  EXPECT_EQ(scene.clutter[0].count, 2);
  EXPECT_FALSE(scene.clutter[0].upright);
  EXPECT_TRUE(scene.clutter[1].upright);
  EXPECT_EQ(scene.clutter[1].scale, 1.5);
  // Unsettled clutter round-trips as clutter.
  EXPECT_EQ(scenes::LoadScene(WriteRobotScene("unsettled.yaml", scenes::SceneToYaml(scene)))
                .clutter.size(),
            2u);

  std::mt19937_64 rng(3);
  const SettlingResult settled = SettleClutter(scene, SettlingOptions{}, rng);
  ASSERT_TRUE(settled.at_rest);
  const scenes::SceneDescription reloaded =
      scenes::LoadScene(WriteRobotScene("settled.yaml", scenes::SceneToYaml(settled.scene)));
  EXPECT_TRUE(reloaded.clutter.empty());
  ASSERT_EQ(reloaded.objects.size(), 2u);
  ASSERT_EQ(reloaded.distractors.size(), 1u);
  std::vector<scenes::Placement> expected, actual;
  for (const auto& o : settled.scene.objects) expected.push_back(o.placement);
  for (const auto& d : settled.scene.distractors) expected.push_back(d.placement);
  for (const auto& o : reloaded.objects) actual.push_back(o.placement);
  for (const auto& d : reloaded.distractors) actual.push_back(d.placement);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR((actual[i].xyz - expected[i].xyz).norm(), 0.0, 1e-12) << i;
    EXPECT_NEAR(AngleDifference(actual[i].yaw, expected[i].yaw), 0.0, 1e-12) << i;
    EXPECT_NEAR(AngleDifference(actual[i].pitch, expected[i].pitch), 0.0, 1e-12) << i;
    EXPECT_NEAR(AngleDifference(actual[i].roll, expected[i].roll), 0.0, 1e-12) << i;
    EXPECT_EQ(actual[i].scale, expected[i].scale) << i;
  }
}

}  // namespace
}  // namespace semloc::sim
