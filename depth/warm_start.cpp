#include "depth/warm_start.h"

#include <cmath>

#include "core/error.h"
#include "depth/internal/nearest_depths.h"
#include "depth/super_resolution.h"

namespace semloc::depth {

Image<float> WarpDepth(const Image<float>& previous_depth_m, const PinholeCamera& camera,
                       const Eigen::Isometry3d& T_current_previous) {
  ThrowIfInvalid(camera.Validate(), "warm start");
  if (previous_depth_m.width != camera.width || previous_depth_m.height != camera.height ||
      previous_depth_m.channels != 1) {
    throw InputError("warm start: previous depth is " + std::to_string(previous_depth_m.width) +
                     "x" + std::to_string(previous_depth_m.height) + "; expected the camera's " +
                     std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
  internal::NearestDepths nearest;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const float z = previous_depth_m.at(u, v);
      if (!(std::isfinite(z) && z > 0.0f)) continue;
      const Eigen::Vector3d p = T_current_previous * camera.PointAtPixel(u, v, z);
      if (p.z() <= 1e-6) continue;
      const Eigen::Vector2d uv = camera.Project(p);
      const int x = static_cast<int>(std::floor(uv.x())), y = static_cast<int>(std::floor(uv.y()));
      if (x < 0 || y < 0 || x >= camera.width || y >= camera.height) continue;
      nearest.Add(y * camera.width + x, static_cast<float>(p.z()));
    }
  }
  if (nearest.empty()) {
    throw InputError("warm start: no pixel of the previous depth lands in the current image");
  }
  return InterpolateNearest(nearest.ToSparseDepth(camera.width, camera.height));
}

}  // namespace semloc::depth
