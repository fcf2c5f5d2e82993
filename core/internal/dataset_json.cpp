#include "core/internal/dataset_json.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <locale>
#include <sstream>
#include <stdexcept>

#include "core/angles.h"
#include "core/error.h"

namespace semloc::internal {
namespace {

namespace fs = std::filesystem;

Json NoiseToJson(const LaserNoise& n) {
  return Json{{"range_sigma", n.range_sigma_m},
              {"dropout_probability", n.dropout_probability},
              {"max_range_probability", n.max_range_probability},
              {"angular_jitter_deg", Deg6(n.angular_jitter_sigma)},
              {"no_return_as_max_range", n.no_return_as_max_range}};
}

LaserNoise NoiseFromJson(const nlohmann::json& j) {
  return LaserNoise{.range_sigma_m = j.at("range_sigma").get<double>(),
                    .dropout_probability = j.at("dropout_probability").get<double>(),
                    .max_range_probability = j.at("max_range_probability").get<double>(),
                    .angular_jitter_sigma = DegToRad(j.at("angular_jitter_deg").get<double>()),
                    .no_return_as_max_range = j.at("no_return_as_max_range").get<bool>()};
}

LaserRangeLimits RangeFromJson(const nlohmann::json& j) {
  return LaserRangeLimits{.min_range_m = j.at("min_range").get<double>(),
                          .max_range_m = j.at("max_range").get<double>()};
}

}  // namespace

std::string Fixed(double value, int decimals) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::fixed << std::setprecision(decimals) << value;
  return out.str();
}

double Deg6(double radians) { return std::round(RadToDeg(radians) * 1e6) / 1e6; }

Json ModelToJson(const PlanarLaserModel& m) {
  return Json{{"fov_deg", Deg6(m.fov)},           {"resolution_deg", Deg6(m.angular_resolution)},
              {"mount_height", m.mount_height_m}, {"scan_rate_hz", m.scan_rate_hz},
              {"min_range", m.range.min_range_m}, {"max_range", m.range.max_range_m},
              {"noise", NoiseToJson(m.noise)}};
}

Json ModelToJson(const SpinningLaserModel& m) {
  return Json{{"beams", m.beams},
              {"columns", m.columns},
              {"min_elevation_deg", Deg6(m.min_elevation)},
              {"max_elevation_deg", Deg6(m.max_elevation)},
              {"mount_height", m.mount_height_m},
              {"rotation_rate_hz", m.rotation_rate_hz},
              {"min_range", m.range.min_range_m},
              {"max_range", m.range.max_range_m},
              {"noise", NoiseToJson(m.noise)}};
}

Json ModelToJson(const TiltingLaserModel& m) {
  return Json{{"resolution_deg", Deg6(m.vertical_resolution)},
              {"line_rate_hz", m.line_rate_hz},
              {"pan_rate_deg_s", Deg6(m.pan_rate)},
              {"pan_min_deg", Deg6(m.pan_min)},
              {"pan_max_deg", Deg6(m.pan_max)},
              {"min_elevation_deg", Deg6(m.min_elevation)},
              {"max_elevation_deg", Deg6(m.max_elevation)},
              {"mount_height", m.mount_height_m},
              {"min_range", m.range.min_range_m},
              {"max_range", m.range.max_range_m},
              {"noise", NoiseToJson(m.noise)}};
}

LaserModel ModelFromJson(const std::string& kind, const nlohmann::json& j) {
  if (kind == "laser_2d") {
    return PlanarLaserModel{.fov = DegToRad(j.at("fov_deg").get<double>()),
                            .angular_resolution = DegToRad(j.at("resolution_deg").get<double>()),
                            .mount_height_m = j.at("mount_height").get<double>(),
                            .scan_rate_hz = j.at("scan_rate_hz").get<double>(),
                            .range = RangeFromJson(j),
                            .noise = NoiseFromJson(j.at("noise"))};
  }
  if (kind == "laser_3d") {
    return SpinningLaserModel{.beams = j.at("beams").get<int>(),
                              .min_elevation = DegToRad(j.at("min_elevation_deg").get<double>()),
                              .max_elevation = DegToRad(j.at("max_elevation_deg").get<double>()),
                              .columns = j.at("columns").get<int>(),
                              .mount_height_m = j.at("mount_height").get<double>(),
                              .rotation_rate_hz = j.at("rotation_rate_hz").get<double>(),
                              .range = RangeFromJson(j),
                              .noise = NoiseFromJson(j.at("noise"))};
  }
  if (kind == "tilting_laser") {
    return TiltingLaserModel{.vertical_resolution = DegToRad(j.at("resolution_deg").get<double>()),
                             .line_rate_hz = j.at("line_rate_hz").get<double>(),
                             .pan_rate = DegToRad(j.at("pan_rate_deg_s").get<double>()),
                             .pan_min = DegToRad(j.at("pan_min_deg").get<double>()),
                             .pan_max = DegToRad(j.at("pan_max_deg").get<double>()),
                             .min_elevation = DegToRad(j.at("min_elevation_deg").get<double>()),
                             .max_elevation = DegToRad(j.at("max_elevation_deg").get<double>()),
                             .mount_height_m = j.at("mount_height").get<double>(),
                             .range = RangeFromJson(j),
                             .noise = NoiseFromJson(j.at("noise"))};
  }
  throw std::invalid_argument("unknown laser kind '" + kind +
                              "'; expected laser_2d, laser_3d or tilting_laser");
}

}  // namespace semloc::internal
