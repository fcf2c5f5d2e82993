#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "harness/floor_plan_builder.h"
#include "localization/particle_filter.h"
#include "scenes/scene.h"
#include "sim/robot.h"
#include "sim/simulator.h"

namespace semloc::harness {
namespace {

const std::string kVisibilityStation = std::string(SEMLOC_SOURCE_DIR) + "/scenes/station.yaml";

// The particle filter's expected visibility (eq. 7's Phi with occlusion from the floor plan)
// against what the renderer sees, at every frame of the station's trajectory: a landmark within
// the visibility range counts as seen when at least min_fraction of its unoccluded pixels show
// (the oracle detector never reports one below 5 %). Disagreement is what cost the true pose
// its credit in the closed loop (the model expected hidden landmarks or hid seen ones).
// Returns the fraction of (frame, landmark within range) pairs where they agree, and prints
// the disagreements by class.
double Agreement(const FloorPlanBuildOptions& plan_options) {
  const scenes::SceneDescription scene = scenes::LoadScene(kVisibilityStation);
  const ObjectMap map = scene.MakeObjectMap();
  localization::ParticleFilterOptions options;
  options.num_particles = 1;
  options.visibility.camera_height_m = scene.robot.camera_height_m;
  const localization::ParticleFilter model(options, map, std::mt19937_64(0),
                                           BuildFloorPlan(scene, plan_options));
  PanoramaCamera camera = scene.sensors.panorama;
  camera.width = 1024;
  camera.height = 256;
  sim::Simulator simulator(scene);
  const sim::RobotPath path = sim::DriveTrajectory(scene);
  constexpr double kMinFraction = 0.2;
  std::map<std::string, std::array<int, 3>>
      by_class;  // agree, expected-not-seen, seen-not-expected
  int agree = 0, total = 0;
  for (const sim::RobotFrame& frame : path.frames) {
    const sim::RenderedFrame rendered = simulator.Render(frame.T_world_robot, camera);
    for (size_t l = 0; l < map.landmarks.size(); ++l) {
      const Landmark& landmark = map.landmarks[l];
      const double range =
          (landmark.xyz_world - Eigen::Vector3d(frame.T_world_robot.x, frame.T_world_robot.y,
                                                scene.robot.camera_height_m))
              .norm();
      if (range > options.visibility.range_m) continue;
      double fraction = 0.0;
      for (const LandmarkAnnotation& a : rendered.annotations.landmarks) {
        if (a.instance_id == landmark.instance_id) fraction = a.visible_fraction;
      }
      const bool seen = fraction >= kMinFraction;
      const bool expected =
          model.IsVisible({frame.T_world_robot.x, frame.T_world_robot.y}, static_cast<int>(l));
      auto& counts = by_class[map.ClassName(landmark.class_id)];
      ++total;
      if (seen == expected) {
        ++agree;
        ++counts[0];
      } else {
        ++counts[expected ? 1 : 2];
      }
    }
  }
  for (const auto& [name, c] : by_class) {
    std::printf("%-15s agree %4d  expected-but-hidden %4d  seen-but-not-expected %4d\n",
                name.c_str(), c[0], c[1], c[2]);
  }
  std::printf("agreement %d / %d = %.3f\n", agree, total, static_cast<double>(agree) / total);
  return static_cast<double>(agree) / total;
}

// Occluder layers and class heights must agree with the renderer more often than the single
// slice at camera height; the measured agreement: docs/localization.md.
TEST(ExpectedVisibility, AgreesWithTheRendererAlongTheStationTrajectory) {
  const double layered = Agreement({});
  EXPECT_GE(layered, 0.9);
  FloorPlanBuildOptions single_slice;
  single_slice.occluder_layer_height_m = 0.0;
  EXPECT_GT(layered, Agreement(single_slice));
}

}  // namespace
}  // namespace semloc::harness
