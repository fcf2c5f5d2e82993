#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/camera_image.h"
#include "core/degradation_model.h"
#include "core/laser_model.h"
#include "core/object_map.h"
#include "core/panorama_camera.h"
#include "core/pose2.h"
#include "core/robot_model.h"

namespace semloc::scenes {

// Which axis of a mesh file points up. Meshes are turned so that their up axis becomes the
// world's z (scene key `up: z | y`, scenes/README.md).
enum class UpAxis { kZ, kY };

// Where a scene entry came from, for error messages ("file:line").
struct SourceLocation {
  std::string file;
  int line = 0;                  // 1-based; 0 if unknown.
  std::string ToString() const;  // "file:line".
};

// A mesh file with its import conventions. `path` is absolute (resolved against the folder of
// the scene file that named it).
struct MeshRef {
  std::filesystem::path path;
  double scale = 1.0;  // uniform factor applied in the mesh's own frame; > 0.
  UpAxis up = UpAxis::kZ;
};

// Per-instance appearance variation (scene extension, documented in scenes/README.md).
struct Variation {
  double color_jitter = 0.0;  // max relative change of each diffuse RGB channel, [0, 1].
  int texture_variant = 0;    // index into the mesh's texture variants; 0 = the mesh's own.
  // Seeds the jitter; same seed -> same colours. An entry that gives no seed gets one derived
  // from the scene's variation.seed and its list and index, so look-alikes still differ.
  std::uint64_t seed = 0;
};

// Where a mesh origin goes in the world frame W: translated to xyz, turned by
// R = Rz(yaw) Ry(pitch) Rx(roll), scaled uniformly (the entry's scale multiplies its mesh's).
// Roll and pitch are 0 except for things that lie tilted (clutter settled by sim/settling.h).
struct Placement {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  // metres.
  double yaw = 0.0;                               // radians.
  double scale = 1.0;                             // > 0.
  double roll = 0.0;                              // radians, about the mesh's x.
  double pitch = 0.0;                             // radians, about the mesh's y.
};

// Static geometry: a mesh or an axis-aligned (before yaw) box centred at xyz. A mesh entry's
// `scale` is placement.scale (mesh->scale stays 1, so equal meshes share one MeshCache entry);
// a box has placement.scale 1.
struct StructureElement {
  std::optional<MeshRef> mesh;
  std::optional<Eigen::Vector3d> box_size;  // metres, all > 0; exactly one of mesh, box_size.
  std::string material;  // box material from BoxMaterialNames(); "concrete" if not given.
  Placement placement;
  Variation variation;
  SourceLocation source;
};

// A landmark class; the class's `scale` is mesh.scale (objects multiply it by their own
// placement.scale).
struct LandmarkClass {
  std::string name;  // [a-z][a-z0-9_]*.
  int class_id = 0;  // 1-based, in order of first appearance (included files first).
  MeshRef mesh;
  // The mesh's lowest and highest z (after the class's scale and up axis); set by LoadScene when
  // it checks meshes, unset otherwise.
  std::optional<VerticalExtent> extent;
  SourceLocation source;
};

struct ObjectInstance {
  std::string class_name;
  int class_id = 0;
  int instance_id = 0;  // 1-based, in order of `objects` after include merging.
  Placement placement;
  Variation variation;
  SourceLocation source;
};

// A rendered, collidable mesh that is not in the object map. Its `scale` is placement.scale
// (mesh.scale stays 1).
struct Distractor {
  MeshRef mesh;
  Placement placement;
  Variation variation;
  SourceLocation source;
};

// The path the robot drives (`trajectory:`, sim::DriveTrajectory).
struct TrajectorySpec {
  std::vector<Eigen::Vector2d> waypoints;  // world frame, metres; >= 2 when present.
  double speed_mps = 1.0;                  // > 0.
  double frame_spacing_m = 2.0;            // path length between frames; > 0.
};

// Sensor settings of a scene (`sensors:`).
struct SensorsSpec {
  PanoramaCamera panorama;
  // Laser scanners the robot carries; absent if the scene does not configure one.
  std::optional<PlanarLaserModel> laser_2d;
  std::optional<SpinningLaserModel> laser_3d;
  std::optional<TiltingLaserModel> tilting_laser;  // seed 002's pan/tilt line scanner.
  // A perspective camera (seed 002's), rendered next to the panorama; absent if not configured.
  std::optional<CameraSensor> camera;
};

// Lighting (scene extension): one directional sun plus ambient.
struct LightingSpec {
  Eigen::Vector3d sun_direction = Eigen::Vector3d(0.3, 0.2, -1.0);  // towards the ground.
  double sun_intensity = 0.7;
  double ambient = 0.45;
};

// Clutter to drop and settle with rigid-body physics (`clutter:`, sim/settling.h): `count`
// copies of a landmark class (they become objects) or of a mesh (they become distractors).
struct ClutterItem {
  std::string class_name;       // a class of the scene, or "" when `mesh` is given.
  int class_id = 0;             // its id, 0 for a mesh.
  std::optional<MeshRef> mesh;  // exactly one of class_name, mesh.
  double scale = 1.0;           // > 0; multiplies the class's or mesh's scale.
  int count = 1;                // >= 1.
  // Drop region: each copy's bounding-box centre starts uniformly within min..max (world xy,
  // metres, on the floor) at height drop_z_m (> 0).
  Eigen::Vector2d region_min = Eigen::Vector2d::Zero();
  Eigen::Vector2d region_max = Eigen::Vector2d::Zero();
  double drop_z_m = 0.5;
  bool upright = false;  // true: random yaw only; false: uniformly random 3D orientation.
  Variation variation;   // copies get seeds derived from this one.
  SourceLocation source;
};

// A fully resolved scene: includes merged, paths absolute, ids assigned. Produced only by
// LoadScene, which guarantees every invariant stated on the members.
struct SceneDescription {
  std::string name;
  std::filesystem::path source_file;                    // the top-level scene file.
  Eigen::Vector2d floor_min = Eigen::Vector2d::Zero();  // metres; floor_min < floor_max.
  Eigen::Vector2d floor_max = Eigen::Vector2d::Zero();
  double ceiling_height_m = 0.0;  // > 0.
  std::vector<StructureElement> structure;
  std::vector<LandmarkClass> classes;   // class_id == index + 1.
  std::vector<ObjectInstance> objects;  // instance_id == index + 1.
  std::vector<Distractor> distractors;
  RobotModel robot;  // robot.camera_height_m < ceiling_height_m.
  // `robot.start`: used when there is no trajectory and by `semloc render`; the middle of the
  // floor facing +x when the scene does not give one.
  Pose2 robot_start;
  std::optional<TrajectorySpec> trajectory;
  std::vector<ClutterItem> clutter;  // not yet settled; sim::SettleClutter empties it.
  SensorsSpec sensors;
  LightingSpec lighting;
  DegradationModel degradations;  // all off when the scene has no `degradations:`.
  // Scene-wide `variation:`: the defaults every entry's variation starts from (already applied
  // to the entries; kept so SceneToYaml writes the scene back as it was given).
  Variation variation;
  // `detector_settings:`, absolute: a file of tuned detector settings that the harness reads
  // (scenes/ does not open it); LoadScene checks it exists when it checks meshes.
  std::optional<std::filesystem::path> detector_settings;

