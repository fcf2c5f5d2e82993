// SceneToYaml round trips, and the shipped scenes.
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
  EXPECT_EQ(a.ceiling_height_m, b.ceiling_height_m);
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
  EXPECT_EQ(a.robot.camera_height_m, b.robot.camera_height_m);
  EXPECT_EQ(a.robot.footprint_radius_m, b.robot.footprint_radius_m);
  EXPECT_EQ(a.robot.wheel_base_m, b.robot.wheel_base_m);
  EXPECT_EQ(a.robot.odometry.rate_hz, b.robot.odometry.rate_hz);
  EXPECT_EQ(a.robot.odometry.sigma_v_mps, b.robot.odometry.sigma_v_mps);
  EXPECT_NEAR(a.robot.odometry.sigma_w_radps, b.robot.odometry.sigma_w_radps, kAngle);
  EXPECT_EQ(a.robot_start.x, b.robot_start.x);
  EXPECT_EQ(a.robot_start.y, b.robot_start.y);
  EXPECT_NEAR(AngleDifference(a.robot_start.yaw, b.robot_start.yaw), 0.0, kAngle);
  ASSERT_EQ(a.trajectory.has_value(), b.trajectory.has_value());
  if (a.trajectory) {
    EXPECT_EQ(a.trajectory->waypoints, b.trajectory->waypoints);
    EXPECT_EQ(a.trajectory->speed_mps, b.trajectory->speed_mps);
    EXPECT_EQ(a.trajectory->frame_spacing_m, b.trajectory->frame_spacing_m);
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
  EXPECT_EQ(a.degradations.exposure_time_s, b.degradations.exposure_time_s);
  EXPECT_EQ(a.degradations.gaussian_sigma, b.degradations.gaussian_sigma);
  EXPECT_EQ(a.degradations.lighting_variation, b.degradations.lighting_variation);
  EXPECT_EQ(a.degradations.lighting_cycles, b.degradations.lighting_cycles);
  EXPECT_EQ(a.detector_settings, b.detector_settings);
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
// class. docs/formats.md names the classes but no counts, so every class needs at least one
// landmark.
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
