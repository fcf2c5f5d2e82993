#pragma once

#include <filesystem>

#include "core/laser_scan.h"

namespace semloc {

// Laser scans as PCL binary PCD files (docs/formats.md: DIR/scan/000000.pcd). The cloud is
// organized (width x height as in the LaserScan) with one point per beam and these fields, all of
// which round-trip exactly:
//   x y z                 float32  LaserPoint::xyz (NaN for beams without a finite range)
//   label                 uint32   instance_id (0 = structure, distractor or nothing)
//   class_id              uint32
//   range true_range      float32  metres (+inf / NaN as in LaserPoint)
//   ox oy oz              float32  beam origin
//   dx dy dz              float32  beam direction
//   time                  float32  seconds from the scan start
//   status                uint8    LaserReturn
// Readers that only know pcl::PointXYZL still get points and instance labels.

// Writes `scan` to `path` (binary PCD). Throws InputError if the scan is inconsistent
// (LaserScan::Validate()), std::runtime_error if the file cannot be written.
void WriteLaserScanPcd(const std::filesystem::path& path, const LaserScan& scan);

// The most points ReadLaserScanPcd reads from one file (a 64-beam 3D sweep has about 130,000).
inline constexpr long kMaxPcdPoints = 10'000'000;

// Reads a file written by WriteLaserScanPcd. Throws InputError naming the file if it cannot be
// read, its header is malformed, lacks one of the fields above, or claims more than
// kMaxPcdPoints points or more than the file holds (checked before anything is allocated for
// them), or the points break LaserScan's invariants (LaserScan::Validate()).
LaserScan ReadLaserScanPcd(const std::filesystem::path& path);

}  // namespace semloc
