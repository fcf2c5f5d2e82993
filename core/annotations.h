#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/panorama_camera.h"
#include "core/pose2.h"

namespace semloc {

// Ground truth for one landmark seen (or not) from one panorama; the annotations.json schema
// of docs/formats.md. Bearing, elevation and range are of the landmark's map position seen from the
// camera centre.
struct LandmarkAnnotation {
  int instance_id = 0;
  std::string class_name;
  double bearing = 0.0;    // radians, robot frame, [-pi, pi).
  double elevation = 0.0;  // radians above the camera's horizontal plane.
  double range_m = 0.0;    // camera centre to map position.
  // Inclusive pixel box [u0, v0, u1, v1]; u1 < u0 when it wraps across the seam; all -1 when
  // no pixel of the landmark is visible.
  std::array<int, 4> box = {-1, -1, -1, -1};
  double visible_fraction = 0.0;  // visible pixels / pixels covered unoccluded; 0 if either is 0.
  int visible_pixels = 0;         // visible pixel count.
};

struct FrameAnnotations {
  Pose2 pose;                  // robot in W.
  double camera_height = 0.0;  // metres above the floor.
  PanoramaCamera camera;
  std::vector<LandmarkAnnotation> landmarks;
};

// JSON text (docs/formats.md schema, degrees in user-facing keys). Deterministic formatting.
std::string AnnotationsToJson(const FrameAnnotations& annotations);
// Throws InputError naming `source` (a file name for messages) on malformed input.
FrameAnnotations AnnotationsFromJson(const std::string& json_text, const std::string& source);

// The smallest circular interval [u0, u1] of columns that holds every column with
// occupied[u]; u1 < u0 when the interval wraps from the last column to the first. nullopt if
// no column is occupied; [0, n - 1] if all are.
std::optional<std::pair<int, int>> CircularColumnSpan(const std::vector<bool>& occupied);

}  // namespace semloc
