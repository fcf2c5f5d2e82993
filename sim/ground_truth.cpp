#include "sim/ground_truth.h"

#include <algorithm>
#include <cmath>

namespace semloc::sim {
namespace {

// visible / unoccluded pixels of `instance_id`, 0 when either is 0 (landmarks missing from the
// map cover nothing).
double VisibleFraction(long visible, const std::map<int, long>& unoccluded_pixels,
                       int instance_id) {
  const auto it = unoccluded_pixels.find(instance_id);
  const long unoccluded = it == unoccluded_pixels.end() ? 0 : it->second;
  if (visible <= 0 || unoccluded <= 0) return 0.0;
  return std::min(1.0, static_cast<double>(visible) / static_cast<double>(unoccluded));
}

}  // namespace

FrameAnnotations ComputeAnnotations(const ObjectMap& map, const Panorama& panorama,
                                    const Pose2& T_world_robot, double camera_height,
                                    const std::map<int, long>& unoccluded_pixels) {
  FrameAnnotations annotations;
  annotations.pose = T_world_robot;
  annotations.camera_height = camera_height;
  annotations.camera = panorama.camera;

  // One scan of the instance image collects per-instance pixel counts, rows and columns.
  struct Coverage {
    long pixels = 0;
    int min_row = 0, max_row = -1;
    std::vector<bool> columns;
  };
  int max_id = 0;
  for (const Landmark& landmark : map.landmarks) max_id = std::max(max_id, landmark.instance_id);
  std::vector<Coverage> coverage(static_cast<size_t>(max_id) + 1);
  const ImageU16& ids = panorama.instance_id;
  for (int v = 0; v < ids.height; ++v) {
    const std::uint16_t* row = &ids.data[static_cast<size_t>(v) * ids.width];
    for (int u = 0; u < ids.width; ++u) {
      const int id = row[u];
      if (id == 0 || id > max_id) continue;
      Coverage& c = coverage[id];
      if (c.pixels == 0) {
        c.columns.assign(ids.width, false);
        c.min_row = v;
      }
      ++c.pixels;
      c.max_row = v;
      c.columns[u] = true;
    }
  }

  const Eigen::Vector3d centre(T_world_robot.x, T_world_robot.y, camera_height);
  for (const Landmark& landmark : map.landmarks) {
    LandmarkAnnotation annotation;
    annotation.instance_id = landmark.instance_id;
    annotation.class_name = map.ClassName(landmark.class_id);
    const Eigen::Vector3d offset = landmark.xyz_world - centre;
    annotation.bearing = T_world_robot.BearingTo(landmark.xyz_world.head<2>());
    annotation.elevation = std::atan2(offset.z(), offset.head<2>().norm());
    annotation.range_m = offset.norm();
    const Coverage& c = coverage[landmark.instance_id];
    annotation.visible_pixels = static_cast<int>(c.pixels);
    if (c.pixels > 0) {
      const auto span = CircularColumnSpan(c.columns);
      annotation.box = {span->first, c.min_row, span->second, c.max_row};
    }
    annotation.visible_fraction =
        VisibleFraction(c.pixels, unoccluded_pixels, landmark.instance_id);
    annotations.landmarks.push_back(std::move(annotation));
  }
  return annotations;
}

CameraAnnotations ComputeCameraAnnotations(const ObjectMap& map, const CameraImage& image,
                                           const Pose2& T_world_robot, const CameraSensor& sensor,
                                           const std::map<int, long>& unoccluded_pixels) {
  CameraAnnotations annotations;
  annotations.pose = T_world_robot;
  annotations.sensor = sensor;
  struct Coverage {
    long pixels = 0;
    int u0 = 0, v0 = 0, u1 = -1, v1 = -1;
  };
  int max_id = 0;
  for (const Landmark& landmark : map.landmarks) max_id = std::max(max_id, landmark.instance_id);
  std::vector<Coverage> coverage(static_cast<size_t>(max_id) + 1);
  const ImageU16& ids = image.instance_id;
  for (int v = 0; v < ids.height; ++v) {
    for (int u = 0; u < ids.width; ++u) {
      const int id = ids.at(u, v);
      if (id == 0 || id > max_id) continue;
      Coverage& c = coverage[id];
      if (c.pixels == 0) {
        c.u0 = c.u1 = u;
        c.v0 = v;
      }
      ++c.pixels;
      c.u0 = std::min(c.u0, u);
      c.u1 = std::max(c.u1, u);
      c.v1 = v;
    }
  }
  const Eigen::Isometry3d T_camera_world = image.T_world_camera.inverse();
  for (const Landmark& landmark : map.landmarks) {
    CameraLandmarkAnnotation annotation;
    annotation.instance_id = landmark.instance_id;
    annotation.class_name = map.ClassName(landmark.class_id);
    annotation.xyz_camera = T_camera_world * landmark.xyz_world;
    const Coverage& c = coverage[landmark.instance_id];
    annotation.visible_pixels = static_cast<int>(c.pixels);
    if (c.pixels > 0) annotation.box = {c.u0, c.v0, c.u1, c.v1};
    annotation.visible_fraction =
        VisibleFraction(c.pixels, unoccluded_pixels, landmark.instance_id);
    annotations.landmarks.push_back(std::move(annotation));
  }
  return annotations;
}

}  // namespace semloc::sim
