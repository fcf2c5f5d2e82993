#include "sim/episode.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.h"
#include "core/error.h"
#include "core/odometry.h"
#include "scenes/scene.h"

namespace semloc::sim {
namespace {

const std::string kStation = std::string(SEMLOC_SOURCE_DIR) + "/scenes/station.yaml";

// The station without odometry noise, so dead reckoning over a step's readings is exact.
scenes::SceneDescription ExactOdometryStation() {
  return scenes::LoadScene(
      kStation, {.overrides = {"robot.odometry.sigma_v=0", "robot.odometry.sigma_w_deg=0"}});
}

EpisodeOptions Small(int steps) {
  return EpisodeOptions{.num_steps = steps, .seed = 3, .width = 256, .height = 64};
}

double PositionGap(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

TEST(Episode, AFrameIsTheSameWhetherMadeInSequenceOrAlone) {
  const scenes::SceneDescription scene = scenes::LoadScene(kStation);
  Episode sequence(scene, Small(4));
  std::vector<Frame> frames;
  while (auto f = sequence.Next()) frames.push_back(std::move(*f));
  ASSERT_EQ(frames.size(), 4u);
  Episode alone(scene, Small(4));
  const Frame third = alone.FrameAt(3);
  EXPECT_EQ(third.index, 2);
  EXPECT_EQ(third.panorama.rgb.data, frames[2].panorama.rgb.data);
  EXPECT_EQ(third.timestamp, frames[2].timestamp);
  ASSERT_EQ(third.odometry.size(), frames[2].odometry.size());
  EXPECT_EQ(third.odometry.back().v, frames[2].odometry.back().v);
  EXPECT_TRUE(frames[0].odometry.empty());
}

TEST(Episode, SkippingTheLasersLeavesTheDegradedImagesAsTheyAre) {
  const scenes::SceneDescription scene = scenes::LoadScene(kStation);
  EpisodeOptions with = Small(2);
  EpisodeOptions without = with;
  without.cast_lasers = false;
  Episode a(scene, with), b(scene, without);
  const Frame fa = a.FrameAt(2), fb = b.FrameAt(2);
  ASSERT_EQ(fa.scans.size(), 1u);  // the station's planar scanner.
  EXPECT_GT(fa.scans[0].points.size(), 100u);
  EXPECT_TRUE(fb.scans.empty());
  EXPECT_EQ(fa.panorama.rgb.data, fb.panorama.rgb.data);
}

TEST(Episode, EachStepsOdometryLeadsFromThePreviousFrameToThisOne) {
  Episode episode(ExactOdometryStation(), Small(5));
  Frame previous = *episode.Next();
  while (auto frame = episode.Next()) {
    ASSERT_GE(frame->odometry.size(), 2u);
    EXPECT_NEAR(frame->odometry.back().timestamp, frame->timestamp, 1e-9);
    const Pose2 reckoned = DeadReckon(previous.T_world_robot, frame->odometry).back();
    EXPECT_LT(PositionGap(reckoned, frame->T_world_robot), 1e-6) << "frame " << frame->index;
    EXPECT_NEAR(WrapAngle(reckoned.yaw - frame->T_world_robot.yaw), 0.0, 1e-9);
    previous = std::move(*frame);
  }
}

TEST(Episode, AKidnappingCarriesTheRobotWhileTheOdometryReportsAnOrdinaryStep) {
  EpisodeOptions options = Small(4);
  options.kidnap_step = 3;
  options.kidnap_jump_frames = 30;
  Episode episode(ExactOdometryStation(), options);
  const Frame f2 = episode.FrameAt(2), f3 = episode.FrameAt(3), f4 = episode.FrameAt(4);
  EXPECT_FALSE(f2.teleported);
  EXPECT_TRUE(f3.teleported);
  EXPECT_EQ(f3.index, 32);
  const Pose2 reckoned = DeadReckon(f2.T_world_robot, f3.odometry).back();
  EXPECT_NEAR(PositionGap(reckoned, f2.T_world_robot), 2.0, 1e-6);  // one frame spacing.
  EXPECT_GT(PositionGap(reckoned, f3.T_world_robot), 5.0);
  // The clock runs on as if the step had been ordinary.
  EXPECT_NEAR(f3.timestamp - f2.timestamp, f2.timestamp - episode.FrameAt(1).timestamp, 1e-9);
  EXPECT_LT(PositionGap(DeadReckon(f3.T_world_robot, f4.odometry).back(), f4.T_world_robot), 1e-6);
}

TEST(Episode, AClosedTrajectoryWrapsAroundTurningOnTheSpotAtTheSeam) {
  const scenes::SceneDescription scene = ExactOdometryStation();
  EpisodeOptions options = Small(4);
  Episode probe(scene, Small(1));
  const int n = probe.trajectory_frames();
  options.first_frame = n - 2;
  Episode episode(scene, options);
  std::vector<Frame> frames;
  while (auto f = episode.Next()) frames.push_back(std::move(*f));
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_EQ(frames[1].index, n - 1);
  EXPECT_EQ(frames[2].index, 0);
  for (size_t k = 1; k < frames.size(); ++k) {
    EXPECT_GT(frames[k].timestamp, frames[k - 1].timestamp);
    const Pose2 reckoned = DeadReckon(frames[k - 1].T_world_robot, frames[k].odometry).back();
    EXPECT_LT(PositionGap(reckoned, frames[k].T_world_robot), 1e-6) << "step " << k + 1;
    EXPECT_NEAR(WrapAngle(reckoned.yaw - frames[k].T_world_robot.yaw), 0.0, 1e-9);
  }
}

TEST(Episode, RefusesMoreStepsThanAnOpenTrajectoryHas) {
  scenes::SceneDescription scene = scenes::LoadScene(kStation);
  scene.trajectory->waypoints.pop_back();  // no longer closed.
  try {
    Episode episode(scene, Small(1000));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("EpisodeOptions.num_steps = 1000 from frame 0"));
  }
}

TEST(EpisodeOptions, ReportsEveryViolation) {
  const EpisodeOptions options{.first_frame = -1, .num_steps = -2, .kidnap_step = 1, .width = 0};
  const std::string errors = options.Validate();
  EXPECT_THAT(errors, ::testing::HasSubstr("first_frame = -1"));
  EXPECT_THAT(errors, ::testing::HasSubstr("num_steps = -2"));
  EXPECT_THAT(errors, ::testing::HasSubstr("kidnap_step = 1"));
  EXPECT_THAT(errors, ::testing::HasSubstr("width = 0"));
}

}  // namespace
}  // namespace semloc::sim
