// SceneParser: the sensors the robot carries (`sensors:` panorama and lasers).
#include <cmath>
#include <utility>

#include "core/angles.h"
#include "scenes/internal/scene_parser.h"

namespace semloc::scenes::internal {
namespace {

const std::vector<std::string> kPanoramaKeys = {"width", "height", "model", "min_elevation_deg",
                                                "max_elevation_deg"};
const std::vector<std::string> kLaserNoiseKeys = {"range_sigma", "dropout_probability",
                                                  "max_range_probability", "angular_jitter_deg",
                                                  "no_return_as_max_range"};
const std::vector<std::string> kLaser2dKeys = {
    "fov_deg", "resolution_deg", "mount_height", "scan_rate_hz", "min_range", "max_range", "noise"};
const std::vector<std::string> kLaser3dKeys = {
    "beams",        "columns",          "min_elevation_deg", "max_elevation_deg",
    "mount_height", "rotation_rate_hz", "min_range",         "max_range",
    "noise"};
const std::vector<std::string> kTiltingLaserKeys = {
    "resolution_deg",    "line_rate_hz", "pan_rate_deg_s",
    "pan_min_deg",       "pan_max_deg",  "min_elevation_deg",
    "max_elevation_deg", "mount_height", "min_range",
    "max_range",         "noise"};

// Largest elevation a panorama may see, degrees: tan() of the cylindrical model blows up at 90.
constexpr double kMaxElevationDeg = 89.0;

}  // namespace

// Each sensor section has its own parser; a new sensor adds a row here.
void SceneParser::ParseSensors(const TreeNode& node) {
  using SectionParser = void (SceneParser::*)(const TreeNode&);
  static const std::vector<std::pair<std::string, SectionParser>> kSections = {
      {"panorama", &SceneParser::ParsePanorama}, {"laser_2d", &SceneParser::ParseLaser2d},
      {"laser_3d", &SceneParser::ParseLaser3d},  {"tilting_laser", &SceneParser::ParseTiltingLaser},
      {"camera", &SceneParser::ParseCamera},
  };
  std::vector<std::string> known;
  for (const auto& section : kSections) known.push_back(section.first);
  if (!read_.CheckMap(node, "a map of sensor sections", "sensors", known)) return;
  for (const auto& [key, parse] : kSections) {
    if (const TreeNode* section = node.Find(key)) (this->*parse)(*section);
  }
}

void SceneParser::ParsePanorama(const TreeNode& node) {
  if (!read_.CheckMap(node, "a map of panorama settings", "sensors.panorama", kPanoramaKeys)) {
    return;
  }
  PanoramaCamera& camera = scene_.sensors.panorama;
  if (const TreeNode* width = node.Find("width")) {
    if (auto value = read_.Integer(*width, 1)) camera.width = static_cast<int>(*value);
  }
  if (const TreeNode* height = node.Find("height")) {
    if (auto value = read_.Integer(*height, 1)) camera.height = static_cast<int>(*value);
  }
  if (const TreeNode* model = node.Find("model")) {
    if (auto value = read_.Choice<PanoramaModel>(
            *model, {{"cylindrical", PanoramaModel::kCylindrical},
                     {"equirectangular", PanoramaModel::kEquirectangular}})) {
      camera.model = *value;
    }
  }
  const std::string range = "a number in (-89, 89) (degrees)";
  const auto read_elevation = [&](const char* key, double& out_rad) -> const TreeNode* {
    const TreeNode* elevation = node.Find(key);
    if (elevation == nullptr) return nullptr;
    if (auto value = read_.Number(*elevation, Bound::kAny, "degrees")) {
      if (std::abs(*value) >= kMaxElevationDeg) {
        read_.Report(*elevation, range);
      } else {
        out_rad = DegToRad(*value);
        return elevation;
      }
    }
    return nullptr;
  };
  const TreeNode* min = read_elevation("min_elevation_deg", camera.min_elevation);
  const TreeNode* max = read_elevation("max_elevation_deg", camera.max_elevation);
  if (!(camera.min_elevation < camera.max_elevation)) {
    const TreeNode& at = min != nullptr ? *min : (max != nullptr ? *max : node);
    read_.Report(at, "min_elevation_deg < max_elevation_deg (" +
                         FormatNumber(RadToDeg(camera.max_elevation)) + ")");
  }
}

void SceneParser::ReadDegrees(const TreeNode& map, const std::string& key, Bound bound,
                              double& out_rad) {
  if (const TreeNode* node = map.Find(key)) {
    if (auto value = read_.Number(*node, bound, "degrees")) out_rad = DegToRad(*value);
  }
}

void SceneParser::ReadElevation(const TreeNode& map, const std::string& key, double& out_rad) {
  if (const TreeNode* node = map.Find(key)) {
    if (auto value = read_.Number(*node, Bound::kAny, "degrees")) {
      if (std::abs(*value) > 90.0) {
        read_.Report(*node, "a number in [-90, 90] (degrees)");
      } else {
        out_rad = DegToRad(*value);
      }
    }
  }
}

void SceneParser::CheckOrder(const TreeNode& node, const std::string& lower_key, double lower,
                             const std::string& upper_key, double upper, bool strict,
                             const std::string& text_of_upper) {
  if (strict ? lower < upper : lower <= upper) return;
  const TreeNode* at = node.Find(lower_key);
  if (at == nullptr) at = node.Find(upper_key);
  read_.Report(at != nullptr ? *at : node,
               lower_key + (strict ? " < " : " <= ") + upper_key + " (" + text_of_upper + ")");
}

void SceneParser::ParseLaserRange(const TreeNode& node, LaserRangeLimits& range) {
  ReadNumber(node, "min_range", Bound::kNonNegative, "metres", range.min_range_m);
  ReadNumber(node, "max_range", Bound::kPositive, "metres", range.max_range_m);
  CheckOrder(node, "min_range", range.min_range_m, "max_range", range.max_range_m,
             /*strict=*/true, FormatNumber(range.max_range_m));
}

void SceneParser::ParseLaserNoise(const TreeNode& section, const std::string& path,
                                  LaserNoise& noise) {
  const TreeNode* node = section.Find("noise");
  if (node == nullptr) return;
  if (!read_.CheckMap(*node, "a map of laser noise settings", path + ".noise", kLaserNoiseKeys)) {
    return;
  }
  ReadNumber(*node, "range_sigma", Bound::kNonNegative, "metres", noise.range_sigma_m);
  ReadNumber(*node, "dropout_probability", Bound::kUnit, "", noise.dropout_probability);
  ReadNumber(*node, "max_range_probability", Bound::kUnit, "", noise.max_range_probability);
  ReadDegrees(*node, "angular_jitter_deg", Bound::kNonNegative, noise.angular_jitter_sigma);
  if (const TreeNode* flag = node->Find("no_return_as_max_range")) {
    if (auto value = read_.Choice<bool>(*flag, {{"true", true}, {"false", false}})) {
      noise.no_return_as_max_range = *value;
    }
  }
  if (noise.dropout_probability + noise.max_range_probability > 1.0) {
    read_.Report(*node, "dropout_probability + max_range_probability <= 1");
  }
}

void SceneParser::ParseLaser2d(const TreeNode& node) {
  const std::string path = "sensors.laser_2d";
  if (!read_.CheckMap(node, "a map of planar laser settings", path, kLaser2dKeys)) return;
  PlanarLaserModel model;
  if (const TreeNode* fov = node.Find("fov_deg")) {
    if (auto value = read_.Number(*fov, Bound::kPositive, "degrees")) {
      if (*value > 360.0) {
        read_.Report(*fov, "a number in (0, 360] (degrees)");
      } else {
        model.fov = DegToRad(*value);
      }
    }
  }
  ReadDegrees(node, "resolution_deg", Bound::kPositive, model.angular_resolution);
  CheckOrder(node, "resolution_deg", model.angular_resolution, "fov_deg", model.fov,
             /*strict=*/false, FormatNumber(RadToDeg(model.fov)));
  ReadNumber(node, "mount_height", Bound::kAny, "metres", model.mount_height_m);
  ReadNumber(node, "scan_rate_hz", Bound::kPositive, "Hz", model.scan_rate_hz);
  ParseLaserRange(node, model.range);
  ParseLaserNoise(node, path, model.noise);
  scene_.sensors.laser_2d = model;
}

void SceneParser::ParseLaser3d(const TreeNode& node) {
  const std::string path = "sensors.laser_3d";
  if (!read_.CheckMap(node, "a map of spinning laser settings", path, kLaser3dKeys)) return;
  SpinningLaserModel model;
  if (const TreeNode* beams = node.Find("beams")) {
    if (auto value = read_.Integer(*beams, 1)) model.beams = static_cast<int>(*value);
  }
  if (const TreeNode* columns = node.Find("columns")) {
    if (auto value = read_.Integer(*columns, 1)) model.columns = static_cast<int>(*value);
  }
  ReadElevation(node, "min_elevation_deg", model.min_elevation);
  ReadElevation(node, "max_elevation_deg", model.max_elevation);
  CheckOrder(node, "min_elevation_deg", model.min_elevation, "max_elevation_deg",
             model.max_elevation, /*strict=*/false, FormatNumber(RadToDeg(model.max_elevation)));
  ReadNumber(node, "mount_height", Bound::kAny, "metres", model.mount_height_m);
  ReadNumber(node, "rotation_rate_hz", Bound::kPositive, "Hz", model.rotation_rate_hz);
  ParseLaserRange(node, model.range);
  ParseLaserNoise(node, path, model.noise);
  scene_.sensors.laser_3d = model;
}

void SceneParser::ParseTiltingLaser(const TreeNode& node) {
  const std::string path = "sensors.tilting_laser";
  if (!read_.CheckMap(node, "a map of tilting laser settings", path, kTiltingLaserKeys)) {
    return;
  }
  TiltingLaserModel model;
  ReadDegrees(node, "resolution_deg", Bound::kPositive, model.vertical_resolution);
  ReadNumber(node, "line_rate_hz", Bound::kPositive, "Hz", model.line_rate_hz);
  ReadDegrees(node, "pan_rate_deg_s", Bound::kPositive, model.pan_rate);
  ReadDegrees(node, "pan_min_deg", Bound::kAny, model.pan_min);
  ReadDegrees(node, "pan_max_deg", Bound::kAny, model.pan_max);
  CheckOrder(node, "pan_min_deg", model.pan_min, "pan_max_deg", model.pan_max,
             /*strict=*/false, FormatNumber(RadToDeg(model.pan_max)));
  if (model.pan_max - model.pan_min >= kTwoPi) {
    const TreeNode* at = node.Find("pan_max_deg");
    read_.Report(at != nullptr ? *at : node, "pan_max_deg - pan_min_deg < 360");
  }
  ReadElevation(node, "min_elevation_deg", model.min_elevation);
  ReadElevation(node, "max_elevation_deg", model.max_elevation);
  CheckOrder(node, "min_elevation_deg", model.min_elevation, "max_elevation_deg",
             model.max_elevation, /*strict=*/false, FormatNumber(RadToDeg(model.max_elevation)));
  ReadNumber(node, "mount_height", Bound::kAny, "metres", model.mount_height_m);
  ParseLaserRange(node, model.range);
  ParseLaserNoise(node, path, model.noise);
  scene_.sensors.tilting_laser = model;
}

}  // namespace semloc::scenes::internal
