#include "core/scene_representation.h"

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <stdexcept>

#include "core/error.h"

namespace semloc {

std::string SceneRepresentation::Validate() const {
  std::string v;
  const auto check = [&](const ImageF32& image, const char* name) {
    if (image.width != rgb.width || image.height != rgb.height || image.channels != 3) {
      v += std::string("SceneRepresentation.") + name + " is " + std::to_string(image.width) + "x" +
           std::to_string(image.height) + "x" + std::to_string(image.channels) +
           ": must be the image's " + std::to_string(rgb.width) + "x" + std::to_string(rgb.height) +
           "x3\n";
      return false;
    }
    return true;
  };
  if (rgb.channels != 3) v += "SceneRepresentation.rgb: must have 3 channels\n";
  if (!check(points_m, "points_m") || !check(normals, "normals")) return v;
  for (size_t i = 0; i < normals.data.size(); i += 3) {
    const float* n = &normals.data[i];
    const float* p = &points_m.data[i];
    if (std::isnan(n[0])) continue;
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (std::abs(length - 1.0) > 1e-3 || n[0] * p[0] + n[1] * p[1] + n[2] * p[2] > 1e-6) {
      v += "SceneRepresentation.normals at pixel " + std::to_string(i / 3) +
           ": must be unit length and face the camera\n";
      break;
    }
  }
  return v;
}

void WriteSceneRepresentationPcd(const std::filesystem::path& path,
                                 const SceneRepresentation& scene) {
  ThrowIfInvalid(scene.Validate(), path.string());
  pcl::PointCloud<pcl::PointXYZRGBNormal> cloud(scene.rgb.width, scene.rgb.height);
  for (int v = 0; v < scene.rgb.height; ++v) {
    for (int u = 0; u < scene.rgb.width; ++u) {
      pcl::PointXYZRGBNormal& q = cloud.at(u, v);
      q.x = scene.points_m.at(u, v, 0), q.y = scene.points_m.at(u, v, 1);
      q.z = scene.points_m.at(u, v, 2);
      q.r = scene.rgb.at(u, v, 0), q.g = scene.rgb.at(u, v, 1), q.b = scene.rgb.at(u, v, 2);
      q.normal_x = scene.normals.at(u, v, 0), q.normal_y = scene.normals.at(u, v, 1);
      q.normal_z = scene.normals.at(u, v, 2);
      q.curvature = 0.0f;
    }
  }
  cloud.is_dense = false;
  if (pcl::io::savePCDFileBinary(path.string(), cloud) != 0) {
    throw std::runtime_error("cannot write " + path.string());
  }
}

SceneRepresentation ReadSceneRepresentationPcd(const std::filesystem::path& path) {
  pcl::PointCloud<pcl::PointXYZRGBNormal> cloud;
  if (!std::filesystem::exists(path) || pcl::io::loadPCDFile(path.string(), cloud) != 0) {
    throw InputError(Problem{.file = path.string(), .expected = "a readable PCD file"});
  }
  if (cloud.height <= 1) {
    throw InputError(Problem{.file = path.string(),
                             .value = "unorganized",
                             .expected = "an organized cloud (one point per pixel)"});
  }
  SceneRepresentation scene;
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  scene.rgb = ImageRgb8(w, h, 3);
  scene.points_m = ImageF32(w, h, 3);
  scene.normals = ImageF32(w, h, 3);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const pcl::PointXYZRGBNormal& q = cloud.at(u, v);
      const float p[3] = {q.x, q.y, q.z}, n[3] = {q.normal_x, q.normal_y, q.normal_z};
      const std::uint8_t c[3] = {q.r, q.g, q.b};
      for (int k = 0; k < 3; ++k) {
        scene.points_m.at(u, v, k) = p[k];
        scene.normals.at(u, v, k) = n[k];
        scene.rgb.at(u, v, k) = c[k];
      }
    }
  }
  ThrowIfInvalid(scene.Validate(), path.string());
  return scene;
}

}  // namespace semloc
