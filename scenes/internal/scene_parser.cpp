// SceneParser: the top level of a scene and the readers its sections share.
#include "scenes/internal/scene_parser.h"

#include <algorithm>

#include "core/angles.h"
#include "core/random.h"

namespace semloc::scenes::internal {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kSceneKeys = {
    "format",   "name",      "include",     "floor",        "ceiling_height",   "structure",
    "classes",  "objects",   "distractors", "robot",        "trajectory",       "sensors",
    "lighting", "variation", "clutter",     "degradations", "detector_settings"};
const std::vector<std::string> kVariationKeys = {"color_jitter", "texture_variant", "seed"};

bool OnFloor(const SceneDescription& scene, const Eigen::Vector2d& xy) {
  return (xy.array() >= scene.floor_min.array()).all() &&
         (xy.array() <= scene.floor_max.array()).all();
}

// "[x0, x1] x [y0, y1]". Appended piece by piece: GCC 12 misreads chained `+` on temporaries
// here as overlapping copies (-Wrestrict) once inlined.
std::string FloorText(const SceneDescription& scene) {
  std::string text = "[";
  text += FormatNumber(scene.floor_min.x());
  text += ", ";
  text += FormatNumber(scene.floor_max.x());
  text += "] x [";
  text += FormatNumber(scene.floor_min.y());
  text += ", ";
  text += FormatNumber(scene.floor_max.y());
  text += "]";
  return text;
}

}  // namespace

SceneDescription SceneParser::Parse(const TreeNode& root) {
  if (!read_.CheckMap(root, "a map of scene keys", "a scene", kSceneKeys)) return scene_;
  if (const TreeNode* name = read_.Get(root, "name", /*required=*/true, "a scene name (text)")) {
    if (auto text = read_.Text(*name, "a scene name (text)")) scene_.name = *text;
  }
  if (const TreeNode* variation = root.Find("variation")) ParseSceneVariation(*variation);
  if (const TreeNode* floor =
          read_.Get(root, "floor", /*required=*/true, "{min: [x, y], max: [x, y]} (metres)")) {
    ParseFloor(*floor);
  }
  if (const TreeNode* height = read_.Get(root, "ceiling_height", /*required=*/true,
                                         DescribeNumber(Bound::kPositive, "metres"))) {
    if (auto value = read_.Number(*height, Bound::kPositive, "metres")) {
      scene_.ceiling_height_m = *value;
    }
  }
  if (const TreeNode* classes = root.Find("classes")) ParseClasses(*classes);
  if (const TreeNode* list = root.Find("structure")) {
    ForEachItem(*list, "a list of structure elements",
                [this](const TreeNode& item) { ParseStructure(item); });
  }
  if (const TreeNode* list = root.Find("objects")) {
    ForEachItem(*list, "a list of objects", [this](const TreeNode& item) { ParseObject(item); });
  }
  if (const TreeNode* list = root.Find("distractors")) {
    ForEachItem(*list, "a list of distractors",
                [this](const TreeNode& item) { ParseDistractor(item); });
  }
  ParseRobot(root.Find("robot"));
  if (const TreeNode* trajectory = root.Find("trajectory")) ParseTrajectory(*trajectory);
  if (const TreeNode* list = root.Find("clutter")) {
    ForEachItem(*list, "a list of clutter items",
                [this](const TreeNode& item) { ParseClutter(item); });
  }
  if (const TreeNode* sensors = root.Find("sensors")) ParseSensors(*sensors);
  if (const TreeNode* lighting = root.Find("lighting")) ParseLighting(*lighting);
  if (const TreeNode* degradations = root.Find("degradations")) {
    ParseDegradations(*degradations);
  }
  if (const TreeNode* settings = root.Find("detector_settings")) ParseDetectorSettings(*settings);
  return scene_;
}

void SceneParser::ReadNumber(const TreeNode& map, const std::string& key, Bound bound,
                             const std::string& unit, double& out) {
  if (const TreeNode* node = map.Find(key)) {
    if (auto value = read_.Number(*node, bound, unit)) out = *value;
  }
}

void SceneParser::ReadYaw(const TreeNode& map, const std::string& key, double& out_rad) {
  if (const TreeNode* node = map.Find(key)) {
    if (auto value = read_.Number(*node, Bound::kAny, "degrees")) {
      out_rad = WrapAngle(DegToRad(*value));
    }
  }
}

