#include "harness/detector_settings.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;

// Reads typed values out of a YAML tree, collecting every problem with file:line.
class SettingsReader {
 public:
  SettingsReader(std::string file, std::vector<Problem>& problems)
      : file_(std::move(file)), problems_(problems) {}

  void Report(const YAML::Node& node, const std::string& key, const std::string& value,
              const std::string& expected) {
    problems_.push_back(Problem{.file = file_,
                                .line = node.IsDefined() ? node.Mark().line + 1 : 0,
                                .key = key,
                                .value = value,
                                .expected = expected});
  }

  // True if `node` is a map; reports every key not in `known`.
  bool CheckMap(const YAML::Node& node, const std::string& key,
                const std::vector<std::string>& known) {
    if (!node.IsMap()) {
      Report(node, key, Text(node), "expected a map");
      return false;
    }
    for (const auto& entry : node) {
      const std::string name = entry.first.as<std::string>();
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        std::string list;
        for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
        Report(entry.first, Join(key, name), "", "unknown key; known keys: " + list);
      }
    }
    return true;
  }

  void Number(const YAML::Node& map, const std::string& parent, const std::string& name,
              double& out, double min, double max, const std::string& range) {
    const YAML::Node node = map[name];
    if (!node) return;
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value) ||
        value < min || value > max) {
      Report(node, Join(parent, name), Text(node), "expected a number " + range);
      return;
    }
    out = value;
  }

  void Integer(const YAML::Node& map, const std::string& parent, const std::string& name, int& out,
               int min) {
    const YAML::Node node = map[name];
    if (!node) return;
    int value = 0;
    if (!node.IsScalar() || !YAML::convert<int>::decode(node, value) || value < min) {
      Report(node, Join(parent, name), Text(node),
             "expected a whole number >= " + std::to_string(min));
      return;
    }
    out = value;
  }

  void Bool(const YAML::Node& map, const std::string& parent, const std::string& name, bool& out) {
    const YAML::Node node = map[name];
    if (!node) return;
    bool value = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
      Report(node, Join(parent, name), Text(node), "expected true or false");
      return;
    }
    out = value;
  }

  // A list of finite numbers; `count` > 0 requires exactly that many.
  bool Numbers(const YAML::Node& node, const std::string& key, size_t count,
               std::vector<double>& out) {
    std::vector<double> values;
    bool ok = node.IsSequence() && (count == 0 || node.size() == count) && node.size() > 0;
    for (std::size_t i = 0; ok && i < node.size(); ++i) {
      double v = 0.0;
      ok = node[i].IsScalar() && YAML::convert<double>::decode(node[i], v) && std::isfinite(v);
      values.push_back(v);
    }
    if (!ok) {
      Report(node, key, Text(node),
             count > 0 ? "expected a list of " + std::to_string(count) + " finite numbers"
                       : "expected a non-empty list of finite numbers");
      return false;
    }
    out = values;
    return true;
  }

  static std::string Join(const std::string& parent, const std::string& name) {
    return parent.empty() ? name : parent + "." + name;
  }
  static std::string Text(const YAML::Node& node) {
    if (node.IsScalar()) return node.Scalar();
    YAML::Emitter out;
    out << YAML::Flow << node;
    return out.c_str();
  }

 private:
  std::string file_;
  std::vector<Problem>& problems_;
};

void ReadSoft(SettingsReader& read, const YAML::Node& node, detection::SoftDetectorOptions& soft) {
  const std::string p = "soft";
  if (!read.CheckMap(node, p, {"block_px", "sigma_px", "min_mask_coverage", "scales", "band_deg"}))
    return;
  read.Integer(node, p, "block_px", soft.block_px, 1);
  read.Number(node, p, "sigma_px", soft.sigma_px, 1e-9, 1e9, "> 0 (pixels)");
  read.Number(node, p, "min_mask_coverage", soft.min_mask_coverage, 0.0, 1.0, "in [0, 1]");
  if (const YAML::Node scales = node["scales"]) read.Numbers(scales, p + ".scales", 0, soft.scales);
  if (const YAML::Node band = node["band_deg"]) {
    std::vector<double> deg;
    if (read.Numbers(band, p + ".band_deg", 2, deg)) {
      if (deg[0] < deg[1]) {
        soft.band_min_elevation = DegToRad(deg[0]);
        soft.band_max_elevation = DegToRad(deg[1]);
      } else {
        read.Report(band, p + ".band_deg", SettingsReader::Text(band),
                    "expected [MIN_DEG, MAX_DEG] with MIN_DEG < MAX_DEG");
      }
    }
  }
}

