// SceneParser: how the scene looks (`lighting:`) and how the camera degrades it
// (`degradations:`).
#include "scenes/internal/scene_parser.h"

namespace semloc::scenes::internal {
namespace {

const std::vector<std::string> kLightingKeys = {"sun_direction", "sun_intensity", "ambient"};
const std::vector<std::string> kDegradationKeys = {
    "exposure_time_s",    "max_motion_blur_px", "gaussian_sigma", "shot_noise_scale",
    "exposure_gain",      "exposure_ev",        "gamma",          "downsample_factor",
    "lighting_variation", "lighting_cycles"};

}  // namespace

void SceneParser::ParseLighting(const TreeNode& node) {
  if (!read_.CheckMap(node, "a map {sun_direction, sun_intensity, ambient}", "lighting",
                      kLightingKeys)) {
    return;
  }
  LightingSpec& lighting = scene_.lighting;
  if (const TreeNode* direction = node.Find("sun_direction")) {
    if (auto value = read_.Numbers(*direction, 3, Bound::kAny, "")) {
      if (value->norm() == 0.0) {
        read_.Report(*direction, "a non-zero direction [x, y, z]");
      } else {
        lighting.sun_direction = *value;
      }
    }
  }
  ReadNumber(node, "sun_intensity", Bound::kNonNegative, "", lighting.sun_intensity);
  ReadNumber(node, "ambient", Bound::kNonNegative, "", lighting.ambient);
}

// `degradations:` (core/degradation_model.h; sim/degradation.h applies them).
void SceneParser::ParseDegradations(const TreeNode& node) {
  if (!read_.CheckMap(node, "a map of image degradation settings", "degradations",
                      kDegradationKeys)) {
    return;
  }
  DegradationModel& model = scene_.degradations;
  // A positive number that must also be >= 1.
  const auto read_at_least_one = [&](const char* key, const std::string& unit, double& out) {
    if (const TreeNode* value_node = node.Find(key)) {
      if (auto value = read_.Number(*value_node, Bound::kPositive, unit)) {
        if (*value < 1.0) {
          read_.Report(*value_node, "a number >= 1" + (unit.empty() ? "" : " (" + unit + ")"));
        } else {
          out = *value;
        }
      }
    }
  };
  ReadNumber(node, "exposure_time_s", Bound::kNonNegative, "seconds", model.exposure_time_s);
  read_at_least_one("max_motion_blur_px", "pixels", model.max_motion_blur_px);
  ReadNumber(node, "gaussian_sigma", Bound::kNonNegative, "8-bit levels", model.gaussian_sigma);
  ReadNumber(node, "shot_noise_scale", Bound::kNonNegative, "8-bit levels", model.shot_noise_scale);
  ReadNumber(node, "exposure_gain", Bound::kPositive, "", model.exposure_gain);
  ReadNumber(node, "exposure_ev", Bound::kAny, "stops", model.exposure_ev);
  ReadNumber(node, "gamma", Bound::kPositive, "", model.gamma);
  read_at_least_one("downsample_factor", "", model.downsample_factor);
  if (const TreeNode* variation = node.Find("lighting_variation")) {
    if (auto value = read_.Number(*variation, Bound::kUnit, "")) {
      if (*value >= 1.0) {
        read_.Report(*variation, "a number in [0, 1)");
      } else {
        model.lighting_variation = *value;
      }
    }
  }
  if (const TreeNode* cycles = node.Find("lighting_cycles")) {
    if (auto value = read_.Integer(*cycles, 1)) {
      if (*value > DegradationModel::kMaxLightingCycles) {
        read_.Report(*cycles, "a whole number in [1, " +
                                  std::to_string(DegradationModel::kMaxLightingCycles) + "]");
      } else {
        model.lighting_cycles = static_cast<int>(*value);
      }
    }
  }
}

}  // namespace semloc::scenes::internal
