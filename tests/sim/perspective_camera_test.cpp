// The perspective camera (sensors.camera) against the laser's ray caster, and seed 002's
// tilting laser registered into its image (depth/registration.h) against its rendered range.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "core/angles.h"
#include "depth/registration.h"
#include "scenes/scene.h"
#include "sim/laser.h"
#include "sim/ray_caster.h"
#include "sim/simulator.h"

namespace semloc::sim {
namespace {

scenes::SceneDescription OfficeWithCamera() {
  scenes::SceneDescription scene =
      scenes::LoadScene(std::filesystem::path(SEMLOC_SOURCE_DIR) / "scenes/office.yaml");
  if (!scene.sensors.camera) scene.sensors.camera = CameraSensor{};
  return scene;
}

// Looks into the office from its corner, over two desk islands.
const Pose2 kPose{2.0, 2.0, DegToRad(40.0)};

TEST(PerspectiveCamera, RangeAndIdsMatchRaysCastThroughPixelCentres) {
  const scenes::SceneDescription scene = OfficeWithCamera();
  Simulator simulator(scene);
  const RenderedCameraFrame frame = simulator.RenderCamera(kPose);
  const CameraImage& image = frame.image;
  ASSERT_EQ(image.Validate(), "");
  const RayCaster caster(simulator.world());
  long rays = 0, range_agree = 0, ids_agree = 0;
  for (int v = 1; v < image.camera.height; v += 7) {
    for (int u = 2; u < image.camera.width; u += 7) {
      Ray ray;
      ray.origin = image.T_world_camera.translation().cast<float>();
      ray.direction = (image.T_world_camera.linear() * image.camera.PointAtPixel(u, v, 1.0))
                          .normalized()
                          .cast<float>();
      const RayHit hit = caster.Cast(ray);
      const float rendered = image.range.at(u, v);
      ++rays;
      if ((std::isinf(rendered) && !hit.IsHit()) || std::abs(rendered - hit.distance) <= 1e-3f) {
        ++range_agree;
      }
      const int instance =
          hit.IsHit() ? simulator.world().instances()[hit.instance_index].instance_id : 0;
      if (instance == image.instance_id.at(u, v)) ++ids_agree;
    }
  }
  // Pixels are drawn at their centres, so only silhouettes a ray grazes can differ.
  EXPECT_GE(static_cast<double>(range_agree) / rays, 0.995) << range_agree << " of " << rays;
  EXPECT_GE(static_cast<double>(ids_agree) / rays, 0.995) << ids_agree << " of " << rays;
}

TEST(PerspectiveCamera, AnnotatesBoxesAroundTheLandmarksItSees) {
  Simulator simulator(OfficeWithCamera());
  const RenderedCameraFrame frame = simulator.RenderCamera(kPose);
  int seen = 0;
  for (const CameraLandmarkAnnotation& landmark : frame.annotations.landmarks) {
    if (landmark.visible_pixels < 400 || landmark.visible_fraction < 0.9) continue;
    ++seen;
    // A wholly visible landmark's map position (its base centre) projects into its box.
    ASSERT_GT(landmark.xyz_camera.z(), 0.0);
    const Eigen::Vector2d uv = frame.image.camera.Project(landmark.xyz_camera);
    EXPECT_GE(uv.x(), landmark.box[0] - 3) << landmark.class_name;
    EXPECT_LE(uv.x(), landmark.box[2] + 4) << landmark.class_name;
    EXPECT_GE(uv.y(), landmark.box[1] - 3) << landmark.class_name;
    EXPECT_LE(uv.y(), landmark.box[3] + 4) << landmark.class_name;
  }
  EXPECT_GE(seen, 2);
}

TEST(PerspectiveCamera, RendersByteIdenticalImages) {
  Simulator simulator(OfficeWithCamera());
  const CameraImage a = simulator.RenderCamera(kPose).image;
  const CameraImage b = simulator.RenderCamera(kPose).image;
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.range, b.range);
  EXPECT_EQ(a.instance_id, b.instance_id);
}

TEST(PerspectiveCamera, SceneWithoutACameraNamesTheMissingKey) {
  scenes::SceneDescription scene = OfficeWithCamera();
  scene.sensors.camera.reset();
  Simulator simulator(scene);
  try {
    simulator.RenderCamera(kPose);
    FAIL() << "rendered without a camera";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("sensors.camera"), std::string::npos);
  }
}

// How well the registered laser depths agree with the rendered depth under them.
struct RegistrationCheck {
  int points = 0;
  int within_one_pixel = 0;  // |z - depth| within the depth change one pixel away (+ 3 mm).
  double median_error_m = 0.0;
  double Fraction() const { return points == 0 ? 0.0 : double(within_one_pixel) / points; }
};

