#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/camera_image.h"
#include "core/pose2.h"

namespace semloc {

// Ground truth for one landmark in one perspective image (the camera annotations schema of
// docs/formats.md).
struct CameraLandmarkAnnotation {
  int instance_id = 0;
  std::string class_name;
  Eigen::Vector3d xyz_camera = Eigen::Vector3d::Zero();  // map position in the optical frame C.
  // Inclusive pixel box [u0, v0, u1, v1] of its visible pixels (row 0 at the top); all -1 when
  // none is visible.
  std::array<int, 4> box = {-1, -1, -1, -1};
  double visible_fraction = 0.0;  // visible pixels / pixels covered unoccluded; 0 if either is 0.
  int visible_pixels = 0;
};

struct CameraAnnotations {
  Pose2 pose;  // robot in W.
  CameraSensor sensor;
  std::vector<CameraLandmarkAnnotation> landmarks;  // every landmark of the map, in map order.
};

// JSON text (docs/formats.md schema, degrees in user-facing keys). Deterministic formatting.
std::string CameraAnnotationsToJson(const CameraAnnotations& annotations);
// Throws InputError naming `source` (a file name for messages) on malformed input.
CameraAnnotations CameraAnnotationsFromJson(const std::string& json_text,
                                            const std::string& source);

}  // namespace semloc
