// The laser and the camera see the same geometry: rays cast by the laser's RayCaster through
// the centres of panorama pixels, from the camera centre, agree with the renderer's range
// image (docs/lasers.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "core/angles.h"
#include "scenes/scene.h"
#include "sim/ray_caster.h"
#include "sim/simulator.h"

namespace semloc::sim {
namespace {

struct Agreement {
  long rays = 0;
  long agree = 0;
  long one_side_missed = 0;  // disagreements where only one of the two hit something.
  long at_depth_edge = 0;    // disagreements next to a jump of > 10 % in the rendered range.
  double worst_disagreement_m = 0.0;
  double Fraction() const { return rays == 0 ? 0.0 : static_cast<double>(agree) / rays; }
};

// Disagreements are mostly surfaces seen at grazing angles, such as the far floor: there the
// renderer's nearest-sample resampling reads a ray up to half a view pixel off the pixel centre
// (measured agreement: docs/lasers.md).
// Compares the range image of `frame` with rays cast through every pixel centre. A pair agrees
// if both miss, or both hit within max(1 cm, the pixel's footprint at that range).
Agreement Compare(const RayCaster& caster, const Panorama& panorama, const Pose2& pose,
                  double camera_height) {
  const PanoramaCamera& camera = panorama.camera;
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  const Eigen::Vector3f centre(static_cast<float>(pose.x), static_cast<float>(pose.y),
                               static_cast<float>(camera_height));
  const double column_angle = kTwoPi / camera.width;
  Agreement result;
  std::vector<Ray> rays(camera.width);
  std::vector<RayHit> hits(camera.width);
  for (int v = 0; v < camera.height; ++v) {
    const double row_angle = std::abs(camera.ElevationOfY(v + 1.0) - camera.ElevationOfY(v));
    const double pixel_angle = std::max(column_angle, row_angle);
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d d = camera.RayOfPixel(u + 0.5, v + 0.5);
      rays[u].origin = centre;
      rays[u].direction =
          Eigen::Vector3d(c * d.x() - s * d.y(), s * d.x() + c * d.y(), d.z()).cast<float>();
    }
    caster.Cast(rays, hits);
    for (int u = 0; u < camera.width; ++u) {
      const float rendered = panorama.range.at(u, v);
      const float cast = hits[u].distance;
      ++result.rays;
      if (std::isinf(rendered) && std::isinf(cast)) {
        ++result.agree;
        continue;
      }
      const double difference = std::abs(static_cast<double>(rendered) - cast);
      const double tolerance = std::max(0.01, std::min<double>(rendered, cast) * pixel_angle);
      if (difference <= tolerance) {
        ++result.agree;
        continue;
      }
      if (!std::isfinite(difference)) {
        ++result.one_side_missed;
        continue;
      }
      result.worst_disagreement_m = std::max(result.worst_disagreement_m, difference);
      bool edge = false;
      for (const auto& [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int nu = (u + du + camera.width) % camera.width;
        const int nv = v + dv;
        if (nv < 0 || nv >= camera.height) continue;
        const float neighbour = panorama.range.at(nu, nv);
        edge = edge || !(std::abs(neighbour - rendered) <= 0.1f * rendered);
      }
      result.at_depth_edge += edge ? 1 : 0;
    }
  }
  return result;
}

void ExpectCameraAndLaserAgree(const std::string& scene_file, int width = 0, int height = 0,
                               double at_least = 0.99) {
  scenes::SceneDescription scene =
      scenes::LoadScene(std::filesystem::path(SEMLOC_SOURCE_DIR) / "scenes" / scene_file);
  if (width > 0) {
    scene.sensors.panorama.width = width;
    scene.sensors.panorama.height = height;
  }
  SimulatorOptions options;
  options.compute_visible_fraction = false;  // not compared here.
  Simulator simulator(scene, options);
  const RayCaster caster(simulator.world());
  std::vector<Pose2> poses = {scene.StartPose()};
  const std::vector<Pose2> path = scene.TrajectoryFramePoses();
  if (path.size() > 2) poses.push_back(path[path.size() / 2]);
  for (const Pose2& pose : poses) {
    const RenderedFrame frame = simulator.Render(pose, scene.sensors.panorama);
    const Agreement agreement = Compare(caster, frame.panorama, pose, simulator.camera_height());
    ::testing::Test::RecordProperty(
        scene_file + " " + std::to_string(width) + " " + pose.ToString(),
        std::to_string(agreement.Fraction()));
    EXPECT_GE(agreement.Fraction(), at_least)
        << scene_file << " at " << pose.ToString() << ": " << agreement.agree << " of "
        << agreement.rays << " rays agree; worst disagreement " << agreement.worst_disagreement_m
        << " m";
    std::printf(
        "%s %d x %d at %s: %.4f %% of %ld rays agree; of %ld disagreeing, %ld hit on one side "
        "only and %ld sit at a depth edge\n",
        scene_file.c_str(), scene.sensors.panorama.width, scene.sensors.panorama.height,
        pose.ToString().c_str(), 100.0 * agreement.Fraction(), agreement.rays,
        agreement.rays - agreement.agree, agreement.one_side_missed, agreement.at_depth_edge);
  }
}

TEST(CameraVsLaser, RangesAgreeOnTheStation) { ExpectCameraAndLaserAgree("station.yaml"); }

TEST(CameraVsLaser, RangesAgreeInTheOffice) { ExpectCameraAndLaserAgree("office.yaml"); }

// Smaller panoramas: each pixel's footprint, and so the tolerance, grows with it, while the
// renderer's atlas resampling errors grow in pixels too (docs/lasers.md has the figures).
TEST(CameraVsLaser, RangesAgreeAtSmallerSizes) {
  for (const char* scene : {"station.yaml", "office.yaml"}) {
    ExpectCameraAndLaserAgree(scene, 1024, 256, 0.98);
    ExpectCameraAndLaserAgree(scene, 512, 128, 0.97);
  }
}

}  // namespace
}  // namespace semloc::sim
