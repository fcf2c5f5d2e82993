// Loading valid scenes: values, defaults, paths, poses, includes and --set overrides.
#include "scenes/scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/angles.h"
#include "core/error.h"
#include "tests/scenes/scene_test_util.h"

namespace semloc::scenes {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using namespace semloc::scenes::test_util;  // NOLINT: test helpers.

// --- Loading a valid scene -------------------------------------------------------------------

TEST(SceneParser, LoadsClassesInOrderWithOneBasedIds) {
  const SceneDescription scene = LoadScene(Data("minimal.yaml"));
  ASSERT_EQ(scene.classes.size(), 2u);
  EXPECT_EQ(scene.classes[0].name, "clock");
  EXPECT_EQ(scene.classes[0].class_id, 1);
  EXPECT_EQ(scene.classes[1].name, "trashcan");
  EXPECT_EQ(scene.classes[1].class_id, 2);
  EXPECT_EQ(scene.classes[1].mesh.up, UpAxis::kY);
  EXPECT_DOUBLE_EQ(scene.classes[1].mesh.scale, 0.5);
}

TEST(SceneParser, ConvertsObjectYawToWrappedRadiansAndKeepsObjectScaleApart) {
  const SceneDescription scene = LoadScene(Data("minimal.yaml"));
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.objects[0].instance_id, 1);
  EXPECT_EQ(scene.objects[1].instance_id, 2);
  EXPECT_EQ(scene.objects[1].class_id, 2);
  EXPECT_NEAR(scene.objects[0].placement.yaw, -kPi / 2, kAngle);  // 270 deg wraps to -90.
  EXPECT_TRUE(scene.objects[0].placement.xyz.isApprox(Eigen::Vector3d(2, 9.9, 2.5)));
  EXPECT_DOUBLE_EQ(scene.objects[1].placement.scale, 2.0);
  EXPECT_DOUBLE_EQ(scene.classes[1].mesh.scale, 0.5);
}

TEST(SceneParser, RecordsFileAndLineOfEachObject) {
  const SceneDescription scene = LoadScene(Data("minimal.yaml"));
  EXPECT_EQ(scene.objects[1].source.ToString(), Data("minimal.yaml") + ":10");
}

TEST(SceneParser, ObjectMapListsClassesAndLandmarks) {
  const ObjectMap map = LoadScene(Data("minimal.yaml")).MakeObjectMap();
  EXPECT_EQ(map.Validate(), "");
  EXPECT_THAT(map.class_names, ::testing::ElementsAre("clock", "trashcan"));
  ASSERT_EQ(map.landmarks.size(), 2u);
  EXPECT_EQ(map.landmarks[1].instance_id, 2);
  EXPECT_EQ(map.landmarks[1].class_id, 2);
  EXPECT_NEAR(map.landmarks[1].xyz_world.x(), 5.0, kMetre);
}

TEST(SceneParser, ClassExtentsComeFromTheClassMeshes) {
  const ObjectMap map =
      LoadScene(fs::path(SEMLOC_SOURCE_DIR) / "scenes" / "station.yaml").MakeObjectMap();
  ASSERT_EQ(map.class_extents.size(), 4u);  // clock, trashcan, payphone, ticket_machine.
  EXPECT_NEAR(map.class_extents[0].bottom_m, -0.5, 0.01);  // clock: bracket below the dial.
  EXPECT_NEAR(map.class_extents[0].top_m, 0.9, 0.01);
  EXPECT_NEAR(map.class_extents[1].bottom_m, 0.0, 0.01);
  EXPECT_NEAR(map.class_extents[1].top_m, 0.9, 0.01);   // trashcan.
  EXPECT_NEAR(map.class_extents[2].top_m, 2.42, 0.01);  // payphone.
}

TEST(SceneParser, ClassExtentsAreUnknownWithoutTheMeshCheck) {
  const SceneDescription scene = LoadScene(Data("minimal.yaml"), {.check_meshes = false});
  EXPECT_FALSE(scene.classes.at(0).extent.has_value());
  EXPECT_TRUE(scene.MakeObjectMap().class_extents.empty());
}

