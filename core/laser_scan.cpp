#include "core/laser_scan.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace semloc {

std::string ToString(LaserReturn status) {
  switch (status) {
    case LaserReturn::kHit:
      return "hit";
    case LaserReturn::kNoHit:
      return "no_hit";
    case LaserReturn::kDropout:
      return "dropout";
    case LaserReturn::kMaxRange:
      return "max_range";
  }
  return "unknown";
}

int LaserScan::NumHits() const {
  return static_cast<int>(std::count_if(points.begin(), points.end(), [](const LaserPoint& p) {
    return p.status == LaserReturn::kHit;
  }));
}

std::string LaserScan::Validate() const {
  std::ostringstream out;
  if (width < 0 || height < 0) out << "LaserScan: width and height must be >= 0\n";
  if (static_cast<long long>(width) * height != static_cast<long long>(points.size())) {
    out << "LaserScan: points.size() = " << points.size()
        << ": expected width * height = " << static_cast<long long>(width) * height << "\n";
  }
  // Report only the first bad point of each kind: one broken scan should not print 65k lines.
  bool bad_direction = false;
  bool bad_xyz = false;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const LaserPoint& p = points[i];
    if (!bad_direction && std::abs(p.direction.norm() - 1.0f) > 1e-4f) {
      out << "LaserScan: points[" << i << "].direction is not a unit vector\n";
      bad_direction = true;
    }
    if (bad_xyz) continue;
    if (std::isfinite(p.range)) {
      const Eigen::Vector3f expected = p.origin + p.range * p.direction;
      if (!((p.xyz - expected).norm() <= 1e-4f * std::max(1.0f, p.range))) {
        out << "LaserScan: points[" << i << "].xyz is not origin + range * direction\n";
        bad_xyz = true;
      }
    } else if (!p.xyz.array().isNaN().all()) {
      out << "LaserScan: points[" << i << "].xyz must be NaN where range is not finite\n";
      bad_xyz = true;
    }
  }
  return out.str();
}

}  // namespace semloc