void ReadClassBands(SettingsReader& read, const YAML::Node& node,
                    detection::ClassBandOptions& bands) {
  const std::string p = "class_bands";
  if (!read.CheckMap(node, p, {"enabled", "margin_blocks", "heights"})) return;
  read.Bool(node, p, "enabled", bands.enabled);
  read.Number(node, p, "margin_blocks", bands.margin_blocks, 0.0, 1e9, ">= 0 (block rows)");
  const YAML::Node heights = node["heights"];
  if (!heights) return;
  if (!heights.IsMap()) {
    read.Report(heights, p + ".heights", SettingsReader::Text(heights),
                "expected a map of class name to [MIN_M, MAX_M]");
    return;
  }
  for (const auto& entry : heights) {
    const std::string name = entry.first.as<std::string>();
    std::vector<double> range;
    if (!read.Numbers(entry.second, p + ".heights." + name, 2, range)) continue;
    if (range[0] > range[1]) {
      read.Report(entry.second, p + ".heights." + name, SettingsReader::Text(entry.second),
                  "expected [MIN_M, MAX_M] with MIN_M <= MAX_M (heights of the centres, metres)");
      continue;
    }
    bands.heights[name] = ClassHeightRange{range[0], range[1]};
  }
}

void ReadHard(SettingsReader& read, const YAML::Node& node, detection::HardDetectorOptions& hard) {
  const std::string p = "hard";
  if (!read.CheckMap(
          node, p,
          {"default_threshold", "thresholds", "nms_radius_deg", "detection_half_width_deg"})) {
    return;
  }
  read.Number(node, p, "default_threshold", hard.default_threshold, 0.0, 1.0, "in [0, 1]");
  double nms_deg = RadToDeg(hard.nms_radius);
  double half_deg = RadToDeg(hard.detection_half_width);
  read.Number(node, p, "nms_radius_deg", nms_deg, 0.0, 180.0, "in [0, 180] (degrees)");
  read.Number(node, p, "detection_half_width_deg", half_deg, 0.0, 180.0, "in [0, 180] (degrees)");
  if (node["nms_radius_deg"]) hard.nms_radius = DegToRad(nms_deg);
  if (node["detection_half_width_deg"]) hard.detection_half_width = DegToRad(half_deg);
  const YAML::Node thresholds = node["thresholds"];
  if (!thresholds) return;
  if (!thresholds.IsMap()) {
    read.Report(thresholds, p + ".thresholds", SettingsReader::Text(thresholds),
                "expected a map of class name to threshold");
    return;
  }
  for (const auto& entry : thresholds) {
    const std::string name = entry.first.as<std::string>();
    double value = -1.0;
    read.Number(thresholds, p + ".thresholds", name, value, 0.0, 1.0, "in [0, 1]");
    if (value >= 0.0) hard.thresholds[name] = value;
  }
}

void ReadConditioning(SettingsReader& read, const YAML::Node& node,
                      detection::HeatmapConditioningOptions& conditioning) {
  const std::string p = "conditioning";
  if (!read.CheckMap(node, p, {"tophat_width_deg", "stretch"})) return;
  double width_deg = RadToDeg(conditioning.tophat_width);
  read.Number(node, p, "tophat_width_deg", width_deg, 0.0, 179.999, "in [0, 180) (degrees)");
  if (node["tophat_width_deg"]) conditioning.tophat_width = DegToRad(width_deg);
  if (const YAML::Node stretch = node["stretch"]) {
    const std::string text = SettingsReader::Text(stretch);
    if (text == "none" || text == "max" || text == "threshold") {
      conditioning.stretch = detection::ParseContrastStretch(text, p + ".stretch");
    } else {
      read.Report(stretch, p + ".stretch", text, "expected none, max or threshold");
    }
  }
}

