#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace semloc {

// What became of one laser beam. Stored in PCD files as a uint8 field `status`.
enum class LaserReturn : std::uint8_t {
  kHit = 0,       // `range` is the measured distance to a surface.
  kNoHit = 1,     // no surface within [min_range, max_range] along the beam.
  kDropout = 2,   // a surface was there but the return was lost (noise model).
  kMaxRange = 3,  // a spurious max-range reading although a surface was there (noise model).
};

std::string ToString(LaserReturn status);  // "hit" | "no_hit" | "dropout" | "max_range".

// One beam of a laser scan. All vectors are in the scan frame S: the robot frame R (x forward,
// y left, z up, origin on the floor) at the scan's start time. A beam fired while the robot
// moves (spinning and tilting lasers) has its origin and direction expressed in S too, so
// `xyz` is always `origin + range * direction` and a cloud needs no further motion correction.
struct LaserPoint {
  // origin + range * direction when `range` is finite, else NaN in all three (PCL's convention
  // for "no point"). metres.
  Eigen::Vector3f xyz = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  // Measured range along `direction`, metres. kHit: the noisy distance to the surface.
  // kNoHit and kDropout: +inf, or max_range if the laser reports missing returns as max range.
  // kMaxRange: max_range.
  float range = std::numeric_limits<float>::infinity();
  // Noise-free distance to the first surface along the beam actually cast (after angular
  // jitter), metres; +inf if nothing was within max_range; NaN if unknown (recorded data).
  float true_range = std::numeric_limits<float>::infinity();
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();      // beam origin in S, metres.
  Eigen::Vector3f direction = Eigen::Vector3f::UnitX();  // nominal unit direction in S.
  // Ground truth of the surface the beam hit: the ObjectMap instance and class ids of a
  // landmark; 0 for structure, distractors and beams that hit nothing.
  std::uint32_t instance_id = 0;
  std::uint32_t class_id = 0;
  float time = 0.0f;  // seconds from the scan's start at which the beam was fired.
  LaserReturn status = LaserReturn::kNoHit;
};

// A laser scan as the sensor delivers it: `height` rows of `width` beams, row-major
// (points[row * width + column]), every beam present whether or not it returned. A planar scan
// has height 1; a spinning scan has one row per laser (row 0 the highest elevation) and one
// column per firing; a tilting scan has one row per beam of a scanline and one column per
// scanline. The layout is that of an organized pcl::PointCloud.
struct LaserScan {
  int width = 0;
  int height = 0;
  std::vector<LaserPoint> points;  // size() == width * height.

  const LaserPoint& at(int row, int column) const { return points[row * width + column]; }
  LaserPoint& at(int row, int column) { return points[row * width + column]; }
  // Number of points with status kHit.
  int NumHits() const;
  // Every violated invariant (size, unit directions, xyz consistent with origin, range and
  // direction), one per line, or "" if valid.
  std::string Validate() const;
};

}  // namespace semloc
