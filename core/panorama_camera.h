#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace semloc {

// How panorama rows map to elevation. Columns always map linearly to bearing.
enum class PanoramaModel {
  kCylindrical,      // rows linear in tan(elevation): a cylinder of unit radius unrolled.
  kEquirectangular,  // rows linear in elevation.
};

std::string ToString(PanoramaModel model);  // "cylindrical" | "equirectangular".
// Throws InputError naming `key` if `text` is neither.
PanoramaModel ParsePanoramaModel(const std::string& text, const std::string& key = "model");

// A 360-degree panorama camera at the camera centre, in the robot frame R (x forward, y left,
// z up). Column u (0 = leftmost) looks at bearing pi - 2*pi*(u + 0.5)/width, so the centre
// column looks forward and the left half shows the robot's left (docs/design.md). Row v (0 = top)
// spans [min_elevation, max_elevation] (radians) top to bottom, per `model`.
//
// Continuous image coordinates: pixel (u, v) covers [u, u+1) x [v, v+1); its centre is
// (u + 0.5, v + 0.5).
struct PanoramaCamera {
  int width = 2048;
  int height = 512;
  PanoramaModel model = PanoramaModel::kCylindrical;
  double min_elevation = -0.7853981633974483;  // radians; -45 deg (semloc's choice).
  double max_elevation = 0.7853981633974483;   // radians; +45 deg.

  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;

  // Bearing (radians, [-pi, pi)) of continuous column coordinate x.
  double BearingOfX(double x) const;
  // Bearing of the centre of column u.
  double BearingOfColumn(int u) const { return BearingOfX(u + 0.5); }
  // Continuous column coordinate in [0, width) that looks at `bearing` (any finite radians).
  double XOfBearing(double bearing) const;
  // Integer column in [0, width) whose pixel contains `bearing`.
  int ColumnOfBearing(double bearing) const;

  // Elevation (radians) of continuous row coordinate y.
  double ElevationOfY(double y) const;
  double ElevationOfRow(int v) const { return ElevationOfY(v + 0.5); }
  // Continuous row coordinate of `elevation`; may fall outside [0, height).
  double YOfElevation(double elevation) const;

  // Unit ray in the camera frame (axes as R) through continuous coordinates (x, y).
  Eigen::Vector3d RayOfPixel(double x, double y) const;
  // Continuous (x, y) of a direction in the camera frame; nullopt if it is outside the
  // vertical field of view or is (nearly) vertical.
  std::optional<Eigen::Vector2d> PixelOfRay(const Eigen::Vector3d& direction) const;
};

}  // namespace semloc
