#include "scenes/scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/angles.h"
#include "core/error.h"

namespace semloc::scenes {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr double kMetre = 1e-9;   // positions are copied, not computed: nanometres.
constexpr double kAngle = 1e-12;  // radians; degrees -> radians -> degrees costs a few ulps.

fs::path DataDir() { return fs::path(SEMLOC_SOURCE_DIR) / "tests" / "scenes" / "data"; }
std::string Data(const std::string& name) { return (DataDir() / name).string(); }

// The message LoadScene throws for a data file, or "" if it loads.
std::string LoadError(const std::string& name, bool check_meshes = true) {
  try {
    LoadScene(Data(name), LoadSceneOptions{.check_meshes = check_meshes});
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// A fresh folder under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            (std::string("semloc_scene_test_") + info->test_suite_name() + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path Write(const std::string& name, const std::string& text) const {
    const fs::path file = path_ / name;
    std::ofstream(file) << text;
    return file;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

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
  EXPECT_DOUBLE_EQ(scene.robot.camera_height, 1.5);
}

TEST(SceneParser, StartPoseIsFirstWaypointHeadingToTheSecond) {
  const SceneDescription scene = LoadScene(Data("full.yaml"));
  const Pose2 start = scene.StartPose();
  EXPECT_NEAR(start.x, 1.0, kMetre);
  EXPECT_NEAR(start.y, 1.0, kMetre);
  EXPECT_NEAR(start.yaw, 0.0, kAngle);
  EXPECT_NEAR(scene.robot.start.yaw, -kPi / 2, kAngle);  // robot.start is still parsed.
}

TEST(SceneParser, TrajectoryFramesAreFrameSpacingApartAlongThePath) {
  SceneDescription scene;
  scene.trajectory = TrajectorySpec{.waypoints = {{0, 0}, {10, 0}, {10, 5}}, .frame_spacing = 2.0};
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
  scene.trajectory = TrajectorySpec{.waypoints = {{0, 0}, {10, 0}, {10, 5}}, .frame_spacing = 2.0};
  const std::vector<Pose2> poses = scene.TrajectoryFramePoses();
  ASSERT_EQ(poses.size(), 8u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(poses[i].yaw, 0.0, kAngle) << i;
  // At the corner (s = 10) the robot already faces along the next segment.
  for (std::size_t i = 5; i < 8; ++i) EXPECT_NEAR(poses[i].yaw, kPi / 2, kAngle) << i;
}

TEST(SceneParser, TrajectoryFramesEndAtTheLastWaypointWhenTheLengthDivides) {
  SceneDescription scene;
  scene.trajectory = TrajectorySpec{.waypoints = {{1, 1}, {1, -5}}, .frame_spacing = 2.0};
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
  EXPECT_DOUBLE_EQ(scene.ceiling_height, 8.0);          // from base.
  EXPECT_DOUBLE_EQ(scene.robot.camera_height, 1.2);     // variant wins.
  EXPECT_NEAR(scene.robot.start.x, 4.0, kMetre);        // robot merged key by key.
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
  EXPECT_DOUBLE_EQ(scene.trajectory->speed, 1.0);  // base's speed 2 is not merged in.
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

// --- errors ------------------------------------------------------------------------------------

TEST(SceneErrors, ReportsUnknownTopLevelKeyWithFileAndLine) {
  EXPECT_THAT(LoadError("errors/unknown_key.yaml"),
              HasSubstr("unknown_key.yaml:4: objetcs: unknown key; known keys of a scene: "
                        "format, name, include, floor"));
}

TEST(SceneErrors, ReportsUnknownNestedKeyWithItsPath) {
  EXPECT_THAT(LoadError("errors/unknown_key.yaml"),
              HasSubstr("unknown_key.yaml:6: robot.strat: unknown key; known keys of robot: "
                        "camera_height, start"));
}

TEST(SceneErrors, ReportsWrongTypeWithWhatWasExpected) {
  EXPECT_THAT(
      LoadError("errors/wrong_type.yaml"),
      HasSubstr("wrong_type.yaml:4: ceiling_height = high: expected a number > 0 (metres)"));
}

TEST(SceneErrors, ReportsNotANumberInAVector) {
  EXPECT_THAT(LoadError("errors/nan.yaml"),
              HasSubstr("nan.yaml:11: objects[3].xyz = [.nan, 2, 0.5]: expected three finite "
                        "numbers (metres)"));
}

TEST(SceneErrors, ReportsInfiniteNumber) {
  EXPECT_THAT(LoadError("errors/infinite.yaml"),
              HasSubstr("infinite.yaml:4: ceiling_height = .inf: expected a finite number > 0 "
                        "(metres)"));
}

TEST(SceneErrors, ReportsNegativeBoxSize) {
  EXPECT_THAT(LoadError("errors/negative_size.yaml"),
              HasSubstr("negative_size.yaml:6: structure[0].box = [1, -2, 3]: expected three "
                        "numbers > 0 (metres)"));
}

TEST(SceneErrors, ReportsZeroScale) {
  EXPECT_THAT(LoadError("errors/zero_scale.yaml"),
              HasSubstr("zero_scale.yaml:8: objects[0].scale = 0: expected a number > 0"));
}

TEST(SceneErrors, ReportsUnknownClassListingTheKnownOnes) {
  EXPECT_THAT(LoadError("errors/unknown_class.yaml"),
              HasSubstr("unknown_class.yaml:9: objects[0].class = clok: expected one of the "
                        "classes: clock, trashcan"));
}

TEST(SceneErrors, ReportsUnknownUpAxis) {
  EXPECT_THAT(LoadError("errors/unknown_up.yaml"),
              HasSubstr("unknown_up.yaml:6: classes.clock.up = x: expected z or y"));
}

TEST(SceneErrors, ReportsMissingRequiredKeys) {
  const std::string message = LoadError("errors/missing_required.yaml");
  EXPECT_THAT(message, HasSubstr("missing_required.yaml:1: name: missing; expected"));
  EXPECT_THAT(message, HasSubstr("missing_required.yaml:1: floor: missing; expected"));
  EXPECT_THAT(message, HasSubstr("missing_required.yaml:1: ceiling_height: missing; expected"));
}

TEST(SceneErrors, ReportsMissingFormat) {
  TempDir dir;
  const fs::path file = dir.Write("no_format.yaml", "name: x\n");
  try {
    LoadScene(file);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("no_format.yaml:1: format: missing; expected "
                                        "semloc-scene/1"));
  }
}

TEST(SceneErrors, ReportsFloorMinNotBelowMax) {
  EXPECT_THAT(LoadError("errors/floor_inverted.yaml"),
              HasSubstr("floor_inverted.yaml:3: floor.min = [0, 10]: expected x and y each less "
                        "than floor.max = [20, 5]"));
}

TEST(SceneErrors, ReportsRobotStartOutsideTheFloor) {
  EXPECT_THAT(LoadError("errors/start_off_floor.yaml"),
              HasSubstr("start_off_floor.yaml:5: robot.start.xy = [25, 5]: expected a point on "
                        "the floor [0, 20] x [0, 10]"));
}

TEST(SceneErrors, ReportsWaypointOutsideTheFloor) {
  EXPECT_THAT(LoadError("errors/waypoint_off_floor.yaml"),
              HasSubstr("waypoint_off_floor.yaml:5: trajectory.waypoints[2] = [19, 12]: expected "
                        "a point on the floor"));
}

TEST(SceneErrors, ReportsMissingMeshAtTheEntryNamingIt) {
  EXPECT_THAT(LoadError("errors/missing_mesh.yaml"),
              HasSubstr("missing_mesh.yaml:6: classes.clock.mesh = ../meshes/no_such_mesh.obj: "
                        "mesh file not found (" +
                        (DataDir() / "meshes" / "no_such_mesh.obj").string() + ")"));
}

TEST(SceneErrors, SkipsMeshFilesWhenNotChecking) {
  EXPECT_EQ(LoadError("errors/missing_mesh.yaml", /*check_meshes=*/false), "");
}

TEST(SceneErrors, ReportsMeshPathThatIsNotARegularFile) {
  EXPECT_THAT(LoadError("errors/unreadable_mesh.yaml"),
              HasSubstr("unreadable_mesh.yaml:6: distractors[0].mesh = ../meshes/not_a_file.obj: "
                        "mesh path is not a regular file"));
}

TEST(SceneErrors, ReportsMeshThatAssimpRejects) {
  EXPECT_THAT(LoadError("errors/broken_mesh.yaml"),
              HasSubstr("broken_mesh.yaml:6: structure[0].mesh = ../meshes/broken.obj: "));
  EXPECT_THAT(LoadError("errors/broken_mesh.yaml"), HasSubstr("broken.obj)"));
}

TEST(SceneErrors, ReportsDuplicateKeys) {
  EXPECT_THAT(LoadError("errors/duplicate_key.yaml"),
              HasSubstr("duplicate_key.yaml:5: ceiling_height: duplicate key"));
}

TEST(SceneErrors, ReportsStructureWithBothMeshAndBox) {
  EXPECT_THAT(LoadError("errors/mesh_and_box.yaml"),
              HasSubstr("mesh_and_box.yaml:6: structure[0] = {mesh: ../meshes/tiny.obj, box: "
                        "[1, 1, 1], xyz: [1, 1, 0.5]}: expected either mesh or box, not both"));
}

TEST(SceneErrors, ReportsUnknownBoxMaterialAndMeshKeysOnABox) {
  const std::string message = LoadError("errors/mesh_and_box.yaml");
  EXPECT_THAT(message, HasSubstr("mesh_and_box.yaml:7: structure[1].material = gold: expected "
                                 "brick, concrete"));
  EXPECT_THAT(message, HasSubstr("mesh_and_box.yaml:7: structure[1].up: unknown key; known keys "
                                 "of a box structure element: box, xyz, yaw_deg, material, "
                                 "variation"));
}

TEST(SceneErrors, ReportsClassNamesThatAreNotLowercaseIdentifiers) {
  EXPECT_THAT(LoadError("errors/bad_class_name.yaml"),
              HasSubstr("bad_class_name.yaml:6: classes.Ticket-Machine = Ticket-Machine: "
                        "expected a class name: a lowercase letter"));
}

TEST(SceneErrors, ChecksTheFormatOfIncludedFiles) {
  EXPECT_THAT(LoadError("errors/include_wrong_format.yaml"),
              HasSubstr("old_format.yaml:1: format = semloc-scene/0: expected semloc-scene/1"));
}

TEST(SceneErrors, ReportsCameraAboveTheCeiling) {
  EXPECT_THAT(LoadError("errors/camera_above_ceiling.yaml"),
              HasSubstr("camera_above_ceiling.yaml:5: robot.camera_height = 2.5: expected a "
                        "number > 0 and below ceiling_height (2) (metres)"));
}

TEST(SceneErrors, ReportsEveryProblemOfAFileInOneMessage) {
  try {
    LoadScene(Data("errors/many_errors.yaml"));
    FAIL() << "no error";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_THAT(message, HasSubstr(":4: ceiling_height = -3: expected a number > 0 (metres)"));
    EXPECT_THAT(message, HasSubstr(":6: classes.clock.up = sideways: expected z or y"));
    EXPECT_THAT(message, HasSubstr(":8: objects[0].colour: unknown key; known keys of an object"));
    EXPECT_THAT(message, HasSubstr(":8: objects[0].xyz = [1, 2]: expected a list of three "
                                   "numbers (metres)"));
    EXPECT_THAT(message, HasSubstr(":9: objects[1].class = mug: expected one of the classes: "
                                   "clock"));
    EXPECT_THAT(message, HasSubstr(":10: trajectory.speed = 0: expected a number > 0 (m/s)"));
    EXPECT_THAT(message, HasSubstr(":10: trajectory.waypoints = [[1, 1]]: expected a list of at "
                                   "least two [x, y] points (metres)"));
    EXPECT_THAT(message,
                HasSubstr(":12: sensors.panorama.width = 0: expected a whole number >= 1"));
    EXPECT_THAT(message, HasSubstr(":12: sensors.panorama.model = fisheye: expected cylindrical "
                                   "or equirectangular"));
    EXPECT_THAT(message, HasSubstr(":13: sensors.laser: unknown key; known keys of sensors: "
                                   "panorama"));
    EXPECT_EQ(error.problems().size(), 10u) << message;
  }
}

TEST(SceneErrors, ReportsYamlSyntaxErrorsWithLine) {
  TempDir dir;
  const fs::path file =
      dir.Write("syntax.yaml", "format: semloc-scene/1\nname: x\nfloor: {min: [0, 0]\n");
  try {
    LoadScene(file);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("syntax.yaml:"));
    EXPECT_THAT(error.what(), HasSubstr("invalid YAML"));
  }
}

TEST(SceneErrors, ReportsAMissingSceneFile) {
  EXPECT_THAT(LoadError("no_such_scene.yaml"), HasSubstr("no_such_scene.yaml: cannot read scene "
                                                         "file"));
}

// --- SceneToYaml -------------------------------------------------------------------------------

void ExpectSameVariation(const Variation& a, const Variation& b) {
  EXPECT_DOUBLE_EQ(a.color_jitter, b.color_jitter);
  EXPECT_EQ(a.texture_variant, b.texture_variant);
  EXPECT_EQ(a.seed, b.seed);
}

void ExpectSamePlacement(const Placement& a, const Placement& b) {
  EXPECT_TRUE(a.xyz == b.xyz) << a.xyz.transpose() << " vs " << b.xyz.transpose();
  EXPECT_NEAR(AngleDifference(a.yaw, b.yaw), 0.0, kAngle);
  EXPECT_DOUBLE_EQ(a.scale, b.scale);
}

void ExpectSameMesh(const MeshRef& a, const MeshRef& b) {
  EXPECT_EQ(a.path, b.path);
  EXPECT_DOUBLE_EQ(a.scale, b.scale);
  EXPECT_EQ(a.up, b.up);
}

// Equal in every resolved value; source locations differ by design.
void ExpectSameScene(const SceneDescription& a, const SceneDescription& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_TRUE(a.floor_min == b.floor_min);
  EXPECT_TRUE(a.floor_max == b.floor_max);
  EXPECT_EQ(a.ceiling_height, b.ceiling_height);
  ExpectSameVariation(a.variation, b.variation);
  ASSERT_EQ(a.structure.size(), b.structure.size());
  for (std::size_t i = 0; i < a.structure.size(); ++i) {
    EXPECT_EQ(a.structure[i].mesh.has_value(), b.structure[i].mesh.has_value());
    if (a.structure[i].mesh && b.structure[i].mesh) {
      ExpectSameMesh(*a.structure[i].mesh, *b.structure[i].mesh);
    }
    EXPECT_EQ(a.structure[i].box_size.has_value(), b.structure[i].box_size.has_value());
    if (a.structure[i].box_size && b.structure[i].box_size) {
      EXPECT_TRUE(*a.structure[i].box_size == *b.structure[i].box_size);
    }
    EXPECT_EQ(a.structure[i].material, b.structure[i].material);
    ExpectSamePlacement(a.structure[i].placement, b.structure[i].placement);
    ExpectSameVariation(a.structure[i].variation, b.structure[i].variation);
  }
  ASSERT_EQ(a.classes.size(), b.classes.size());
  for (std::size_t i = 0; i < a.classes.size(); ++i) {
    EXPECT_EQ(a.classes[i].name, b.classes[i].name);
    EXPECT_EQ(a.classes[i].class_id, b.classes[i].class_id);
    ExpectSameMesh(a.classes[i].mesh, b.classes[i].mesh);
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].class_name, b.objects[i].class_name);
    EXPECT_EQ(a.objects[i].class_id, b.objects[i].class_id);
    EXPECT_EQ(a.objects[i].instance_id, b.objects[i].instance_id);
    ExpectSamePlacement(a.objects[i].placement, b.objects[i].placement);
    ExpectSameVariation(a.objects[i].variation, b.objects[i].variation);
  }
  ASSERT_EQ(a.distractors.size(), b.distractors.size());
  for (std::size_t i = 0; i < a.distractors.size(); ++i) {
    ExpectSameMesh(a.distractors[i].mesh, b.distractors[i].mesh);
    ExpectSamePlacement(a.distractors[i].placement, b.distractors[i].placement);
    ExpectSameVariation(a.distractors[i].variation, b.distractors[i].variation);
  }
  EXPECT_EQ(a.robot.camera_height, b.robot.camera_height);
  EXPECT_EQ(a.robot.start.x, b.robot.start.x);
  EXPECT_EQ(a.robot.start.y, b.robot.start.y);
  EXPECT_NEAR(AngleDifference(a.robot.start.yaw, b.robot.start.yaw), 0.0, kAngle);
  ASSERT_EQ(a.trajectory.has_value(), b.trajectory.has_value());
  if (a.trajectory) {
    EXPECT_EQ(a.trajectory->waypoints, b.trajectory->waypoints);
    EXPECT_EQ(a.trajectory->speed, b.trajectory->speed);
    EXPECT_EQ(a.trajectory->frame_spacing, b.trajectory->frame_spacing);
  }
  const PanoramaCamera& pa = a.sensors.panorama;
  const PanoramaCamera& pb = b.sensors.panorama;
  EXPECT_EQ(pa.width, pb.width);
  EXPECT_EQ(pa.height, pb.height);
  EXPECT_EQ(pa.model, pb.model);
  EXPECT_NEAR(pa.min_elevation, pb.min_elevation, kAngle);
  EXPECT_NEAR(pa.max_elevation, pb.max_elevation, kAngle);
  EXPECT_TRUE(a.lighting.sun_direction == b.lighting.sun_direction);
  EXPECT_EQ(a.lighting.sun_intensity, b.lighting.sun_intensity);
  EXPECT_EQ(a.lighting.ambient, b.lighting.ambient);
}

