// The `sensors:` laser keys of semloc-scene/1 (scenes/README.md).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/angles.h"
#include "core/error.h"
#include "scenes/scene.h"
#include "tests/support/box_room.h"

namespace semloc::scenes {
namespace {

using sim::testing::TempDir;
using ::testing::HasSubstr;

std::filesystem::path WriteScene(const std::string& sensors) {
  const std::filesystem::path path = TempDir("scene") / "scene.yaml";
  std::ofstream(path) << "format: semloc-scene/1\n"
                         "name: laser-keys\n"
                         "floor: {min: [0, 0], max: [10, 10]}\n"
                         "ceiling_height: 3\n"
                         "sensors:\n"
                      << sensors;
  return path;
}

std::string ErrorOf(const std::filesystem::path& path) {
  try {
    LoadScene(path);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

const char* kAllLasers =
    "  laser_2d:\n"
    "    fov_deg: 180\n"
    "    resolution_deg: 0.5\n"
    "    mount_height: 0.4\n"
    "    scan_rate_hz: 25\n"
    "    min_range: 0.1\n"
    "    max_range: 20\n"
    "    noise: {range_sigma: 0.01, dropout_probability: 0.02, max_range_probability: 0.001,\n"
    "            angular_jitter_deg: 0.05, no_return_as_max_range: true}\n"
    "  laser_3d: {beams: 32, columns: 2048, min_elevation_deg: -30, max_elevation_deg: 10,\n"
    "             mount_height: 2.0, rotation_rate_hz: 20, max_range: 80}\n"
    "  tilting_laser: {pan_min_deg: -20, pan_max_deg: 25, min_elevation_deg: -30,\n"
    "                  max_elevation_deg: 15, mount_height: 1.1, max_range: 25}\n";

TEST(SceneLaserKeys, ReadsEveryLaserKey) {
  const SceneDescription scene = LoadScene(WriteScene(kAllLasers));
  ASSERT_TRUE(scene.sensors.laser_2d.has_value());
  const PlanarLaserModel& planar = *scene.sensors.laser_2d;
  EXPECT_NEAR(planar.fov, DegToRad(180.0), 1e-12);
  EXPECT_NEAR(planar.angular_resolution, DegToRad(0.5), 1e-12);
  EXPECT_EQ(planar.NumBeams(), 361);
  EXPECT_EQ(planar.mount_height_m, 0.4);
  EXPECT_EQ(planar.scan_rate_hz, 25.0);
  EXPECT_EQ(planar.range.min_range_m, 0.1);
  EXPECT_EQ(planar.range.max_range_m, 20.0);
  EXPECT_EQ(planar.noise.range_sigma_m, 0.01);
  EXPECT_EQ(planar.noise.dropout_probability, 0.02);
  EXPECT_EQ(planar.noise.max_range_probability, 0.001);
  EXPECT_NEAR(planar.noise.angular_jitter_sigma, DegToRad(0.05), 1e-15);
  EXPECT_TRUE(planar.noise.no_return_as_max_range);
  ASSERT_TRUE(scene.sensors.laser_3d.has_value());
  EXPECT_EQ(scene.sensors.laser_3d->beams, 32);
  EXPECT_EQ(scene.sensors.laser_3d->columns, 2048);
  EXPECT_NEAR(scene.sensors.laser_3d->min_elevation, DegToRad(-30.0), 1e-12);
  EXPECT_EQ(scene.sensors.laser_3d->range.max_range_m, 80.0);
  EXPECT_EQ(scene.sensors.laser_3d->range.min_range_m, SpinningLaserModel{}.range.min_range_m);
  ASSERT_TRUE(scene.sensors.tilting_laser.has_value());
  EXPECT_NEAR(scene.sensors.tilting_laser->pan_max, DegToRad(25.0), 1e-12);
  EXPECT_NEAR(RadToDeg(scene.sensors.tilting_laser->pan_rate), 37.5, 1e-12);  // default.
}

TEST(SceneLaserKeys, ScenesWithoutLasersHaveNone) {
  const SceneDescription scene = LoadScene(WriteScene("  panorama: {width: 512}\n"));
  EXPECT_FALSE(scene.sensors.laser_2d.has_value());
  EXPECT_FALSE(scene.sensors.laser_3d.has_value());
  EXPECT_FALSE(scene.sensors.tilting_laser.has_value());
}

TEST(SceneLaserKeys, ReportsEveryBadValueWithFileAndLine) {
  const std::string error = ErrorOf(WriteScene(
      "  laser_2d: {fov_deg: 400, resolution_deg: 0, min_range: 5, max_range: 2,\n"
      "             noise: {dropout_probability: 0.7, max_range_probability: 0.6}}\n"
      "  laser_3d: {beams: 0, min_elevation_deg: 20, max_elevation_deg: 10, colums: 3}\n"
      "  tilting_laser: {pan_min_deg: 10, pan_max_deg: -10, noise: {range_sigma: -1}}\n"));
  EXPECT_THAT(error, HasSubstr("scene.yaml:6: sensors.laser_2d.fov_deg = 400"));
  EXPECT_THAT(error, HasSubstr("sensors.laser_2d.resolution_deg = 0"));
  EXPECT_THAT(error, HasSubstr("sensors.laser_2d.min_range = 5: expected min_range < max_range"));
  EXPECT_THAT(error, HasSubstr("dropout_probability + max_range_probability <= 1"));
  EXPECT_THAT(error, HasSubstr("scene.yaml:8: sensors.laser_3d.beams = 0"));
  EXPECT_THAT(error, HasSubstr("sensors.laser_3d.min_elevation_deg = 20"));
  EXPECT_THAT(error, HasSubstr("colums: unknown key"));
  EXPECT_THAT(error, HasSubstr("sensors.tilting_laser.pan_min_deg = 10"));
  EXPECT_THAT(error, HasSubstr("sensors.tilting_laser.noise.range_sigma = -1"));
}

TEST(SceneLaserKeys, SceneToYamlRoundTripsTheLasers) {
  const SceneDescription scene = LoadScene(WriteScene(kAllLasers));
  const std::string text = SceneToYaml(scene);
  const std::filesystem::path path = TempDir("round_trip") / "resolved.yaml";
  std::ofstream(path) << text;
  const SceneDescription again = LoadScene(path);
  EXPECT_EQ(SceneToYaml(again), text);
  ASSERT_TRUE(again.sensors.laser_2d.has_value());
  EXPECT_EQ(again.sensors.laser_2d->noise.dropout_probability, 0.02);
  EXPECT_TRUE(again.sensors.laser_2d->noise.no_return_as_max_range);
  ASSERT_TRUE(again.sensors.tilting_laser.has_value());
  EXPECT_EQ(again.sensors.tilting_laser->mount_height_m, 1.1);
  EXPECT_EQ(again.sensors.laser_3d->columns, 2048);
}

TEST(SceneCameraKeys, DefaultsToSixtyDegreesAt640x480LookingTenDegreesDown) {
  const SceneDescription scene = LoadScene(WriteScene("  camera: {}\n"));
  ASSERT_TRUE(scene.sensors.camera.has_value());
  const CameraSensor& sensor = *scene.sensors.camera;
  EXPECT_EQ(sensor.intrinsics.width, 640);
  EXPECT_EQ(sensor.intrinsics.height, 480);
  EXPECT_NEAR(sensor.intrinsics.fx, 320.0 / std::tan(DegToRad(30.0)), 1e-9);
  EXPECT_EQ(sensor.intrinsics.fy, sensor.intrinsics.fx);
  EXPECT_EQ(sensor.intrinsics.cx, 320.0);
  EXPECT_EQ(sensor.intrinsics.cy, 240.0);
  EXPECT_NEAR(RadToDeg(sensor.mount_pitch), -10.0, 1e-12);
  EXPECT_EQ(sensor.mount_xyz_m.z(), 1.25);
  EXPECT_FALSE(LoadScene(WriteScene("  panorama: {width: 512}\n")).sensors.camera.has_value());
}

TEST(SceneCameraKeys, ReadsIntrinsicsInPixelsOrAsAFieldOfView) {
  const SceneDescription pixels = LoadScene(WriteScene(
      "  camera: {width: 320, height: 240, fx: 300, cx: 150.5, cy: 119,\n"
      "           mount: {xyz: [0.1, -0.05, 1.4], yaw_deg: 5, pitch_deg: 12, roll_deg: 1}}\n"));
  const CameraSensor& a = *pixels.sensors.camera;
  EXPECT_EQ(a.intrinsics.fx, 300.0);
  EXPECT_EQ(a.intrinsics.fy, 300.0);
  EXPECT_EQ(a.intrinsics.cx, 150.5);
  EXPECT_EQ(a.intrinsics.cy, 119.0);
  EXPECT_EQ(a.mount_xyz_m, Eigen::Vector3d(0.1, -0.05, 1.4));
  EXPECT_NEAR(RadToDeg(a.mount_yaw), 5.0, 1e-12);
  EXPECT_NEAR(RadToDeg(a.mount_pitch), 12.0, 1e-12);
  EXPECT_NEAR(RadToDeg(a.mount_roll), 1.0, 1e-12);
  const SceneDescription fov =
      LoadScene(WriteScene("  camera: {width: 320, height: 240, hfov_deg: 90}\n"));
  EXPECT_NEAR(fov.sensors.camera->intrinsics.fx, 160.0, 1e-9);
  EXPECT_EQ(fov.sensors.camera->intrinsics.cx, 160.0);
}

TEST(SceneCameraKeys, ReportsEveryBadCameraValue) {
  const std::string error =
      ErrorOf(WriteScene("  camera: {width: 0, hfov_deg: 200, fx: 500, fy: -3, focal: 2,\n"
                         "           mount: {xyz: [1, 2], pitch_deg: 95, tilt_deg: 3}}\n"));
  EXPECT_THAT(error, HasSubstr("scene.yaml:6: sensors.camera.width = 0"));
  EXPECT_THAT(error, HasSubstr("sensors.camera.hfov_deg = 200: expected a number in (0, 180)"));
  EXPECT_THAT(error, HasSubstr("sensors.camera.fx = 500: expected either hfov_deg or fx"));
  EXPECT_THAT(error, HasSubstr("sensors.camera.fy = -3"));
  EXPECT_THAT(error, HasSubstr("focal: unknown key"));
  EXPECT_THAT(error, HasSubstr("sensors.camera.mount.xyz"));
  EXPECT_THAT(error, HasSubstr("sensors.camera.mount.pitch_deg = 95"));
  EXPECT_THAT(error, HasSubstr("tilt_deg: unknown key"));
}

TEST(SceneCameraKeys, SceneToYamlRoundTripsTheCamera) {
  const SceneDescription scene =
      LoadScene(WriteScene("  camera: {width: 320, height: 240, hfov_deg: 70,\n"
                           "           mount: {xyz: [0.1, 0, 1.3], pitch_deg: -15}}\n"));
  const std::string text = SceneToYaml(scene);
  const std::filesystem::path path = TempDir("camera_round_trip") / "resolved.yaml";
  std::ofstream(path) << text;
  const SceneDescription again = LoadScene(path);
  EXPECT_EQ(SceneToYaml(again), text);
  EXPECT_EQ(again.sensors.camera->intrinsics.fx, scene.sensors.camera->intrinsics.fx);
  EXPECT_NEAR(again.sensors.camera->mount_pitch, DegToRad(-15.0), 1e-12);
}

}  // namespace
}  // namespace semloc::scenes
