#include "sim/robot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.h"
#include "core/error.h"
#include "scenes/scene.h"

namespace semloc::sim {
namespace {

using ::testing::HasSubstr;

const char* const kStationYaml = SEMLOC_SOURCE_DIR "/scenes/station.yaml";
const char* const kOfficeYaml = SEMLOC_SOURCE_DIR "/scenes/office.yaml";

std::string DriveError(const scenes::SceneDescription& scene) {
  try {
    DriveTrajectory(scene);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// Must show: the robot follows the shipped station trajectory without collision, frames
// where the scene puts them.
TEST(DriveTrajectory, FollowsTheStationTrajectoryWithoutCollision) {
  const scenes::SceneDescription scene = scenes::LoadScene(kStationYaml);
  const RobotPath path = DriveTrajectory(scene);
  const std::vector<Pose2> expected = scene.TrajectoryFramePoses();
  ASSERT_EQ(path.frames.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR(path.frames[k].T_world_robot.x, expected[k].x, 1e-12);
    EXPECT_NEAR(path.frames[k].T_world_robot.y, expected[k].y, 1e-12);
    EXPECT_NEAR(path.frames[k].T_world_robot.yaw, expected[k].yaw, 1e-12);
    if (k > 0) {
      EXPECT_GT(path.frames[k].timestamp, path.frames[k - 1].timestamp);
    }
  }
  EXPECT_NEAR(path.length, 178.0, 1e-9);
  // Four 90-degree turns, each at 2 v / wheel_base = 4 rad/s.
  EXPECT_NEAR(path.duration, 178.0 + (4 * kPi / 2) / 4.0, 1e-9);
}

TEST(DriveTrajectory, FollowsTheOfficeTrajectoryWithoutCollision) {
  const scenes::SceneDescription scene = scenes::LoadScene(kOfficeYaml);
  EXPECT_EQ(DriveError(scene), "");
}

TEST(DriveTrajectory, OdometryReadingsAreAtTheConfiguredRateAndCoverOneMotionEach) {
  const scenes::SceneDescription scene = scenes::LoadScene(kStationYaml);
  const RobotPath path = DriveTrajectory(scene, DriveOptions{.check_collisions = false});
  double longest = 0.0;
  for (std::size_t i = 1; i < path.odometry.size(); ++i) {
    const OdometrySample& sample = path.odometry[i];
    longest = std::max(longest, sample.timestamp - path.odometry[i - 1].timestamp);
    // Either a straight drive at the trajectory speed or a turn on the spot.
    EXPECT_TRUE((sample.v == 1.0 && sample.w == 0.0) || (sample.v == 0.0 && sample.w != 0.0))
        << "reading " << i;
  }
  EXPECT_LE(longest, 1.0 / scene.robot.odometry.rate_hz + 1e-9);
  EXPECT_NEAR(path.odometry.back().timestamp, path.duration, 1e-12);
  for (const RobotFrame& frame : path.frames) {
    EXPECT_NEAR(path.odometry[frame.odometry_index].timestamp, frame.timestamp, 1e-12);
  }
}

// Must show: a trajectory through a wall is rejected, naming the segment and what it hits.
TEST(DriveTrajectory, RejectsATrajectoryThroughTheInformationBoothNamingTheSegment) {
  scenes::SceneDescription scene = scenes::LoadScene(kStationYaml);
  // x = 42.5 misses the posters on the booth's faces (at x = 44 and y = 20.5).
  scene.trajectory->waypoints = {{8, 12}, {42.5, 12}, {42.5, 29}, {49.3, 29}};
  const std::string error = DriveError(scene);
  EXPECT_THAT(error, HasSubstr("station.yaml: trajectory.waypoints[1]..[2]: the robot (radius "
                               "0.30 m) hits structure[15] info_booth.obj (station.yaml:"));
  // The booth's south wall is at y = 18.5; the first contact is there.
  EXPECT_THAT(error, HasSubstr("at (42."));
  EXPECT_THAT(error, HasSubstr(", 18."));
  EXPECT_THAT(error, ::testing::Not(HasSubstr("waypoints[0]..[1]")));
  EXPECT_THAT(error, ::testing::Not(HasSubstr("waypoints[2]..[3]")));
}

TEST(DriveTrajectory, RejectsAPathThatGrazesAPillarWithTheFootprint) {
  scenes::SceneDescription scene = scenes::LoadScene(kStationYaml);
  // The pilaster at x = 33 on the south wall; a lane 0.5 m off the wall brushes it.
  scene.trajectory->waypoints = {{8, 1.2}, {40, 1.2}};
  EXPECT_THAT(DriveError(scene),
              HasSubstr("trajectory.waypoints[0]..[1]: the robot (radius 0.30 m) hits"));
}

TEST(DriveTrajectory, RejectsAnInvalidRobotNamingEveryBadValue) {
  scenes::SceneDescription scene = scenes::LoadScene(kStationYaml);
  scene.robot.footprint_radius_m = 0.0;
  scene.robot.odometry.rate_hz = -1.0;
  const std::string error = DriveError(scene);
  EXPECT_THAT(error, HasSubstr("RobotModel.footprint_radius_m = 0"));
  EXPECT_THAT(error, HasSubstr("RobotModel.odometry.rate_hz = -1"));
}

TEST(DriveOptions, ValidateNamesBadValues) {
  EXPECT_THAT(DriveOptions{.collision_step_m = 0.0}.Validate(),
              HasSubstr("DriveOptions.collision_step_m = 0"));
  EXPECT_EQ(DriveOptions{}.Validate(), "");
  EXPECT_THROW(
      DriveTrajectory(scenes::LoadScene(kStationYaml), DriveOptions{.collision_step_m = -1}),
      InputError);
}

}  // namespace
}  // namespace semloc::sim
