// SceneParser: the scene's geometry (floor, classes, structure, objects, distractors, clutter).
#include <algorithm>
#include <utility>

#include "scenes/internal/scene_parser.h"
#include "scenes/mesh.h"

namespace semloc::scenes::internal {
namespace {

const std::vector<std::string> kFloorKeys = {"min", "max"};
const std::vector<std::string> kMeshStructureKeys = {"mesh",  "xyz", "yaw_deg",
                                                     "scale", "up",  "variation"};
const std::vector<std::string> kBoxStructureKeys = {"box", "xyz", "yaw_deg", "material",
                                                    "variation"};
const std::vector<std::string> kClassKeys = {"mesh", "scale", "up"};
const std::vector<std::string> kObjectKeys = {"class",     "xyz",   "yaw_deg",  "roll_deg",
                                              "pitch_deg", "scale", "variation"};
const std::vector<std::string> kDistractorKeys = {"mesh",      "xyz",   "yaw_deg", "roll_deg",
                                                  "pitch_deg", "scale", "up",      "variation"};
const std::vector<std::string> kClutterKeys = {
    "class", "mesh", "scale", "up", "count", "region", "drop_z", "orientation", "variation"};

bool IsClassName(const std::string& name) {
  if (name.empty() || !(name[0] >= 'a' && name[0] <= 'z')) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

}  // namespace

void SceneParser::ParseFloor(const TreeNode& floor) {
  if (!read_.CheckMap(floor, "{min: [x, y], max: [x, y]} (metres)", "floor", kFloorKeys)) {
    return;
  }
  const std::string expected = "a list of two numbers (metres)";
  const TreeNode* min = read_.Get(floor, "min", /*required=*/true, expected);
  const TreeNode* max = read_.Get(floor, "max", /*required=*/true, expected);
  std::optional<Eigen::VectorXd> min_xy, max_xy;
  if (min != nullptr) min_xy = read_.Numbers(*min, 2, Bound::kAny, "metres");
  if (max != nullptr) max_xy = read_.Numbers(*max, 2, Bound::kAny, "metres");
  if (!min_xy || !max_xy) return;
  if (!((*min_xy).array() < (*max_xy).array()).all()) {
    read_.Report(*min, "x and y each less than floor.max = " + max->FlowText());
    return;
  }
  scene_.floor_min = *min_xy;
  scene_.floor_max = *max_xy;
  floor_valid_ = true;
}

void SceneParser::ParseClasses(const TreeNode& classes) {
  if (!classes.IsMap()) {
    read_.Report(classes, "a map of class name to {mesh, scale, up}");
    return;
  }
  for (const TreeNode::Entry& entry : classes.entries) {
    if (!IsClassName(entry.key)) {
      read_.ReportKey(entry,
                      "a class name: a lowercase letter, then lowercase letters, digits or _");
    }
    // A malformed class still gets its id, so its objects are not reported as unknown too.
    const bool is_map =
        read_.CheckMap(entry.value, "a map {mesh, scale, up}", "a class", kClassKeys);
    LandmarkClass landmark_class;
    landmark_class.name = entry.key;
    landmark_class.class_id = static_cast<int>(scene_.classes.size()) + 1;
    landmark_class.source = entry.key_source;
    if (!is_map) {
      scene_.classes.push_back(std::move(landmark_class));
      continue;
    }
    ReadNumber(entry.value, "scale", Bound::kPositive, "", landmark_class.mesh.scale);
    ReadUp(entry.value, landmark_class.mesh.up);
    if (auto path = ReadMesh(entry.value)) {
      landmark_class.mesh.path = *path;
      RememberMesh(entry.value, landmark_class.mesh);
    }
    scene_.classes.push_back(std::move(landmark_class));
  }
}

void SceneParser::ParseStructure(const TreeNode& item) {
  const std::string what = "a map with mesh: FILE or box: [sx, sy, sz]";
  if (!item.IsMap()) {
    read_.Report(item, what);
    return;
  }
  const bool is_box = item.Find("box") != nullptr;
  if (is_box && item.Find("mesh") != nullptr) {
    read_.Report(item, "either mesh or box, not both");
    return;
  }
  StructureElement element;
  element.source = item.source;
  if (is_box) {
    read_.CheckMap(item, what, "a box structure element", kBoxStructureKeys);
    if (auto size = read_.Numbers(*item.Find("box"), 3, Bound::kPositive, "metres")) {
      element.box_size = *size;
    }
    element.placement = ReadPlacement(item, /*xyz_required=*/true, /*with_scale=*/false);
    element.material = "concrete";
    if (const TreeNode* material = item.Find("material")) {
      std::vector<std::pair<std::string, std::string>> choices;
      for (const std::string& name : BoxMaterialNames()) choices.emplace_back(name, name);
      if (auto value = read_.Choice(*material, choices)) element.material = *value;
    }
  } else {
    read_.CheckMap(item, what, "a mesh structure element", kMeshStructureKeys);
    MeshRef mesh;
    ReadUp(item, mesh.up);
    element.placement = ReadPlacement(item, /*xyz_required=*/false, /*with_scale=*/true);
    if (auto path = ReadMesh(item)) {
      mesh.path = *path;
      RememberMesh(item, mesh);
    }
    element.mesh = mesh;
  }
  element.variation = ReadVariation(item, Section::kStructure, scene_.structure.size());
  scene_.structure.push_back(std::move(element));
}

void SceneParser::ParseObject(const TreeNode& item) {
  if (!read_.CheckMap(item, "a map {class, xyz, yaw_deg, scale, variation}", "an object",
                      kObjectKeys)) {
    return;
  }
  ObjectInstance object;
  object.source = item.source;
  object.instance_id = static_cast<int>(scene_.objects.size()) + 1;
  if (const TreeNode* name = read_.Get(item, "class", /*required=*/true, "a class name")) {
    if (auto text = read_.Text(*name, "a class name")) {
      if (const LandmarkClass* found = FindClass(*name, *text)) {
        object.class_name = found->name;
        object.class_id = found->class_id;
      }
    }
  }
  object.placement = ReadPlacement(item, /*xyz_required=*/true, /*with_scale=*/true);
  object.variation = ReadVariation(item, Section::kObjects, scene_.objects.size());
  scene_.objects.push_back(std::move(object));
}

void SceneParser::ParseDistractor(const TreeNode& item) {
  if (!read_.CheckMap(item, "a map {mesh, xyz, yaw_deg, scale, up, variation}", "a distractor",
                      kDistractorKeys)) {
    return;
  }
  Distractor distractor;
  distractor.source = item.source;
  ReadUp(item, distractor.mesh.up);
  distractor.placement = ReadPlacement(item, /*xyz_required=*/true, /*with_scale=*/true);
  if (auto path = ReadMesh(item)) {
    distractor.mesh.path = *path;
    RememberMesh(item, distractor.mesh);
  }
  distractor.variation = ReadVariation(item, Section::kDistractors, scene_.distractors.size());
  scene_.distractors.push_back(std::move(distractor));
}

void SceneParser::ParseClutter(const TreeNode& item) {
  if (!read_.CheckMap(item,
                      "a map {class or mesh, scale, up, count, region, drop_z, orientation, "
                      "variation}",
                      "a clutter item", kClutterKeys)) {
    return;
  }
  ClutterItem clutter;
  clutter.source = item.source;
  const TreeNode* class_node = item.Find("class");
  const TreeNode* mesh_node = item.Find("mesh");
  if ((class_node == nullptr) == (mesh_node == nullptr)) {
    read_.Report(item, "exactly one of class: NAME or mesh: FILE");
  } else if (class_node != nullptr) {
    if (item.Find("up") != nullptr)
      read_.Report(*item.Find("up"), "no up with class (the class's mesh has it)");
    if (auto text = read_.Text(*class_node, "a class name")) {
      if (const LandmarkClass* found = FindClass(*class_node, *text)) {
        clutter.class_name = found->name;
        clutter.class_id = found->class_id;
      }
    }
  } else {
    MeshRef mesh;
    ReadUp(item, mesh.up);
    if (auto path = ReadMesh(item)) {
      mesh.path = *path;
      RememberMesh(item, mesh);
    }
    clutter.mesh = mesh;
  }
  ReadNumber(item, "scale", Bound::kPositive, "", clutter.scale);
  if (const TreeNode* count = item.Find("count")) {
    if (auto value = read_.Integer(*count, 1)) clutter.count = static_cast<int>(*value);
  }
  ParseClutterRegion(item, clutter);
  ParseClutterDropZ(item, clutter);
  if (const TreeNode* orientation = item.Find("orientation")) {
    if (auto value = read_.Choice<bool>(*orientation, {{"random", false}, {"upright", true}})) {
      clutter.upright = *value;
    }
  }
  clutter.variation = ReadVariation(item, Section::kClutter, scene_.clutter.size());
  scene_.clutter.push_back(std::move(clutter));
}

void SceneParser::ParseClutterRegion(const TreeNode& item, ClutterItem& clutter) {
  const std::string region_text = "{min: [x, y], max: [x, y]} (metres, on the floor)";
  const TreeNode* region = read_.Get(item, "region", /*required=*/true, region_text);
  if (region == nullptr || !read_.CheckMap(*region, region_text, "clutter region", kFloorKeys)) {
    return;
  }
  const std::string expected = "a list of two numbers (metres)";
  const TreeNode* min = read_.Get(*region, "min", /*required=*/true, expected);
  const TreeNode* max = read_.Get(*region, "max", /*required=*/true, expected);
  std::optional<Eigen::VectorXd> min_xy, max_xy;
  if (min != nullptr) min_xy = read_.Numbers(*min, 2, Bound::kAny, "metres");
  if (max != nullptr) max_xy = read_.Numbers(*max, 2, Bound::kAny, "metres");
  if (!min_xy || !max_xy) return;
  CheckOnFloor(*min, *min_xy);
  CheckOnFloor(*max, *max_xy);
  if (!((*min_xy).array() <= (*max_xy).array()).all()) {
    read_.Report(*min, "x and y each at most region.max = " + max->FlowText());
  }
  clutter.region_min = *min_xy;
  clutter.region_max = *max_xy;
}

void SceneParser::ParseClutterDropZ(const TreeNode& item, ClutterItem& clutter) {
  const TreeNode* drop_z =
      read_.Get(item, "drop_z", /*required=*/true, DescribeNumber(Bound::kPositive, "metres"));
  if (drop_z == nullptr) return;
  if (auto value = read_.Number(*drop_z, Bound::kPositive, "metres")) {
    if (scene_.ceiling_height_m > 0.0 && *value >= scene_.ceiling_height_m) {
      read_.Report(*drop_z, "a number > 0 and below ceiling_height (" +
                                FormatNumber(scene_.ceiling_height_m) + ") (metres)");
    } else {
      clutter.drop_z_m = *value;
    }
  }
}

}  // namespace semloc::scenes::internal
