#include "core/panorama_camera.h"

#include <cmath>
#include <sstream>

#include "core/angles.h"
#include "core/error.h"

namespace semloc {

std::string ToString(PanoramaModel model) {
  return model == PanoramaModel::kCylindrical ? "cylindrical" : "equirectangular";
}

PanoramaModel ParsePanoramaModel(const std::string& text, const std::string& key) {
  if (text == "cylindrical") return PanoramaModel::kCylindrical;
  if (text == "equirectangular") return PanoramaModel::kEquirectangular;
  throw InputError(
      Problem{.key = key, .value = text, .expected = "cylindrical or equirectangular"});
}

std::string PanoramaCamera::Validate() const {
  std::ostringstream out;
  if (width <= 0) out << "PanoramaCamera.width = " << width << ": must be > 0\n";
  if (height <= 0) out << "PanoramaCamera.height = " << height << ": must be > 0\n";
  const double limit = DegToRad(89.0);
  if (!(std::isfinite(min_elevation) && min_elevation > -limit)) {
    out << "PanoramaCamera.min_elevation_deg = " << RadToDeg(min_elevation) << ": must be > -89\n";
  }
  if (!(std::isfinite(max_elevation) && max_elevation < limit)) {
    out << "PanoramaCamera.max_elevation_deg = " << RadToDeg(max_elevation) << ": must be < 89\n";
  }
  if (!(min_elevation < max_elevation)) {
    out << "PanoramaCamera.min_elevation_deg = " << RadToDeg(min_elevation)
        << ": must be < max_elevation_deg (" << RadToDeg(max_elevation) << ")\n";
  }
  return out.str();
}

double PanoramaCamera::BearingOfX(double x) const { return WrapAngle(kPi - kTwoPi * x / width); }

double PanoramaCamera::XOfBearing(double bearing) const {
  // Inverse of BearingOfX on [0, width): x = (pi - bearing) * width / (2 pi), taken mod width.
  double x = (kPi - WrapAngle(bearing)) * width / kTwoPi;
  if (x >= width) x -= width;
  if (x < 0.0) x += width;
  return x;
}

int PanoramaCamera::ColumnOfBearing(double bearing) const {
  const int u = static_cast<int>(std::floor(XOfBearing(bearing)));
  return u >= width ? u - width : (u < 0 ? u + width : u);
}

double PanoramaCamera::ElevationOfY(double y) const {
  const double t = y / height;
  if (model == PanoramaModel::kEquirectangular) {
    return max_elevation - t * (max_elevation - min_elevation);
  }
  const double top = std::tan(max_elevation), bottom = std::tan(min_elevation);
  return std::atan(top - t * (top - bottom));
}

double PanoramaCamera::YOfElevation(double elevation) const {
  if (model == PanoramaModel::kEquirectangular) {
    return (max_elevation - elevation) / (max_elevation - min_elevation) * height;
  }
  const double top = std::tan(max_elevation), bottom = std::tan(min_elevation);
  return (top - std::tan(elevation)) / (top - bottom) * height;
}

Eigen::Vector3d PanoramaCamera::RayOfPixel(double x, double y) const {
  const double bearing = BearingOfX(x);
  const double elevation = ElevationOfY(y);
  const double c = std::cos(elevation);
  return {c * std::cos(bearing), c * std::sin(bearing), std::sin(elevation)};
}

std::optional<Eigen::Vector2d> PanoramaCamera::PixelOfRay(const Eigen::Vector3d& direction) const {
  const double horizontal = std::hypot(direction.x(), direction.y());
  if (!(horizontal > 1e-12)) return std::nullopt;
  const double elevation = std::atan2(direction.z(), horizontal);
  if (elevation < min_elevation || elevation > max_elevation) return std::nullopt;
  const double bearing = std::atan2(direction.y(), direction.x());
  return Eigen::Vector2d(XOfBearing(bearing), YOfElevation(elevation));
}

}  // namespace semloc