void SceneParser::ReadUp(const TreeNode& map, UpAxis& out) {
  if (const TreeNode* node = map.Find("up")) {
    if (auto value = read_.Choice<UpAxis>(*node, {{"z", UpAxis::kZ}, {"y", UpAxis::kY}})) {
      out = *value;
    }
  }
}

std::optional<fs::path> SceneParser::ReadMesh(const TreeNode& map) {
  const TreeNode* node = read_.Get(map, "mesh", /*required=*/true, "a mesh file name");
  if (node == nullptr) return std::nullopt;
  return read_.Path(*node, "a mesh file name");
}

void SceneParser::RememberMesh(const TreeNode& map, const MeshRef& ref) {
  const TreeNode* node = map.Find("mesh");
  mesh_uses_.push_back(
      MeshUse{ref, FileUse{ref.path, node->source, node->key_path, node->FlowText()}});
}

Placement SceneParser::ReadPlacement(const TreeNode& map, bool xyz_required, bool with_scale) {
  Placement placement;
  const std::string expected = "a list of three numbers (metres)";
  if (const TreeNode* xyz = read_.Get(map, "xyz", xyz_required, expected)) {
    if (auto value = read_.Numbers(*xyz, 3, Bound::kAny, "metres")) placement.xyz = *value;
  }
  ReadYaw(map, "yaw_deg", placement.yaw);
  // Only objects and distractors list these keys, so CheckMap rejects them elsewhere.
  ReadYaw(map, "roll_deg", placement.roll);
  ReadYaw(map, "pitch_deg", placement.pitch);
  if (with_scale) ReadNumber(map, "scale", Bound::kPositive, "", placement.scale);
  return placement;
}

void SceneParser::ParseVariationKeys(const TreeNode& node, Variation& out, bool& has_seed) {
  if (!read_.CheckMap(node, "a map {color_jitter, texture_variant, seed}", "variation",
                      kVariationKeys)) {
    return;
  }
  ReadNumber(node, "color_jitter", Bound::kUnit, "", out.color_jitter);
  if (const TreeNode* variant = node.Find("texture_variant")) {
    if (auto value = read_.Integer(*variant, 0)) out.texture_variant = static_cast<int>(*value);
  }
  if (const TreeNode* seed = node.Find("seed")) {
    has_seed = true;
    if (auto value = read_.Unsigned(*seed)) out.seed = *value;
  }
}

void SceneParser::ParseSceneVariation(const TreeNode& node) {
  bool has_seed = false;
  ParseVariationKeys(node, scene_.variation, has_seed);
}

Variation SceneParser::ReadVariation(const TreeNode& map, Section section, std::size_t index) {
  Variation variation = scene_.variation;
  bool has_seed = false;
  if (const TreeNode* node = map.Find("variation")) {
    ParseVariationKeys(*node, variation, has_seed);
  }
  if (!has_seed) {
    // The section is the stream (high 32 bits), the entry's index its element.
    variation.seed = DeriveSeed(scene_.variation.seed, static_cast<std::uint64_t>(section) << 32,
                                static_cast<std::uint64_t>(index));
  }
  return variation;
}

void SceneParser::CheckOnFloor(const TreeNode& node, const Eigen::Vector2d& xy) {
  if (floor_valid_ && !OnFloor(scene_, xy)) {
    read_.Report(node, "a point on the floor " + FloorText(scene_));
  }
}

const LandmarkClass* SceneParser::FindClass(const TreeNode& node, const std::string& name) {
  const auto it = std::find_if(scene_.classes.begin(), scene_.classes.end(),
                               [&](const LandmarkClass& c) { return c.name == name; });
  if (it != scene_.classes.end()) return &*it;
  std::string known;
  for (const LandmarkClass& c : scene_.classes) known += (known.empty() ? "" : ", ") + c.name;
  read_.Report(node, "one of the classes: " + (known.empty() ? std::string("(none)") : known));
  return nullptr;
}

void SceneParser::ParseDetectorSettings(const TreeNode& node) {
  const std::string what = "a detector settings file name";
  if (auto path = read_.Path(node, what)) {
    scene_.detector_settings = *path;
    detector_settings_use_ = FileUse{*path, node.source, node.key_path, node.FlowText()};
  }
}

}  // namespace semloc::scenes::internal
