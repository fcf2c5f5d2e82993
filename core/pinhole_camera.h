#pragma once

#include <Eigen/Core>
#include <string>

namespace semloc {

// A perspective (pinhole) camera without distortion. Its optical frame C is OpenCV's: x right,
// y down, z forward along the optical axis. Continuous pixel coordinates put column u's pixel
// over [u, u + 1), so pixel (u, v) has its centre at (u + 0.5, v + 0.5). Invariants (Validate):
// width, height >= 1; fx, fy > 0; cx, cy finite.
struct PinholeCamera {
  int width = 640;
  int height = 480;
  double fx = 554.2562584220407;  // pixels: a 60-degree horizontal field of view at 640 wide.
  double fy = 554.2562584220407;
  double cx = 320.0;
  double cy = 240.0;

  // width x height with square pixels, the principal point in the middle and `hfov` (radians,
  // in (0, pi)) across the width.
  static PinholeCamera FromFieldOfView(int width, int height, double hfov);

  // The point at z-depth `depth_m` under pixel (u, v)'s centre, in C (metres).
  Eigen::Vector3d PointAtPixel(int u, int v, double depth_m) const;
  // Continuous pixel coordinates of `point_C`; meaningful only for point_C.z() > 0.
  Eigen::Vector2d Project(const Eigen::Vector3d& point_C) const;

  // Every violated invariant, one per line ("PinholeCamera.fx = 0: must be > 0"), or "".
  std::string Validate() const;
};

}  // namespace semloc
