// Every rendered range is a distance: positive and finite where a surface is hit, +inf where
// nothing is, never NaN or negative, for both shipped scenes, both camera models and several
// panorama sizes. The first-order correction of the range to the pixel's own ray once overshot
// on surfaces seen almost edge-on and wrote negative ranges (office, 1024 x 256).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>

#include "core/angles.h"
#include "scenes/scene.h"
#include "sim/simulator.h"

namespace semloc::sim {
namespace {

scenes::SceneDescription Shipped(const std::string& name) {
  return scenes::LoadScene(std::filesystem::path(SEMLOC_SOURCE_DIR) / "scenes" / name);
}

// The number of pixels whose range is NaN, negative or zero; "where" names the first.
int InvalidRanges(const ImageF32& range, std::string& where) {
  int invalid = 0;
  for (int v = 0; v < range.height; ++v) {
    for (int u = 0; u < range.width; ++u) {
      const float r = range.at(u, v);
      if (r > 0.0f) continue;  // false for NaN.
      if (invalid++ == 0) {
        std::ostringstream text;
        text << "(" << u << ", " << v << ") = " << r;
        where = text.str();
      }
    }
  }
  return invalid;
}

TEST(RangeValidity, TheOfficePosesThatOnceGaveNegativeRangesAreClean) {
  const scenes::SceneDescription scene = Shipped("office.yaml");
  Simulator simulator(scene);
  PanoramaCamera camera = scene.sensors.panorama;
  camera.width = 1024;
  camera.height = 256;
  for (const Pose2& pose : {Pose2{9.0, 3.5, DegToRad(170.0)}, Pose2{3.0, 9.0, DegToRad(-30.0)}}) {
    std::string where;
    EXPECT_EQ(InvalidRanges(simulator.Render(pose, camera).panorama.range, where), 0)
        << "at " << pose.ToString() << ", first " << where;
  }
}

// Random poses on each scene's floor, at three panorama sizes and through the office's camera.
TEST(RangeValidity, RandomPosesSizesAndCamerasGiveOnlyPositiveRanges) {
  std::mt19937_64 rng(17);
  for (const char* name : {"office.yaml", "station.yaml"}) {
    scenes::SceneDescription scene = Shipped(name);
    const bool has_camera = scene.sensors.camera.has_value();
    Simulator simulator(scene);
    std::uniform_real_distribution<double> x(scene.floor_min.x(), scene.floor_max.x());
    std::uniform_real_distribution<double> y(scene.floor_min.y(), scene.floor_max.y());
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    for (int i = 0; i < 8; ++i) {
      const Pose2 pose{x(rng), y(rng), yaw(rng)};
      for (const int width : {512, 1024, 2048}) {
        PanoramaCamera camera = scene.sensors.panorama;
        camera.width = width;
        camera.height = width / 4;
        std::string where;
        EXPECT_EQ(InvalidRanges(simulator.Render(pose, camera).panorama.range, where), 0)
            << name << " at " << pose.ToString() << ", " << width << " wide, first " << where;
      }
      if (has_camera) {
        std::string where;
        EXPECT_EQ(InvalidRanges(simulator.RenderCamera(pose).image.range, where), 0)
            << name << " camera at " << pose.ToString() << ", first " << where;
      }
    }
  }
}

}  // namespace
}  // namespace semloc::sim