TEST(SceneParser, AppliesDocumentedDefaults) {
  const SceneDescription scene = LoadScene(Data("minimal.yaml"));
  EXPECT_FALSE(scene.trajectory.has_value());
  EXPECT_TRUE(scene.structure.empty());
  EXPECT_TRUE(scene.distractors.empty());
  EXPECT_EQ(scene.sensors.panorama.width, 2048);
  EXPECT_EQ(scene.sensors.panorama.model, PanoramaModel::kCylindrical);
  EXPECT_DOUBLE_EQ(scene.lighting.ambient, 0.45);
  EXPECT_DOUBLE_EQ(scene.objects[0].placement.scale, 1.0);
}

TEST(SceneParser, ResolvesRelativeMeshPathsAgainstTheSceneFolder) {
  const SceneDescription scene = LoadScene(Data("minimal.yaml"));
  EXPECT_EQ(scene.classes[0].mesh.path, (DataDir() / "meshes" / "tiny.obj").lexically_normal());
  EXPECT_TRUE(scene.classes[0].mesh.path.is_absolute());
}

TEST(SceneParser, UsesAbsolutePathsAsTheyAre) {
  TempDir dir;
  const std::string mesh = (DataDir() / "meshes" / "tiny.obj").string();
  const fs::path base = dir.Write("base.yaml",
                                  "format: semloc-scene/1\nname: abs-base\n"
                                  "floor: {min: [0, 0], max: [5, 5]}\nceiling_height: 3\n"
                                  "classes:\n  clock: {mesh: " +
                                      mesh + "}\n");
  const fs::path top = dir.Write(
      "sub_top.yaml", "format: semloc-scene/1\nname: abs\ninclude: " + base.string() + "\n");
  const SceneDescription scene = LoadScene(top);
  ASSERT_EQ(scene.classes.size(), 1u);
  EXPECT_EQ(scene.classes[0].mesh.path, fs::path(mesh).lexically_normal());
}

TEST(SceneParser, DerivesDistinctReproducibleSeedsForEntriesWithoutOne) {
  const SceneDescription scene = LoadScene(Data("full.yaml"));
  EXPECT_EQ(scene.structure[0].variation.seed, 7u);  // given.
  EXPECT_NE(scene.objects[0].variation.seed, scene.objects[2].variation.seed);
  EXPECT_EQ(scene.objects[0].variation.seed,
            LoadScene(Data("full.yaml")).objects[0].variation.seed);
  EXPECT_DOUBLE_EQ(scene.objects[0].variation.color_jitter, 0.1);  // scene-wide default.
  EXPECT_DOUBLE_EQ(scene.objects[1].variation.color_jitter, 0.5);  // the entry's own.
  EXPECT_EQ(scene.objects[1].variation.texture_variant, 1);
}

TEST(SceneParser, ReadsBoxStructureWithDefaultMaterial) {
  const SceneDescription scene = LoadScene(Data("full.yaml"));
  ASSERT_EQ(scene.structure.size(), 3u);
  ASSERT_TRUE(scene.structure[1].box_size.has_value());
  EXPECT_FALSE(scene.structure[1].mesh.has_value());
  EXPECT_EQ(scene.structure[1].material, "stone");
  EXPECT_EQ(scene.structure[2].material, "concrete");
  EXPECT_NEAR(scene.structure[1].placement.xyz.z(), 3.25, kMetre);  // the box centre.
  ASSERT_TRUE(scene.structure[0].mesh.has_value());
  EXPECT_DOUBLE_EQ(scene.structure[0].placement.scale, 3.0);
  EXPECT_DOUBLE_EQ(scene.structure[0].mesh->scale, 1.0);
}

TEST(SceneParser, RobotStartsInTheMiddleOfTheFloorWhenNotGiven) {
  TempDir dir;
  const fs::path file = dir.Write("no_start.yaml",
                                  "format: semloc-scene/1\nname: x\n"
                                  "floor: {min: [0, 2], max: [10, 6]}\nceiling_height: 3\n");
  const Pose2 start = LoadScene(file).StartPose();
  EXPECT_NEAR(start.x, 5.0, kMetre);
  EXPECT_NEAR(start.y, 4.0, kMetre);
  EXPECT_NEAR(start.yaw, 0.0, kAngle);
}

TEST(SceneParser, StartPoseIsRobotStartWithoutTrajectory) {
  const SceneDescription scene = LoadScene(Data("minimal.yaml"));
  const Pose2 start = scene.StartPose();
  EXPECT_NEAR(start.x, 3.0, kMetre);
  EXPECT_NEAR(start.y, 4.0, kMetre);
  EXPECT_NEAR(start.yaw, kPi / 2, kAngle);
  EXPECT_DOUBLE_EQ(scene.robot.camera_height_m, 1.5);
}

