#pragma once

#include <string>

#include "core/image.h"
#include "core/pinhole_camera.h"
#include "core/scene_representation.h"

namespace semloc::depth {

// How normals are estimated from a depth image: the covariance of each pixel's neighbourhood.
struct NormalOptions {
  // Half-width of the square neighbourhood whose covariance gives each normal, pixels; >= 1.
  int radius_px = 4;
  // Neighbours whose depth differs from the pixel's by more than this fraction of it per pixel
  // of distance are left out, so normals do not bend across depth edges; > 0.
  double max_depth_change_fraction = 0.02;

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// Seed 002's scene representation: every pixel's 3D point from `depth_m` (z-depth along the
// optical axis, metres; NaN or <= 0: none) through `camera`, and its normal: the direction of
// least variance of the neighbourhood's points (footnote 5's smallest singular vector, from
// the covariance matrix), turned towards the camera. Throws InputError if the options or
// camera are invalid or the images do not have the camera's size.
SceneRepresentation MakeSceneRepresentation(const ImageRgb8& rgb, const Image<float>& depth_m,
                                            const PinholeCamera& camera,
                                            const NormalOptions& options = {});

}  // namespace semloc::depth