SceneDescription RoundTrip(const SceneDescription& scene, const TempDir& dir) {
  return LoadScene(dir.Write("resolved.yaml", SceneToYaml(scene)));
}

TEST(SceneToYaml, RoundTripsEveryKey) {
  TempDir dir;
  const SceneDescription scene = LoadScene(Data("full.yaml"));
  ExpectSameScene(scene, RoundTrip(scene, dir));
}

TEST(SceneToYaml, RoundTripsAMergedInclude) {
  TempDir dir;
  const SceneDescription scene = LoadScene(Data("variant.yaml"));
  ExpectSameScene(scene, RoundTrip(scene, dir));
}

TEST(SceneToYaml, WritesTheSameTextTwice) {
  TempDir dir;
  const SceneDescription scene = LoadScene(Data("full.yaml"));
  const std::string text = SceneToYaml(scene);
  EXPECT_EQ(text, SceneToYaml(scene));
  EXPECT_EQ(text, SceneToYaml(RoundTrip(scene, dir)));
}

TEST(SceneToYaml, WritesAbsoluteMeshPathsAndNoInclude) {
  const std::string text = SceneToYaml(LoadScene(Data("variant.yaml")));
  EXPECT_THAT(text, HasSubstr((DataDir() / "meshes" / "tiny.obj").lexically_normal().string()));
  EXPECT_THAT(text, Not(HasSubstr("include")));
  EXPECT_THAT(text, HasSubstr("format: semloc-scene/1"));
}