TEST(SceneParser, StartPoseIsFirstWaypointHeadingToTheSecond) {
  const SceneDescription scene = LoadScene(Data("full.yaml"));
  const Pose2 start = scene.StartPose();
  EXPECT_NEAR(start.x, 1.0, kMetre);
  EXPECT_NEAR(start.y, 1.0, kMetre);
  EXPECT_NEAR(start.yaw, 0.0, kAngle);
  EXPECT_NEAR(scene.robot_start.yaw, -kPi / 2, kAngle);  // robot.start is still parsed.
}

TEST(SceneParser, TrajectoryFramesAreFrameSpacingApartAlongThePath) {
  SceneDescription scene;
  scene.trajectory =
      TrajectorySpec{.waypoints = {{0, 0}, {10, 0}, {10, 5}}, .frame_spacing_m = 2.0};
  const std::vector<Pose2> poses = scene.TrajectoryFramePoses();
  ASSERT_EQ(poses.size(), 8u);  // s = 0, 2, ..., 14 of a 15 m path.
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double s = 2.0 * static_cast<double>(i);
    const Eigen::Vector2d expected = s <= 10 ? Eigen::Vector2d(s, 0) : Eigen::Vector2d(10, s - 10);
    EXPECT_NEAR(poses[i].x, expected.x(), 1e-9) << i;
    EXPECT_NEAR(poses[i].y, expected.y(), 1e-9) << i;
  }
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const double step = std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
    if (i == 6) continue;  // frame 6 is past the corner at s = 10, so the chord is shorter.
    EXPECT_NEAR(step, 2.0, 1e-9) << i;
  }
}

