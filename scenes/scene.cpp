#include "scenes/scene.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>
#include <utility>

#include "core/angles.h"
#include "core/error.h"
#include "core/random.h"
#include "scenes/internal/field_reader.h"
#include "scenes/internal/yaml_tree.h"
#include "scenes/mesh.h"

namespace semloc::scenes {
namespace {

namespace fs = std::filesystem;
using internal::Bound;
using internal::FieldReader;
using internal::FormatNumber;
using internal::TreeNode;

const std::vector<std::string> kSceneKeys = {
    "format",   "name",      "include",     "floor",       "ceiling_height", "structure",
    "classes",  "objects",   "distractors", "robot",       "trajectory",     "sensors",
    "lighting", "variation", "clutter",     "degradations"};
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
const std::vector<std::string> kRobotKeys = {"camera_height", "start", "footprint_radius",
                                             "wheel_base", "odometry"};
const std::vector<std::string> kOdometryKeys = {"rate_hz", "sigma_v", "sigma_w_deg"};
const std::vector<std::string> kClutterKeys = {
    "class", "mesh", "scale", "up", "count", "region", "drop_z", "orientation", "variation"};
const std::vector<std::string> kStartKeys = {"xy", "yaw_deg"};
const std::vector<std::string> kTrajectoryKeys = {"waypoints", "speed", "frame_spacing"};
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
const std::vector<std::string> kLightingKeys = {"sun_direction", "sun_intensity", "ambient"};
const std::vector<std::string> kDegradationKeys = {
    "exposure_time_s",    "max_motion_blur_px", "gaussian_sigma", "shot_noise_scale",
    "exposure_gain",      "exposure_ev",        "gamma",          "downsample_factor",
    "lighting_variation", "lighting_cycles"};
const std::vector<std::string> kVariationKeys = {"color_jitter", "texture_variant", "seed"};

// Largest elevation a panorama may see, degrees: tan() of the cylindrical model blows up at 90.
constexpr double kMaxElevationDeg = 89.0;

// Which list an entry belongs to; mixed into the seeds of entries that do not give one.
enum class Section : std::uint64_t { kStructure = 1, kObjects = 2, kDistractors = 3, kClutter = 4 };

bool IsClassName(const std::string& name) {
  if (name.empty() || !(name[0] >= 'a' && name[0] <= 'z')) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// A mesh named by a scene entry, remembered so that LoadScene can report import failures at
// the entry.
struct MeshUse {
  MeshRef ref;
  SourceLocation source;
  std::string key;
  std::string written;
};

// Turns a merged TreeNode into a SceneDescription, reporting every problem to `problems`.
class SceneParser {
 public:
  explicit SceneParser(std::vector<Problem>& problems) : read_(problems) {}

  SceneDescription Parse(const TreeNode& root) {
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
        scene_.ceiling_height = *value;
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
    return scene_;
  }

  const std::vector<MeshUse>& mesh_uses() const { return mesh_uses_; }

 private:
  template <typename F>
  void ForEachItem(const TreeNode& list, const std::string& what, F parse_item) {
    if (!list.IsSequence()) {
      read_.Report(list, what);
      return;
    }
    for (const TreeNode& item : list.items) parse_item(item);
  }

  void ReadNumber(const TreeNode& map, const std::string& key, Bound bound, const std::string& unit,
                  double& out) {
    if (const TreeNode* node = map.Find(key)) {
      if (auto value = read_.Number(*node, bound, unit)) out = *value;
    }
  }

  // `key` in degrees into `out_rad` (radians, wrapped to [-pi, pi)).
  void ReadYaw(const TreeNode& map, const std::string& key, double& out_rad) {
    if (const TreeNode* node = map.Find(key)) {
      if (auto value = read_.Number(*node, Bound::kAny, "degrees")) {
        out_rad = WrapAngle(DegToRad(*value));
      }
    }
  }

  void ReadUp(const TreeNode& map, UpAxis& out) {
    if (const TreeNode* node = map.Find("up")) {
      if (auto value = read_.Choice<UpAxis>(*node, {{"z", UpAxis::kZ}, {"y", UpAxis::kY}})) {
        out = *value;
      }
    }
  }

  // The `mesh` of an entry (required), remembered for the mesh check.
  std::optional<fs::path> ReadMesh(const TreeNode& map) {
    const TreeNode* node = read_.Get(map, "mesh", /*required=*/true, "a mesh file name");
    if (node == nullptr) return std::nullopt;
    return read_.Path(*node, "a mesh file name");
  }

  void RememberMesh(const TreeNode& map, const MeshRef& ref) {
    const TreeNode* node = map.Find("mesh");
    mesh_uses_.push_back(MeshUse{ref, node->source, node->key_path, node->FlowText()});
  }

  // xyz (metres; required or default origin), yaw_deg and, if `with_scale`, scale.
  Placement ReadPlacement(const TreeNode& map, bool xyz_required, bool with_scale) {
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

  void ParseVariationKeys(const TreeNode& node, Variation& out, bool& has_seed) {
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

  void ParseSceneVariation(const TreeNode& node) {
    bool has_seed = false;
    ParseVariationKeys(node, scene_.variation, has_seed);
  }

  // An entry's variation: the scene-wide one, overridden key by key by the entry's; an entry
  // without a seed gets one derived from the scene seed and its place, so look-alike
  // instances still differ.
  Variation ReadVariation(const TreeNode& map, Section section, std::size_t index) {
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

  void ParseFloor(const TreeNode& floor) {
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

  bool OnFloor(const Eigen::Vector2d& xy) const {
    return (xy.array() >= scene_.floor_min.array()).all() &&
           (xy.array() <= scene_.floor_max.array()).all();
  }

  std::string FloorText() const {
    return "[" + FormatNumber(scene_.floor_min.x()) + ", " + FormatNumber(scene_.floor_max.x()) +
           "] x [" + FormatNumber(scene_.floor_min.y()) + ", " +
           FormatNumber(scene_.floor_max.y()) + "]";
  }

  void CheckOnFloor(const TreeNode& node, const Eigen::Vector2d& xy) {
    if (floor_valid_ && !OnFloor(xy)) read_.Report(node, "a point on the floor " + FloorText());
  }

  void ParseClasses(const TreeNode& classes) {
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

  void ParseStructure(const TreeNode& item) {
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

  void ParseObject(const TreeNode& item) {
    if (!read_.CheckMap(item, "a map {class, xyz, yaw_deg, scale, variation}", "an object",
                        kObjectKeys)) {
      return;
    }
    ObjectInstance object;
    object.source = item.source;
    object.instance_id = static_cast<int>(scene_.objects.size()) + 1;
    if (const TreeNode* name = read_.Get(item, "class", /*required=*/true, "a class name")) {
      if (auto text = read_.Text(*name, "a class name")) {
        const auto it = std::find_if(scene_.classes.begin(), scene_.classes.end(),
                                     [&](const LandmarkClass& c) { return c.name == *text; });
        if (it == scene_.classes.end()) {
          std::string known;
          for (const LandmarkClass& c : scene_.classes)
            known += (known.empty() ? "" : ", ") + c.name;
          read_.Report(*name,
                       "one of the classes: " + (known.empty() ? std::string("(none)") : known));
        } else {
          object.class_name = it->name;
          object.class_id = it->class_id;
        }
      }
    }
    object.placement = ReadPlacement(item, /*xyz_required=*/true, /*with_scale=*/true);
    object.variation = ReadVariation(item, Section::kObjects, scene_.objects.size());
    scene_.objects.push_back(std::move(object));
  }

  void ParseDistractor(const TreeNode& item) {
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

  void ParseRobot(const TreeNode* robot) {
    // Without robot.start the robot stands in the middle of the floor, facing +x.
    scene_.robot.start = Pose2{0.5 * (scene_.floor_min.x() + scene_.floor_max.x()),
                               0.5 * (scene_.floor_min.y() + scene_.floor_max.y()), 0.0};
    if (robot == nullptr ||
        !read_.CheckMap(*robot,
                        "a map {camera_height, start, footprint_radius, wheel_base, odometry}",
                        "robot", kRobotKeys)) {
      return;
    }
    ReadNumber(*robot, "footprint_radius", Bound::kPositive, "metres",
               scene_.robot.footprint_radius);
    ReadNumber(*robot, "wheel_base", Bound::kPositive, "metres", scene_.robot.wheel_base);
    if (const TreeNode* odometry = robot->Find("odometry")) {
      if (read_.CheckMap(*odometry, "a map {rate_hz, sigma_v, sigma_w_deg}", "robot.odometry",
                         kOdometryKeys)) {
        OdometrySpec& spec = scene_.robot.odometry;
        ReadNumber(*odometry, "rate_hz", Bound::kPositive, "Hz", spec.rate_hz);
        ReadNumber(*odometry, "sigma_v", Bound::kNonNegative, "m/s", spec.sigma_v);
        double sigma_w_deg = RadToDeg(spec.sigma_w);
        ReadNumber(*odometry, "sigma_w_deg", Bound::kNonNegative, "degrees/s", sigma_w_deg);
        spec.sigma_w = DegToRad(sigma_w_deg);
      }
    }
    if (const TreeNode* height = robot->Find("camera_height")) {
      if (auto value = read_.Number(*height, Bound::kPositive, "metres")) {
        if (scene_.ceiling_height > 0.0 && *value >= scene_.ceiling_height) {
          read_.Report(*height, "a number > 0 and below ceiling_height (" +
                                    FormatNumber(scene_.ceiling_height) + ") (metres)");
        } else {
          scene_.robot.camera_height = *value;
        }
      }
    }
    const TreeNode* start = robot->Find("start");
    if (start == nullptr ||
        !read_.CheckMap(*start, "a map {xy: [x, y], yaw_deg}", "robot.start", kStartKeys)) {
      return;
    }
    if (const TreeNode* xy =
            read_.Get(*start, "xy", /*required=*/true, "a list of two numbers (metres)")) {
      if (auto value = read_.Numbers(*xy, 2, Bound::kAny, "metres")) {
        CheckOnFloor(*xy, *value);
        scene_.robot.start.x = (*value)[0];
        scene_.robot.start.y = (*value)[1];
      }
    }
    ReadYaw(*start, "yaw_deg", scene_.robot.start.yaw);
  }

  void ParseClutter(const TreeNode& item) {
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
        const auto it = std::find_if(scene_.classes.begin(), scene_.classes.end(),
                                     [&](const LandmarkClass& c) { return c.name == *text; });
        if (it == scene_.classes.end()) {
          std::string known;
          for (const LandmarkClass& c : scene_.classes)
            known += (known.empty() ? "" : ", ") + c.name;
          read_.Report(*class_node,
                       "one of the classes: " + (known.empty() ? std::string("(none)") : known));
        } else {
          clutter.class_name = it->name;
          clutter.class_id = it->class_id;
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
    const std::string region_text = "{min: [x, y], max: [x, y]} (metres, on the floor)";
    if (const TreeNode* region = read_.Get(item, "region", /*required=*/true, region_text)) {
      if (read_.CheckMap(*region, region_text, "clutter region", kFloorKeys)) {
        const std::string expected = "a list of two numbers (metres)";
        const TreeNode* min = read_.Get(*region, "min", /*required=*/true, expected);
        const TreeNode* max = read_.Get(*region, "max", /*required=*/true, expected);
        std::optional<Eigen::VectorXd> min_xy, max_xy;
        if (min != nullptr) min_xy = read_.Numbers(*min, 2, Bound::kAny, "metres");
        if (max != nullptr) max_xy = read_.Numbers(*max, 2, Bound::kAny, "metres");
        if (min_xy && max_xy) {
          CheckOnFloor(*min, *min_xy);
          CheckOnFloor(*max, *max_xy);
          if (!((*min_xy).array() <= (*max_xy).array()).all()) {
            read_.Report(*min, "x and y each at most region.max = " + max->FlowText());
          }
          clutter.region_min = *min_xy;
          clutter.region_max = *max_xy;
        }
      }
    }
    if (const TreeNode* drop_z = read_.Get(item, "drop_z", /*required=*/true,
                                           DescribeNumber(Bound::kPositive, "metres"))) {
      if (auto value = read_.Number(*drop_z, Bound::kPositive, "metres")) {
        if (scene_.ceiling_height > 0.0 && *value >= scene_.ceiling_height) {
          read_.Report(*drop_z, "a number > 0 and below ceiling_height (" +
                                    FormatNumber(scene_.ceiling_height) + ") (metres)");
        } else {
          clutter.drop_z = *value;
        }
      }
    }
    if (const TreeNode* orientation = item.Find("orientation")) {
      if (auto value = read_.Choice<bool>(*orientation, {{"random", false}, {"upright", true}})) {
        clutter.upright = *value;
      }
    }
    clutter.variation = ReadVariation(item, Section::kClutter, scene_.clutter.size());
    scene_.clutter.push_back(std::move(clutter));
  }

  void ParseTrajectory(const TreeNode& node) {
    if (!read_.CheckMap(node, "a map {waypoints, speed, frame_spacing}", "trajectory",
                        kTrajectoryKeys)) {
      return;
    }
    TrajectorySpec trajectory;
    ReadNumber(node, "speed", Bound::kPositive, "m/s", trajectory.speed);
    ReadNumber(node, "frame_spacing", Bound::kPositive, "metres", trajectory.frame_spacing);
    const std::string expected = "a list of at least two [x, y] points (metres)";
    const TreeNode* waypoints = read_.Get(node, "waypoints", /*required=*/true, expected);
    if (waypoints == nullptr) return;
    if (!waypoints->IsSequence() || waypoints->items.size() < 2) {
      read_.Report(*waypoints, expected);
      return;
    }
    bool ok = true;
    for (const TreeNode& item : waypoints->items) {
      const std::optional<Eigen::VectorXd> xy = read_.Numbers(item, 2, Bound::kAny, "metres");
      if (!xy) {
        ok = false;
        continue;
      }
      CheckOnFloor(item, *xy);
      if (!trajectory.waypoints.empty() && trajectory.waypoints.back() == Eigen::Vector2d(*xy)) {
        read_.Report(item, "a point different from the previous waypoint");
        ok = false;
      }
      trajectory.waypoints.push_back(*xy);
    }
    if (ok) scene_.trajectory = std::move(trajectory);
  }

  // Each sensor section has its own parser; a new sensor adds a row here.
  void ParseSensors(const TreeNode& node) {
    using SectionParser = void (SceneParser::*)(const TreeNode&);
    static const std::vector<std::pair<std::string, SectionParser>> kSections = {
        {"panorama", &SceneParser::ParsePanorama},
        {"laser_2d", &SceneParser::ParseLaser2d},
        {"laser_3d", &SceneParser::ParseLaser3d},
        {"tilting_laser", &SceneParser::ParseTiltingLaser},
    };
    std::vector<std::string> known;
    for (const auto& section : kSections) known.push_back(section.first);
    if (!read_.CheckMap(node, "a map of sensor sections", "sensors", known)) return;
    for (const auto& [key, parse] : kSections) {
      if (const TreeNode* section = node.Find(key)) (this->*parse)(*section);
    }
  }

  void ParsePanorama(const TreeNode& node) {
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

  // `key` in degrees into `out_rad` (radians, not wrapped), within `bound`.
  void ReadDegrees(const TreeNode& map, const std::string& key, Bound bound, double& out_rad) {
    if (const TreeNode* node = map.Find(key)) {
      if (auto value = read_.Number(*node, bound, "degrees")) out_rad = DegToRad(*value);
    }
  }

  // An elevation in [-90, 90] degrees.
  void ReadElevation(const TreeNode& map, const std::string& key, double& out_rad) {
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

  // Reports `lower` > `upper` at the node of `lower_key` (or the section).
  void CheckOrder(const TreeNode& node, const std::string& lower_key, double lower,
                  const std::string& upper_key, double upper, bool strict,
                  const std::string& text_of_upper) {
    if (strict ? lower < upper : lower <= upper) return;
    const TreeNode* at = node.Find(lower_key);
    if (at == nullptr) at = node.Find(upper_key);
    read_.Report(at != nullptr ? *at : node,
                 lower_key + (strict ? " < " : " <= ") + upper_key + " (" + text_of_upper + ")");
  }

  void ParseLaserRange(const TreeNode& node, LaserRangeLimits& range) {
    ReadNumber(node, "min_range", Bound::kNonNegative, "metres", range.min_range_m);
    ReadNumber(node, "max_range", Bound::kPositive, "metres", range.max_range_m);
    CheckOrder(node, "min_range", range.min_range_m, "max_range", range.max_range_m,
               /*strict=*/true, FormatNumber(range.max_range_m));
  }

  void ParseLaserNoise(const TreeNode& section, const std::string& path, LaserNoise& noise) {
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

  void ParseLaser2d(const TreeNode& node) {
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

  void ParseLaser3d(const TreeNode& node) {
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

  void ParseTiltingLaser(const TreeNode& node) {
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

  void ParseLighting(const TreeNode& node) {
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

  // `degradations:` (sim/degradation.h applies them).
  void ParseDegradations(const TreeNode& node) {
    if (!read_.CheckMap(node, "a map of image degradation settings", "degradations",
                        kDegradationKeys)) {
      return;
    }
    DegradationSpec& spec = scene_.degradations;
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
    ReadNumber(node, "exposure_time_s", Bound::kNonNegative, "seconds", spec.exposure_time_s);
    read_at_least_one("max_motion_blur_px", "pixels", spec.max_motion_blur_px);
    ReadNumber(node, "gaussian_sigma", Bound::kNonNegative, "8-bit levels", spec.gaussian_sigma);
    ReadNumber(node, "shot_noise_scale", Bound::kNonNegative, "8-bit levels",
               spec.shot_noise_scale);
    ReadNumber(node, "exposure_gain", Bound::kPositive, "", spec.exposure_gain);
    ReadNumber(node, "exposure_ev", Bound::kAny, "stops", spec.exposure_ev);
    ReadNumber(node, "gamma", Bound::kPositive, "", spec.gamma);
    read_at_least_one("downsample_factor", "", spec.downsample_factor);
    if (const TreeNode* variation = node.Find("lighting_variation")) {
      if (auto value = read_.Number(*variation, Bound::kUnit, "")) {
        if (*value >= 1.0) {
          read_.Report(*variation, "a number in [0, 1)");
        } else {
          spec.lighting_variation = *value;
        }
      }
    }
    if (const TreeNode* cycles = node.Find("lighting_cycles")) {
      if (auto value = read_.Integer(*cycles, 1)) {
        // sim::DegradationOptions bounds the field's frequency to keep it low.
        if (*value > 64) {
          read_.Report(*cycles, "a whole number in [1, 64]");
        } else {
          spec.lighting_cycles = static_cast<int>(*value);
        }
      }
    }
  }

  FieldReader read_;
  SceneDescription scene_;
  bool floor_valid_ = false;
  std::vector<MeshUse> mesh_uses_;
};

// Imports every distinct mesh once and reports failures at the first entry naming it.
void CheckMeshes(const std::vector<MeshUse>& uses, std::vector<Problem>& problems) {
  std::set<fs::path> seen;
  for (const MeshUse& use : uses) {
    if (!seen.insert(use.ref.path).second) continue;
    const auto report = [&](const std::string& what) {
      problems.push_back(Problem{.file = use.source.file,
                                 .line = use.source.line,
                                 .key = use.key,
                                 .value = use.written,
                                 .expected = what + " (" + use.ref.path.string() + ")"});
    };
    try {
      LoadMeshAsset(use.ref);
    } catch (const InputError& error) {
      for (const Problem& problem : error.problems()) report(problem.expected);
    } catch (const std::exception& error) {
      report(std::string("cannot import the mesh: ") + error.what());
    }
  }
}

// Each class's vertical extent from its mesh (imported again: CheckMeshes keeps no assets).
void SetClassExtents(SceneDescription& scene) {
  MeshCache meshes;
  for (LandmarkClass& c : scene.classes) {
    const Eigen::AlignedBox3f& bounds = meshes.Get(c.mesh)->bounds;
    c.extent = VerticalExtent{.bottom_m = bounds.min().z(), .top_m = bounds.max().z()};
  }
}

}  // namespace

std::string SourceLocation::ToString() const {
  return line > 0 ? file + ":" + std::to_string(line) : file;
}

SceneDescription LoadScene(const fs::path& path, const LoadSceneOptions& options) {
  std::vector<Problem> problems;
  std::optional<TreeNode> tree = internal::LoadSceneTree(path, problems);
  if (tree) internal::ApplyOverrides(*tree, options.overrides, problems);
  SceneDescription scene;
  if (tree) {
    SceneParser parser(problems);
    scene = parser.Parse(*tree);
    if (options.check_meshes) CheckMeshes(parser.mesh_uses(), problems);
    if (options.check_meshes && problems.empty()) SetClassExtents(scene);
  }
  if (!problems.empty()) {
    // File order reads best; a file included twice must not repeat its problems.
    std::stable_sort(problems.begin(), problems.end(), [](const Problem& a, const Problem& b) {
      return std::tie(a.file, a.line) < std::tie(b.file, b.line);
    });
    std::vector<Problem> unique;
    for (Problem& problem : problems) {
      const bool repeated = std::any_of(unique.begin(), unique.end(), [&](const Problem& p) {
        return p.ToString() == problem.ToString();
      });
      if (!repeated) unique.push_back(std::move(problem));
    }
    throw InputError(std::move(unique));
  }
  std::error_code error;
  const fs::path absolute = fs::absolute(path, error);
  scene.source_file = error ? path : absolute.lexically_normal();
  return scene;
}

ObjectMap SceneDescription::MakeObjectMap() const {
  ObjectMap map;
  const bool extents = std::all_of(classes.begin(), classes.end(),
                                   [](const LandmarkClass& c) { return c.extent.has_value(); });
  for (const LandmarkClass& landmark_class : classes) {
    map.class_names.push_back(landmark_class.name);
    if (extents) map.class_extents.push_back(*landmark_class.extent);
  }
  for (const ObjectInstance& object : objects) {
    map.landmarks.push_back(Landmark{.instance_id = object.instance_id,
                                     .class_id = object.class_id,
                                     .xyz_world = object.placement.xyz,
                                     .yaw = object.placement.yaw});
  }
  return map;
}

Pose2 SceneDescription::StartPose() const {
  if (!trajectory || trajectory->waypoints.size() < 2) return robot.start;
  const Eigen::Vector2d& first = trajectory->waypoints[0];
  const Eigen::Vector2d heading = trajectory->waypoints[1] - first;
  return Pose2{first.x(), first.y(), WrapAngle(std::atan2(heading.y(), heading.x()))};
}

std::vector<Pose2> SceneDescription::TrajectoryFramePoses() const {
  std::vector<Pose2> poses;
  if (!trajectory || trajectory->waypoints.size() < 2 || !(trajectory->frame_spacing > 0.0)) {
    return poses;
  }
  const std::vector<Eigen::Vector2d>& points = trajectory->waypoints;
  // Arc length at the start of each segment.
  std::vector<double> starts = {0.0};
  for (std::size_t i = 1; i < points.size(); ++i) {
    starts.push_back(starts.back() + (points[i] - points[i - 1]).norm());
  }
  const double length = starts.back();
  // Frames whose arc length is within this of the end still count as on the path, so a path
  // that is a whole number of spacings long ends with a frame at its last waypoint.
  const double tolerance = 1e-9 * std::max(1.0, length);
  std::size_t segment = 0;
  for (std::size_t frame = 0;; ++frame) {
    // Multiplying rather than summing keeps the spacing exact over long paths.
    const double s = static_cast<double>(frame) * trajectory->frame_spacing;
    if (s > length + tolerance) break;
    // At a waypoint the robot already heads along the next segment.
    while (segment + 2 < starts.size() && s >= starts[segment + 1]) ++segment;
    const Eigen::Vector2d& a = points[segment];
    const Eigen::Vector2d& b = points[segment + 1];
    const double segment_length = starts[segment + 1] - starts[segment];
    // LoadScene rejects repeated waypoints, but a hand-made scene may have them.
    const double t =
        segment_length > 0.0 ? std::clamp((s - starts[segment]) / segment_length, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d xy = a + t * (b - a);
    const Eigen::Vector2d direction = b - a;
    poses.push_back(Pose2{xy.x(), xy.y(), WrapAngle(std::atan2(direction.y(), direction.x()))});
  }
  return poses;
}

}  // namespace semloc::scenes