// --- shipped scenes ----------------------------------------------------------------------------

// Loads a shipped scene with its meshes and checks that it has at least `min_landmarks` of each
// class. DESIGN.md names the classes but no counts, so every class needs at least one landmark.
void ExpectShippedScene(const std::string& file,
                        const std::vector<std::pair<std::string, int>>& min_landmarks) {
  const SceneDescription scene = LoadScene(fs::path(SEMLOC_SOURCE_DIR) / file);
  const ObjectMap map = scene.MakeObjectMap();
  EXPECT_EQ(map.Validate(), "");
  for (const auto& [name, min_count] : min_landmarks) {
    const std::optional<int> id = map.ClassId(name);
    ASSERT_TRUE(id.has_value()) << name;
    EXPECT_GE(static_cast<int>(map.OfClass(*id).size()), min_count) << name;
  }
}

TEST(ShippedScenes, StationLoadsWithMeshesAndHasTheDesignLandmarks) {
  if (!fs::exists(fs::path(SEMLOC_SOURCE_DIR) / "scenes/station.yaml")) {
    GTEST_SKIP() << "scenes/station.yaml is not written yet";
  }
  ExpectShippedScene("scenes/station.yaml",
                     {{"clock", 1}, {"trashcan", 1}, {"payphone", 1}, {"ticket_machine", 1}});
}

