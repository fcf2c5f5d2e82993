#include "depth/normals.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/angles.h"
#include "core/error.h"
#include "core/pinhole_camera.h"
#include "core/scene_representation.h"

namespace semloc::depth {
namespace {

PinholeCamera SmallCamera() { return PinholeCamera::FromFieldOfView(160, 120, DegToRad(60.0)); }

// The z-depth of the surface f(ray) = 0 under each pixel, by `depth_of_ray` (NaN: no hit).
template <typename DepthOfRay>
Image<float> DepthImage(const PinholeCamera& camera, DepthOfRay depth_of_ray) {
  Image<float> depth(camera.width, camera.height, 1);
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      depth.at(u, v) = static_cast<float>(depth_of_ray(camera.PointAtPixel(u, v, 1.0)));
    }
  }
  return depth;
}

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return RadToDeg(std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
}

Eigen::Vector3d At(const ImageF32& image, int u, int v) {
  return {image.at(u, v, 0), image.at(u, v, 1), image.at(u, v, 2)};
}

TEST(Normals, OfASlantedPlaneAreItsNormalTowardsTheCamera) {
  const PinholeCamera camera = SmallCamera();
  // The plane n . X = d with n tilted 30 degrees from the optical axis.
  const Eigen::Vector3d n = Eigen::Vector3d(std::sin(DegToRad(30.0)), 0.1, -1.0).normalized();
  const double d = -2.0;
  const Image<float> depth = DepthImage(camera, [&](const Eigen::Vector3d& ray) {
    return d / n.dot(ray);  // ray has z = 1, so the scale is the z-depth.
  });
  const SceneRepresentation scene =
      MakeSceneRepresentation(ImageRgb8(camera.width, camera.height, 3, 128), depth, camera);
  EXPECT_EQ(scene.Validate(), "");
  double worst = 0.0;
  for (int v = 10; v < camera.height - 10; v += 7) {
    for (int u = 10; u < camera.width - 10; u += 7) {
      worst = std::max(worst, AngleDeg(At(scene.normals, u, v), n));
    }
  }
  EXPECT_LT(worst, 0.1);
}

TEST(Normals, OfASphereAreRadialTowardsTheCamera) {
  const PinholeCamera camera = SmallCamera();
  const Eigen::Vector3d centre(0.0, 0.0, 3.0);
  const double radius = 1.0;
  const Image<float> depth = DepthImage(camera, [&](const Eigen::Vector3d& ray) {
    // Nearest root of |t ray - centre| = radius.
    const double a = ray.squaredNorm(), b = -2.0 * ray.dot(centre);
    const double c = centre.squaredNorm() - radius * radius;
    const double disc = b * b - 4.0 * a * c;
    return disc < 0.0 ? std::nan("") : (-b - std::sqrt(disc)) / (2.0 * a);
  });
  const SceneRepresentation scene =
      MakeSceneRepresentation(ImageRgb8(camera.width, camera.height, 3, 128), depth, camera);
  std::vector<double> errors;
  for (int v = 0; v < camera.height; v += 3) {
    for (int u = 0; u < camera.width; u += 3) {
      const Eigen::Vector3d p = At(scene.points_m, u, v), normal = At(scene.normals, u, v);
      // Well inside the sphere's silhouette.
      if (!p.allFinite() || !normal.allFinite() || (p - centre).normalized().z() > -0.5) continue;
      errors.push_back(AngleDeg(normal, p - centre));
    }
  }
  ASSERT_GT(errors.size(), 100u);
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors[errors.size() / 2], 1.0);
  EXPECT_LT(errors.back(), 5.0);
}

TEST(SceneRepresentation, RoundTripsThroughAnOrganizedPcd) {
  const PinholeCamera camera = PinholeCamera::FromFieldOfView(8, 6, DegToRad(60.0));
  Image<float> depth(8, 6, 1, 2.0f);
  depth.at(3, 2) = std::nanf("");
  const SceneRepresentation scene =
      MakeSceneRepresentation(ImageRgb8(8, 6, 3, 77), depth, camera, {.radius_px = 1});
  const auto path = std::filesystem::temp_directory_path() / "semloc_scene_representation.pcd";
  WriteSceneRepresentationPcd(path, scene);
  const SceneRepresentation back = ReadSceneRepresentationPcd(path);
  EXPECT_EQ(back.rgb, scene.rgb);
  EXPECT_EQ(back.points_m.at(5, 4, 2), 2.0f);
  EXPECT_TRUE(std::isnan(back.points_m.at(3, 2, 0)));
  EXPECT_FLOAT_EQ(back.normals.at(5, 4, 2), scene.normals.at(5, 4, 2));
}

TEST(Normals, RefuseADepthOfAnotherSizeAndBadOptions) {
  const PinholeCamera camera = SmallCamera();
  EXPECT_THROW(MakeSceneRepresentation(ImageRgb8(160, 120, 3), Image<float>(10, 10, 1), camera),
               InputError);
  try {
    MakeSceneRepresentation(ImageRgb8(160, 120, 3), Image<float>(160, 120, 1), camera,
                            {.radius_px = 0});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("NormalOptions.radius_px = 0: must be >= 1"));
  }
}

}  // namespace
}  // namespace semloc::depth