RegistrationCheck Check(const depth::SparseDepth& sparse, const ImageF32& depth) {
  RegistrationCheck check;
  std::vector<double> errors;
  for (size_t i = 0; i < sparse.pixels.size(); ++i) {
    const int u = sparse.pixels[i] % sparse.width, v = sparse.pixels[i] / sparse.width;
    const float rendered = depth.at(u, v);
    if (!std::isfinite(rendered)) continue;
    double slope = 0.0;  // the largest depth change to a neighbour.
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) {
        const int nu = std::clamp(u + du, 0, depth.width - 1);
        const int nv = std::clamp(v + dv, 0, depth.height - 1);
        const float n = depth.at(nu, nv);
        slope = std::max(slope, std::isfinite(n) ? std::abs(double(n) - rendered) : 1e9);
      }
    }
    const double error = std::abs(double(sparse.depth_m[i]) - rendered);
    ++check.points;
    if (error <= slope + 0.003) ++check.within_one_pixel;
    errors.push_back(error);
  }
  if (!errors.empty()) {
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    check.median_error_m = errors[errors.size() / 2];
  }
  return check;
}

struct Registered {
  depth::RegisteredDepth laser;
  ImageF32 depth;  // the camera's rendered z-depth.
};

Registered RegisterOfficeScan(const CameraSensor& sensor, bool occlusion_test,
                              double cx_error_px = 0.0) {
  scenes::SceneDescription scene = OfficeWithCamera();
  scene.sensors.camera = sensor;
  TiltingLaserModel laser = *scene.sensors.tilting_laser;
  laser.noise = LaserNoise{};  // exact ranges: any disagreement is registration.
  Simulator simulator(scene);
  const CameraImage image = simulator.RenderCamera(kPose).image;
  const LaserScanner scanner(simulator.world());
  std::mt19937_64 rng(7);
  const LaserScan scan = scanner.Scan(laser, kPose, rng);
  depth::RegistrationGeometry geometry;
  geometry.camera = sensor.intrinsics;
  geometry.camera.cx += cx_error_px;
  geometry.T_robot_camera = sensor.T_robot_camera();
  geometry.T_world_robot_at_image = kPose;
  geometry.T_world_scan = kPose;
  Registered result;
  result.depth = DepthFromRange(image.camera, image.range);
  if (occlusion_test) geometry.camera_depth_m = result.depth;
  result.laser = depth::RegisterScan(scan, geometry);
  return result;
}

TEST(CameraLaserRegistration, LaserPointsLandWithinAPixelOfTheirSurface) {
  const Registered r = RegisterOfficeScan(CameraSensor{}, /*occlusion_test=*/true);
  const RegistrationCheck check = Check(r.laser.depth, r.depth);
  EXPECT_GT(check.points, 5000);
  EXPECT_GE(check.Fraction(), 0.995) << check.within_one_pixel << " of " << check.points;
  // The pixel centre lies up to half a pixel from where the point projects.
  EXPECT_LT(check.median_error_m, 0.005);
  std::printf(
      "registered %d points, %.4f within a pixel, median %.2f mm; stats: hits %d "
      "behind %d outside %d occluded %d same pixel %d\n",
      check.points, check.Fraction(), 1e3 * check.median_error_m, r.laser.stats.hits,
      r.laser.stats.behind, r.laser.stats.outside, r.laser.stats.occluded,
      r.laser.stats.same_pixel);
  // A principal point 3 px off is caught by the same check.
  const Registered off = RegisterOfficeScan(CameraSensor{}, true, /*cx_error_px=*/3.0);
  const RegistrationCheck shifted = Check(off.laser.depth, off.depth);
  EXPECT_GT(shifted.median_error_m, 3 * check.median_error_m);
  EXPECT_LT(shifted.Fraction(), check.Fraction() - 0.05);
  std::printf("3 px off: %.4f within a pixel, median %.2f mm\n", shifted.Fraction(),
              1e3 * shifted.median_error_m);
}

TEST(CameraLaserRegistration, DropsPointsTheCameraCannotSee) {
  // A camera 40 cm to the side of the laser sees around the desks differently.
  CameraSensor side;
  side.mount_xyz_m = Eigen::Vector3d(0.0, 0.4, 1.25);
  const Registered tested = RegisterOfficeScan(side, /*occlusion_test=*/true);
  const Registered untested = RegisterOfficeScan(side, /*occlusion_test=*/false);
  EXPECT_GT(tested.laser.stats.occluded, 50);
  EXPECT_EQ(untested.laser.stats.occluded, 0);
  EXPECT_GT(tested.laser.stats.outside, 0);
  const RegistrationCheck with = Check(tested.laser.depth, tested.depth);
  const RegistrationCheck without = Check(untested.laser.depth, untested.depth);
  EXPECT_GE(with.Fraction(), 0.995);
  // Without the test the hidden points sit on the occluders' pixels, far from their depth.
  EXPECT_LT(without.within_one_pixel + tested.laser.stats.occluded / 2, without.points);
}

}  // namespace
}  // namespace semloc::sim
