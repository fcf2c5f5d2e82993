#include "core/degradation_model.h"

#include <cmath>
#include <sstream>

namespace semloc {
namespace {

std::string FormatValue(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

}  // namespace

std::string DegradationModel::Validate() const {
  std::string violations;
  const auto check = [&](bool ok, const char* name, double value, const char* wanted) {
    if (!ok) {
      violations += std::string("DegradationModel.") + name + " = " + FormatValue(value) +
                    ": must be " + wanted + "\n";
    }
  };
  const auto finite = [](double value) { return std::isfinite(value); };
  check(finite(exposure_time_s) && exposure_time_s >= 0.0, "exposure_time_s", exposure_time_s,
        ">= 0 (seconds)");
  check(finite(max_motion_blur_px) && max_motion_blur_px >= 1.0, "max_motion_blur_px",
        max_motion_blur_px, ">= 1 (pixels)");
  check(finite(gaussian_sigma) && gaussian_sigma >= 0.0, "gaussian_sigma", gaussian_sigma,
        ">= 0 (8-bit levels)");
  check(finite(shot_noise_scale) && shot_noise_scale >= 0.0, "shot_noise_scale", shot_noise_scale,
        ">= 0 (8-bit levels)");
  check(finite(exposure_gain) && exposure_gain > 0.0, "exposure_gain", exposure_gain, "> 0");
  check(finite(exposure_ev), "exposure_ev", exposure_ev, "finite (stops)");
  check(finite(gamma) && gamma > 0.0, "gamma", gamma, "> 0");
  check(finite(downsample_factor) && downsample_factor >= 1.0, "downsample_factor",
        downsample_factor, ">= 1");
  check(finite(lighting_variation) && lighting_variation >= 0.0 && lighting_variation < 1.0,
        "lighting_variation", lighting_variation, "in [0, 1)");
  check(lighting_cycles >= 1 && lighting_cycles <= kMaxLightingCycles, "lighting_cycles",
        lighting_cycles, ("in [1, " + std::to_string(kMaxLightingCycles) + "]").c_str());
  return violations;
}

bool DegradationModel::IsIdentity() const {
  return exposure_time_s == 0.0 && gaussian_sigma == 0.0 && shot_noise_scale == 0.0 &&
         ExposureFactor() == 1.0 && gamma == 1.0 && downsample_factor == 1.0 &&
         lighting_variation == 0.0;
}

double DegradationModel::ExposureFactor() const { return exposure_gain * std::exp2(exposure_ev); }

}  // namespace semloc