void ReadTemplateCut(SettingsReader& read, const YAML::Node& node, TemplateCutOptions& cut) {
  const std::string p = "templates";
  if (!read.CheckMap(node, p, {"distance_m", "margin_px", "mask"})) return;
  read.Number(node, p, "distance_m", cut.distance_m, 1e-9, 1e9, "> 0 (metres)");
  read.Integer(node, p, "margin_px", cut.margin_px, 0);
  read.Bool(node, p, "mask", cut.mask);
}

void ReadPeaks(SettingsReader& read, const YAML::Node& node, DetectorSettings& settings) {
  const std::string p = "peaks";
  if (!read.CheckMap(node, p, {"threshold", "separation_deg"})) return;
  read.Number(node, p, "threshold", settings.peak_threshold, 0.0, 1.0, "in [0, 1]");
  double separation_deg = RadToDeg(settings.peak_separation);
  read.Number(node, p, "separation_deg", separation_deg, 0.0, 180.0, "in [0, 180] (degrees)");
  if (node["separation_deg"]) settings.peak_separation = DegToRad(separation_deg);
}

}  // namespace

std::string DetectorSettings::Validate() const {
  std::ostringstream out;
  out << soft.Validate() << class_bands.Validate() << hard.Validate() << conditioning.Validate();
  out << cut.Validate();
  if (!(peak_threshold >= 0.0 && peak_threshold <= 1.0)) {
    out << "DetectorSettings.peak_threshold = " << peak_threshold << ": must be in [0, 1]\n";
  }
  if (!(peak_separation >= 0.0)) {
    out << "DetectorSettings.peak_separation = " << peak_separation << ": must be >= 0 (radians)\n";
  }
  return out.str();
}

DetectorSettings ReadDetectorSettings(const fs::path& path, const DetectorSettings& base) {
  const std::string file = path.string();
  YAML::Node root;
  try {
    if (!fs::is_regular_file(path)) {
      throw InputError(Problem{.file = file,
                               .expected = "file not found: expected a " +
                                           std::string(kDetectorSettingsFormat) + " YAML file"});
    }
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw InputError(
        Problem{.file = file, .line = e.mark.line + 1, .expected = "malformed YAML: " + e.msg});
  }
  std::vector<Problem> problems;
  SettingsReader read(file, problems);
  DetectorSettings settings = base;
  if (!read.CheckMap(
          root, "",
          {"format", "soft", "class_bands", "hard", "conditioning", "templates", "peaks"})) {
    throw InputError(std::move(problems));
  }
  const YAML::Node format = root["format"];
  if (!format || SettingsReader::Text(format) != kDetectorSettingsFormat) {
    read.Report(format, "format", format ? SettingsReader::Text(format) : "missing",
                std::string("expected ") + kDetectorSettingsFormat);
  }
  if (const YAML::Node n = root["soft"]) ReadSoft(read, n, settings.soft);
  if (const YAML::Node n = root["class_bands"]) ReadClassBands(read, n, settings.class_bands);
  if (const YAML::Node n = root["hard"]) ReadHard(read, n, settings.hard);
  if (const YAML::Node n = root["conditioning"]) ReadConditioning(read, n, settings.conditioning);
  if (const YAML::Node n = root["templates"]) ReadTemplateCut(read, n, settings.cut);
  if (const YAML::Node n = root["peaks"]) ReadPeaks(read, n, settings);
  if (problems.empty()) {
    std::istringstream violations(settings.Validate());
    for (std::string line; std::getline(violations, line);) {
      if (!line.empty()) problems.push_back(Problem{.file = file, .expected = line});
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  return settings;
}

DetectorSettings DetectorSettingsOf(const scenes::SceneDescription& scene) {
  DetectorSettings settings;
  if (scene.detector_settings) settings = ReadDetectorSettings(*scene.detector_settings, settings);
  return settings;
}

}  // namespace semloc::harness
