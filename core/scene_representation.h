#pragma once

#include <filesystem>
#include <string>

#include "core/image.h"

namespace semloc {

// Seed 002's scene representation (x, X^, n^) per pixel of a camera image: colour, the 3D point
// and the surface normal, both in the camera's optical frame C (core/pinhole_camera.h), metres.
// Invariants (Validate): points and normals have rgb's size and 3 channels; a pixel without a
// depth has NaN point and normal; a normal is unit length and faces the camera
// (normal . point <= 0) or is NaN.
struct SceneRepresentation {
  ImageRgb8 rgb;
  ImageF32 points_m;
  ImageF32 normals;

  // Every violated invariant, one per line, or "".
  std::string Validate() const;
};

// Writes `scene` as an organized binary PCD of pcl::PointXYZRGBNormal (width x height as the
// image; fields x y z rgb normal_x normal_y normal_z curvature, curvature 0). Throws InputError
// if the scene is invalid, std::runtime_error if the file cannot be written.
void WriteSceneRepresentationPcd(const std::filesystem::path& path,
                                 const SceneRepresentation& scene);

// Reads a file written by WriteSceneRepresentationPcd. Throws InputError naming the file if it
// cannot be read, is not organized or lacks a field.
SceneRepresentation ReadSceneRepresentationPcd(const std::filesystem::path& path);

}  // namespace semloc
