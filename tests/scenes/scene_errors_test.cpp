// Scene errors: every problem reported with file:line, key, value and what was expected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/angles.h"
#include "core/error.h"
#include "scenes/scene.h"
#include "tests/scenes/scene_test_util.h"

namespace semloc::scenes {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using namespace semloc::scenes::test_util;  // NOLINT: test helpers.

// --- errors ------------------------------------------------------------------------------------

TEST(SceneErrors, ReportsUnknownTopLevelKeyWithFileAndLine) {
  EXPECT_THAT(LoadError("errors/unknown_key.yaml"),
              HasSubstr("unknown_key.yaml:4: objetcs: unknown key; known keys of a scene: "
                        "format, name, include, floor"));
}

TEST(SceneErrors, StopsCountingAnAliasBombAtTheNodeLimit) {
  EXPECT_THAT(LoadError("errors/alias_bomb.yaml"),
              HasSubstr("alias_bomb.yaml:4: x5[1][7][8][6][5][6] = more than 200000 nodes: at "
                        "most 200000 nodes in one file (each use of an alias counts its nodes "
                        "again)"));
}

TEST(SceneErrors, ReportsNestingPastTheDepthLimit) {
  EXPECT_THAT(LoadError("errors/deep_nesting.yaml"),
              HasSubstr("= nested 65 deep: at most 64 levels of nesting"));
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

}  // namespace
}  // namespace semloc::scenes