  // The object map (classes and landmarks) that localization uses; with the classes' extents
  // when every class has one.
  ObjectMap MakeObjectMap() const;
  // The pose the robot starts at: the first waypoint heading to the second, else robot_start.
  Pose2 StartPose() const;
  // Poses along the trajectory every frame_spacing_m from the first waypoint (heading
  // along the current segment), including the first; empty without a trajectory.
  std::vector<Pose2> TrajectoryFramePoses() const;
};

// Options for LoadScene.
struct LoadSceneOptions {
  // Open every referenced mesh with assimp and report files it cannot import; report a
  // detector_settings file that does not exist; set the classes' extents.
  bool check_meshes = true;
  // Per-run overrides, each "dotted.key=VALUE" with VALUE in YAML (`sensors.laser_2d.noise.
  // range_sigma=0.02`, `degradations={}`), merged over the scene as an including file would
  // be, after its includes. Errors name "--set". Relative paths resolve against the working
  // folder.
  std::vector<std::string> overrides;
};

// Parses, validates and resolves a `semloc-scene/1` file (docs/formats.md, scenes/README.md).
// Throws semloc::InputError listing every problem of the file (and its includes), each with
// file:line, key, value and what was expected.
SceneDescription LoadScene(const std::filesystem::path& path, const LoadSceneOptions& options = {});

// The resolved scene as `semloc-scene/1` YAML with includes expanded and absolute paths
// (used by datasets as scene.yaml). LoadScene of the text gives back an equal scene.
std::string SceneToYaml(const SceneDescription& scene);

}  // namespace semloc::scenes
