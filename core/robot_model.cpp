#include "core/robot_model.h"

#include <cmath>
#include <sstream>

namespace semloc {
namespace {

std::string FormatValue(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

// OdometryModel's violations as members of RobotModel ("RobotModel.odometry.rate_hz ...").
std::string OdometryViolations(const OdometryModel& odometry) {
  const std::string own_prefix = "OdometryModel.";
  std::istringstream in(odometry.Validate());
  std::string line;
  std::string result;
  while (std::getline(in, line)) {
    if (line.rfind(own_prefix, 0) == 0) line = line.substr(own_prefix.size());
    if (!line.empty()) result += "RobotModel.odometry." + line + "\n";
  }
  return result;
}

}  // namespace

std::string RobotModel::Validate() const {
  std::string violations;
  const auto check = [&](bool ok, const char* name, double value, const char* wanted) {
    if (!ok || !std::isfinite(value)) {
      violations += std::string("RobotModel.") + name + " = " + FormatValue(value) +
                    ": must be a finite number " + wanted + " (metres)\n";
    }
  };
  check(camera_height_m > 0.0, "camera_height_m", camera_height_m, "> 0");
  check(footprint_radius_m > 0.0, "footprint_radius_m", footprint_radius_m, "> 0");
  check(wheel_base_m > 0.0, "wheel_base_m", wheel_base_m, "> 0");
  check(ground_clearance_m >= 0.0, "ground_clearance_m", ground_clearance_m, ">= 0");
  return violations + OdometryViolations(odometry);
}

}  // namespace semloc