TEST(SceneParser, TrajectoryFramesHeadAlongTheCurrentSegment) {
  SceneDescription scene;
  scene.trajectory =
      TrajectorySpec{.waypoints = {{0, 0}, {10, 0}, {10, 5}}, .frame_spacing_m = 2.0};
  const std::vector<Pose2> poses = scene.TrajectoryFramePoses();
  ASSERT_EQ(poses.size(), 8u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(poses[i].yaw, 0.0, kAngle) << i;
  // At the corner (s = 10) the robot already faces along the next segment.
  for (std::size_t i = 5; i < 8; ++i) EXPECT_NEAR(poses[i].yaw, kPi / 2, kAngle) << i;
}

TEST(SceneParser, TrajectoryFramesEndAtTheLastWaypointWhenTheLengthDivides) {
  SceneDescription scene;
  scene.trajectory = TrajectorySpec{.waypoints = {{1, 1}, {1, -5}}, .frame_spacing_m = 2.0};
  const std::vector<Pose2> poses = scene.TrajectoryFramePoses();
  ASSERT_EQ(poses.size(), 4u);
  EXPECT_NEAR(poses.back().y, -5.0, 1e-9);
  EXPECT_NEAR(poses.back().yaw, -kPi / 2, kAngle);
}

TEST(SceneParser, NoTrajectoryGivesNoFramePoses) {
  EXPECT_TRUE(LoadScene(Data("minimal.yaml")).TrajectoryFramePoses().empty());
}

// --- include -----------------------------------------------------------------------------------

TEST(SceneInclude, MergesMapsWithTheIncludingFileWinning) {
  const SceneDescription scene = LoadScene(Data("variant.yaml"));
  EXPECT_EQ(scene.name, "variant");
  EXPECT_DOUBLE_EQ(scene.ceiling_height_m, 8.0);        // from base.
  EXPECT_DOUBLE_EQ(scene.robot.camera_height_m, 1.2);   // variant wins.
  EXPECT_NEAR(scene.robot_start.x, 4.0, kMetre);        // robot merged key by key.
  EXPECT_DOUBLE_EQ(scene.lighting.ambient, 0.6);        // variant wins.
  EXPECT_DOUBLE_EQ(scene.lighting.sun_intensity, 0.5);  // base kept.
}

TEST(SceneInclude, MergesClassesByNameKeepingFirstAppearanceIds) {
  const SceneDescription scene = LoadScene(Data("variant.yaml"));
  ASSERT_EQ(scene.classes.size(), 3u);
  EXPECT_EQ(scene.classes[0].name, "clock");
  EXPECT_EQ(scene.classes[1].name, "trashcan");
  EXPECT_EQ(scene.classes[2].name, "payphone");
  EXPECT_EQ(scene.classes[2].class_id, 3);
  EXPECT_DOUBLE_EQ(scene.classes[0].mesh.scale, 2.0);  // variant's scale, base's mesh.
  EXPECT_EQ(scene.classes[0].mesh.path, (DataDir() / "meshes" / "tiny.obj").lexically_normal());
}

TEST(SceneInclude, AppendsObjectsDistractorsAndStructureAfterTheIncludedOnes) {
  const SceneDescription scene = LoadScene(Data("variant.yaml"));
  ASSERT_EQ(scene.objects.size(), 4u);
  EXPECT_EQ(scene.objects[0].class_name, "clock");
  EXPECT_EQ(scene.objects[1].class_name, "trashcan");
  EXPECT_EQ(scene.objects[2].class_name, "payphone");
  EXPECT_EQ(scene.objects[3].instance_id, 4);
  EXPECT_EQ(scene.distractors.size(), 1u);
  EXPECT_EQ(scene.structure.size(), 1u);
  EXPECT_THAT(scene.objects[0].source.file, HasSubstr("base.yaml"));
}

TEST(SceneInclude, ReplacesTheTrajectoryWhole) {
  const SceneDescription scene = LoadScene(Data("variant.yaml"));
  ASSERT_TRUE(scene.trajectory.has_value());
  ASSERT_EQ(scene.trajectory->waypoints.size(), 2u);
  EXPECT_NEAR(scene.trajectory->waypoints[0].x(), 5.0, kMetre);
  EXPECT_DOUBLE_EQ(scene.trajectory->speed_mps, 1.0);  // base's speed 2 is not merged in.
}

TEST(SceneInclude, ResolvesIncludedPathsAgainstTheirOwnFolder) {
  const SceneDescription scene = LoadScene(Data("variant.yaml"));
  const fs::path tiny = (DataDir() / "meshes" / "tiny.obj").lexically_normal();
  EXPECT_EQ(scene.classes[1].mesh.path, tiny);  // base.yaml writes ../meshes/tiny.obj.
  EXPECT_EQ(scene.classes[2].mesh.path, tiny);  // variant.yaml writes meshes/tiny.obj.
  EXPECT_EQ(scene.distractors[0].mesh.path, tiny);
}

TEST(SceneInclude, ReportsACycleWithTheChainOfFiles) {
  const std::string a = Data("cycle_a.yaml");
  const std::string b = Data("cycle_b.yaml");
  EXPECT_THAT(LoadError("cycle_a.yaml"),
              HasSubstr(b + ":3: include = cycle_a.yaml: " + a + " includes " + b + " includes " +
                        a + ": include cycle"));
}

TEST(SceneInclude, ReportsAMissingIncludeAtTheIncludingLine) {
  EXPECT_THAT(LoadError("errors/missing_include.yaml"),
              HasSubstr("missing_include.yaml:3: include = no_such_base.yaml: included file not "
                        "found: " +
                        (DataDir() / "errors" / "no_such_base.yaml").string()));
}

TEST(SceneOverrides, SetReplacesANestedKeyForOneRun) {
  LoadSceneOptions options;
  options.overrides = {"robot.camera_height=1.2", "robot.start.yaw_deg=0",
                       "lighting={ambient: 0.3}"};
  const SceneDescription scene =
      LoadScene((fs::path(SEMLOC_SOURCE_DIR) / "tests/scenes/data/minimal.yaml").string(), options);
  EXPECT_DOUBLE_EQ(scene.robot.camera_height_m, 1.2);
  EXPECT_DOUBLE_EQ(scene.robot_start.yaw, 0.0);
  EXPECT_DOUBLE_EQ(scene.robot_start.x, 3.0);  // Siblings of an overridden key stay.
  EXPECT_DOUBLE_EQ(scene.lighting.ambient, 0.3);
}

TEST(SceneOverrides, BadOverridesAreNamedAfterTheFlag) {
  LoadSceneOptions options;
  options.overrides = {"robot.camera_height", "robot.camera_height=-1", "robot.cam=1"};
  try {
    LoadScene((fs::path(SEMLOC_SOURCE_DIR) / "tests/scenes/data/minimal.yaml").string(), options);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("--set = robot.camera_height: expected KEY=VALUE"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("--set:1: robot.camera_height = -1"));
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr("--set: robot.cam: unknown key; known keys of robot"));
  }
}

}  // namespace
}  // namespace semloc::scenes
