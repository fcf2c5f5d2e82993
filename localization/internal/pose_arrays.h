#pragma once

#include <vector>

namespace semloc::localization::internal {

// Particle poses as a structure of arrays (x, y in world metres, yaw in radians), the layout
// the per-particle loops vectorise over.
struct PoseArrays {
  std::vector<double> x, y, yaw;

  int size() const { return static_cast<int>(x.size()); }
  void Resize(std::size_t n) {
    x.resize(n);
    y.resize(n);
    yaw.resize(n);
  }
  void Clear() {
    x.clear();
    y.clear();
    yaw.clear();
  }
  void Append(double px, double py, double pyaw) {
    x.push_back(px);
    y.push_back(py);
    yaw.push_back(pyaw);
  }
  void Swap(PoseArrays& other) {
    x.swap(other.x);
    y.swap(other.y);
    yaw.swap(other.yaw);
  }
};

}  // namespace semloc::localization::internal
