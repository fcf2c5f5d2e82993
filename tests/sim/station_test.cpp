// The shipped station scene: annotations agree with the map along the trajectory.

#include <gtest/gtest.h>

#include <filesystem>

#include "core/angles.h"
#include "scenes/scene.h"
#include "sim/simulator.h"
#include "tests/support/test_scenes.h"

namespace semloc::sim {
namespace {

namespace fs = std::filesystem;

TEST(StationScene, AnnotatedBearingsMatchTheMapAtTrajectoryPoses) {
  const fs::path path = fs::path(SEMLOC_SOURCE_DIR) / "scenes" / "station.yaml";
  if (!fs::exists(path)) GTEST_SKIP() << path << " does not exist yet";
  const scenes::SceneDescription scene = scenes::LoadScene(path);
  Simulator simulator(scene);
  std::vector<Pose2> poses = {scene.StartPose()};
  const std::vector<Pose2> trajectory = scene.TrajectoryFramePoses();
  for (size_t i = trajectory.size() / 4; i < trajectory.size() && poses.size() < 4;
       i += std::max<size_t>(1, trajectory.size() / 4)) {
    poses.push_back(trajectory[i]);
  }
  const PanoramaCamera camera = scene.sensors.panorama;
  int visible = 0;
  for (const Pose2& pose : poses) {
    const RenderedFrame frame = simulator.Render(pose, camera);
    testing::MaybeDump(frame.panorama, "station_" + std::to_string(&pose - poses.data()));
    ASSERT_EQ(frame.annotations.landmarks.size(), simulator.object_map().landmarks.size());
    for (const LandmarkAnnotation& annotation : frame.annotations.landmarks) {
      const Landmark* landmark = simulator.object_map().FindInstance(annotation.instance_id);
      ASSERT_NE(landmark, nullptr);
      const double expected = pose.BearingTo(landmark->xyz_world.head<2>());
      EXPECT_LE(std::abs(AngleDifference(annotation.bearing, expected)), DegToRad(0.5))
          << "landmark " << annotation.instance_id << " at pose " << pose.ToString();
      if (annotation.visible_fraction < 0.5) continue;
      ++visible;
      // A mostly visible landmark's map bearing lies within (or just beside) its pixel box.
      const double x = camera.XOfBearing(expected);
      const int u0 = annotation.box[0], u1 = annotation.box[2];
      const bool inside = u0 <= u1 ? (x >= u0 - 2 && x <= u1 + 3) : (x >= u0 - 2 || x <= u1 + 3);
      EXPECT_TRUE(inside) << "landmark " << annotation.instance_id << " (" << annotation.class_name
                          << ") at column " << x << ", box columns " << u0 << ".." << u1
                          << ", pose " << pose.ToString();
    }
  }
  EXPECT_GT(visible, 0);
}

// station.yaml hides one trashcan at (42.0, 21.6) in the back corner of the closed information
// booth: from the start pose it is listed with visible fraction 0, and through the booth's
// doorway (from (49.3, 18.7), looking west) it is seen.
TEST(StationScene, TrashcanInsideTheBoothIsHiddenFromTheStartPose) {
  const fs::path path = fs::path(SEMLOC_SOURCE_DIR) / "scenes" / "station.yaml";
  const scenes::SceneDescription scene = scenes::LoadScene(path);
  Simulator simulator(scene);
  int hidden_id = 0;
  for (const Landmark& l : simulator.object_map().landmarks) {
    if ((l.xyz_world.head<2>() - Eigen::Vector2d(42.0, 21.6)).norm() < 1e-6)
      hidden_id = l.instance_id;
  }
  ASSERT_NE(hidden_id, 0) << "no landmark at (42.0, 21.6) in " << path;
  auto fraction_from = [&](const Pose2& pose) {
    const RenderedFrame frame = simulator.Render(pose, scene.sensors.panorama);
    for (const LandmarkAnnotation& a : frame.annotations.landmarks) {
      if (a.instance_id == hidden_id) return a.visible_fraction;
    }
    ADD_FAILURE() << "landmark " << hidden_id << " not listed";
    return -1.0;
  };
  EXPECT_EQ(fraction_from(scene.StartPose()), 0.0);
  EXPECT_GT(fraction_from(Pose2{49.3, 18.7, kPi}), 0.5);
}

}  // namespace
}  // namespace semloc::sim
