#pragma once

// Points projected into an image, keeping the nearest per pixel: what registration and the warm
// start's warp both collect.

#include <map>

#include "depth/super_resolution.h"

namespace semloc::depth::internal {

class NearestDepths {
 public:
  // Keeps `z_m` at `pixel` (row-major index) if it is the nearest so far; false if the pixel
  // already had a depth.
  bool Add(int pixel, float z_m) {
    const auto [it, inserted] = depth_of_pixel_.try_emplace(pixel, z_m);
    if (!inserted && z_m < it->second) it->second = z_m;
    return inserted;
  }
  bool empty() const { return depth_of_pixel_.empty(); }
  // The kept depths in pixel order.
  SparseDepth ToSparseDepth(int width, int height) const {
    SparseDepth out;
    out.width = width;
    out.height = height;
    for (const auto& [pixel, z] : depth_of_pixel_) {
      out.pixels.push_back(pixel);
      out.depth_m.push_back(z);
    }
    return out;
  }

 private:
  std::map<int, float> depth_of_pixel_;  // ordered, so the output is deterministic.
};

}  // namespace semloc::depth::internal