TEST(ShippedScenes, OfficeLoadsWithMeshesAndHasTheDesignLandmarks) {
  if (!fs::exists(fs::path(SEMLOC_SOURCE_DIR) / "scenes/office.yaml")) {
    GTEST_SKIP() << "scenes/office.yaml is not written yet";
  }
  ExpectShippedScene("scenes/office.yaml", {{"bookshelf", 1},
                                            {"pc_table", 1},
                                            {"air_cleaner", 1},
                                            {"wash_stand", 1},
                                            {"printer", 1},
                                            {"mug", 1},
                                            {"cup", 1},
                                            {"monitor", 1},
                                            {"clock", 1},
                                            {"door_handle", 1},
                                            {"ski_boot", 1}});
}

}  // namespace
}  // namespace semloc::scenes

namespace semloc::scenes {
namespace {

TEST(SceneOverrides, SetReplacesANestedKeyForOneRun) {
  LoadSceneOptions options;
  options.overrides = {"robot.camera_height=1.2", "robot.start.yaw_deg=0",
                       "lighting={ambient: 0.3}"};
  const SceneDescription scene =
      LoadScene((fs::path(SEMLOC_SOURCE_DIR) / "tests/scenes/data/minimal.yaml").string(), options);
  EXPECT_DOUBLE_EQ(scene.robot.camera_height, 1.2);
  EXPECT_DOUBLE_EQ(scene.robot.start.yaw, 0.0);
  EXPECT_DOUBLE_EQ(scene.robot.start.x, 3.0);  // Siblings of an overridden key stay.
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
