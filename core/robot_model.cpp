#include "core/robot_model.h"

#include <cmath>
#include <string>

#include "core/validation.h"

namespace semloc {

std::string RobotModel::Validate() const {
  std::string v;
  const std::string p = "RobotModel";
  const std::string metres = " (metres)";
  RequireFinite(v, camera_height_m > 0.0, p, "camera_height_m", camera_height_m,
                "a finite number > 0" + metres);
  RequireFinite(v, footprint_radius_m > 0.0, p, "footprint_radius_m", footprint_radius_m,
                "a finite number > 0" + metres);
  RequireFinite(v, wheel_base_m > 0.0, p, "wheel_base_m", wheel_base_m,
                "a finite number > 0" + metres);
  RequireFinite(v, ground_clearance_m >= 0.0, p, "ground_clearance_m", ground_clearance_m,
                "a finite number >= 0" + metres);
  return v + odometry.Validate("RobotModel.odometry");
}

}  // namespace semloc
