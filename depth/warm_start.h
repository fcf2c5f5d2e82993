#pragma once

#include <Eigen/Geometry>

#include "core/image.h"
#include "core/pinhole_camera.h"

namespace semloc::depth {

// The previous frame's depth seen from the current camera pose: seed 002's warm start "with
// motion compensation". Every pixel of `previous_depth_m` (z-depth, metres; NaN or <= 0 for
// none) is moved by T_current_previous (the previous optical frame in the current one) and
// projected; where several land on one pixel the nearest wins, and pixels nothing lands on take
// the nearest landed depth (InterpolateNearest). Throws InputError if the camera is invalid,
// the image is not its size, or no pixel lands in the image.
Image<float> WarpDepth(const Image<float>& previous_depth_m, const PinholeCamera& camera,
                       const Eigen::Isometry3d& T_current_previous);

}  // namespace semloc::depth
