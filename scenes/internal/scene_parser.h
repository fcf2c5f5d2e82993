#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "scenes/field_reader.h"
#include "scenes/scene.h"
#include "scenes/yaml_tree.h"

namespace semloc::scenes::internal {

// A file named by a scene entry (a mesh, detector_settings), remembered so that LoadScene can
// report a file that is missing or cannot be imported at the entry that names it.
struct FileUse {
  std::filesystem::path path;  // absolute.
  SourceLocation source;
  std::string key;      // "classes.clock.mesh".
  std::string written;  // the value as written.
};

// A mesh entry's file and import conventions.
struct MeshUse {
  MeshRef ref;
  FileUse file;
};

// Which list an entry belongs to; mixed into the seeds of entries that do not give one.
enum class Section : std::uint64_t { kStructure = 1, kObjects = 2, kDistractors = 3, kClutter = 4 };

// Turns a merged TreeNode into a SceneDescription, reporting every problem to `problems` (each
// value that does not fit keeps its default, so one pass finds all problems). The sections'
// parsers are grouped by file: scene_parser.cpp (top level, shared readers, variation),
// scene_parser_geometry.cpp (floor, classes, structure, objects, distractors, clutter),
// scene_parser_robot.cpp (robot, trajectory), scene_parser_sensors.cpp (sensors) and
// scene_parser_appearance.cpp (lighting, degradations).
class SceneParser {
 public:
  explicit SceneParser(std::vector<Problem>& problems) : read_(problems) {}

  // The scene of `root`, a merged scene tree (LoadSceneTree); problems go to the constructor's
  // list. Paths are absolute, ids assigned; source_file and class extents are left to LoadScene.
  SceneDescription Parse(const TreeNode& root);

  // Every mesh the scene names, in the order parsed.
  const std::vector<MeshUse>& mesh_uses() const { return mesh_uses_; }
  // The detector_settings file, if the scene names one.
  const std::optional<FileUse>& detector_settings_use() const { return detector_settings_use_; }

 private:
  // --- shared readers (scene_parser.cpp) ---
  template <typename F>
  void ForEachItem(const TreeNode& list, const std::string& what, F parse_item) {
    if (!list.IsSequence()) {
      read_.Report(list, what);
      return;
    }
    for (const TreeNode& item : list.items) parse_item(item);
  }
  void ReadNumber(const TreeNode& map, const std::string& key, Bound bound, const std::string& unit,
                  double& out);
  // `key` in degrees into `out_rad` (radians, wrapped to [-pi, pi)).
  void ReadYaw(const TreeNode& map, const std::string& key, double& out_rad);
  void ReadUp(const TreeNode& map, UpAxis& out);
  // The `mesh` of an entry (required), made absolute.
  std::optional<std::filesystem::path> ReadMesh(const TreeNode& map);
  // Remembers `ref` (the entry's `mesh`) for the mesh check.
  void RememberMesh(const TreeNode& map, const MeshRef& ref);
  // xyz (metres; required or default origin), yaw_deg, roll_deg, pitch_deg and, if
  // `with_scale`, scale.
  Placement ReadPlacement(const TreeNode& map, bool xyz_required, bool with_scale);
  void ParseVariationKeys(const TreeNode& node, Variation& out, bool& has_seed);
  void ParseSceneVariation(const TreeNode& node);
  // An entry's variation: the scene-wide one, overridden key by key by the entry's; an entry
  // without a seed gets one derived from the scene seed and its place.
  Variation ReadVariation(const TreeNode& map, Section section, std::size_t index);
  // Reports `node` unless `xy` is on the floor (once the floor is known to be valid).
  void CheckOnFloor(const TreeNode& node, const Eigen::Vector2d& xy);
  // The scene's class named `name` (written at `node`), or nullptr after reporting the known
  // classes.
  const LandmarkClass* FindClass(const TreeNode& node, const std::string& name);
  void ParseDetectorSettings(const TreeNode& node);

  // --- geometry (scene_parser_geometry.cpp) ---
  void ParseFloor(const TreeNode& floor);
  void ParseClasses(const TreeNode& classes);
  void ParseStructure(const TreeNode& item);
  void ParseObject(const TreeNode& item);
  void ParseDistractor(const TreeNode& item);
  void ParseClutter(const TreeNode& item);
  void ParseClutterRegion(const TreeNode& item, ClutterItem& clutter);
  void ParseClutterDropZ(const TreeNode& item, ClutterItem& clutter);

  // --- robot and trajectory (scene_parser_robot.cpp) ---
  void ParseRobot(const TreeNode* robot);
  void ParseOdometry(const TreeNode& odometry);
  void ParseRobotStart(const TreeNode& start);
  void ParseTrajectory(const TreeNode& node);

  // --- sensors (scene_parser_sensors.cpp) ---
  void ParseSensors(const TreeNode& node);
  void ParsePanorama(const TreeNode& node);
  // `key` in degrees into `out_rad` (radians, not wrapped), within `bound`.
  void ReadDegrees(const TreeNode& map, const std::string& key, Bound bound, double& out_rad);
  // An elevation in [-90, 90] degrees.
  void ReadElevation(const TreeNode& map, const std::string& key, double& out_rad);
  // Reports `lower` > `upper` at the node of `lower_key` (or the section).
  void CheckOrder(const TreeNode& node, const std::string& lower_key, double lower,
                  const std::string& upper_key, double upper, bool strict,
                  const std::string& text_of_upper);
  void ParseLaserRange(const TreeNode& node, LaserRangeLimits& range);
  void ParseLaserNoise(const TreeNode& section, const std::string& path, LaserNoise& noise);
  void ParseLaser2d(const TreeNode& node);
  void ParseLaser3d(const TreeNode& node);
  void ParseTiltingLaser(const TreeNode& node);
  void ParseCamera(const TreeNode& node);

  // --- lighting and degradations (scene_parser_appearance.cpp) ---
  void ParseLighting(const TreeNode& node);
  void ParseDegradations(const TreeNode& node);

  FieldReader read_;
  SceneDescription scene_;
  bool floor_valid_ = false;
  std::vector<MeshUse> mesh_uses_;
  std::optional<FileUse> detector_settings_use_;
};

}  // namespace semloc::scenes::internal
