#include "core/degradation_model.h"

#include <cmath>
#include <string>

#include "core/validation.h"

namespace semloc {
std::string DegradationModel::Validate() const {
  std::string v;
  const std::string p = "DegradationModel";
  RequireFinite(v, exposure_time_s >= 0.0, p, "exposure_time_s", exposure_time_s, ">= 0 (seconds)");
  RequireFinite(v, max_motion_blur_px >= 1.0, p, "max_motion_blur_px", max_motion_blur_px,
                ">= 1 (pixels)");
  RequireFinite(v, gaussian_sigma >= 0.0, p, "gaussian_sigma", gaussian_sigma,
                ">= 0 (8-bit levels)");
  RequireFinite(v, shot_noise_scale >= 0.0, p, "shot_noise_scale", shot_noise_scale,
                ">= 0 (8-bit levels)");
  RequireFinite(v, exposure_gain > 0.0, p, "exposure_gain", exposure_gain, "> 0");
  RequireFinite(v, true, p, "exposure_ev", exposure_ev, "finite (stops)");
  RequireFinite(v, gamma > 0.0, p, "gamma", gamma, "> 0");
  RequireFinite(v, downsample_factor >= 1.0, p, "downsample_factor", downsample_factor, ">= 1");
  RequireFinite(v, lighting_variation >= 0.0 && lighting_variation < 1.0, p, "lighting_variation",
                lighting_variation, "in [0, 1)");
  RequireFinite(v, lighting_cycles >= 1 && lighting_cycles <= kMaxLightingCycles, p,
                "lighting_cycles", lighting_cycles,
                "in [1, " + std::to_string(kMaxLightingCycles) + "]");
  return v;
}

bool DegradationModel::IsIdentity() const {
  return exposure_time_s == 0.0 && gaussian_sigma == 0.0 && shot_noise_scale == 0.0 &&
         ExposureFactor() == 1.0 && gamma == 1.0 && downsample_factor == 1.0 &&
         lighting_variation == 0.0;
}

double DegradationModel::ExposureFactor() const { return exposure_gain * std::exp2(exposure_ev); }

}  // namespace semloc
