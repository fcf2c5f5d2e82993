#include "scenes/scene.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>
#include <utility>

#include "core/angles.h"
#include "core/error.h"
#include "scenes/internal/scene_parser.h"
#include "scenes/mesh.h"
#include "scenes/yaml_tree.h"

namespace semloc::scenes {
namespace {

namespace fs = std::filesystem;
using internal::FileUse;
using internal::MeshUse;

// A problem with a file named at `use`: "file:line: key = written: what (path)".
Problem FileProblem(const FileUse& use, const std::string& what) {
  return Problem{.file = use.source.file,
                 .line = use.source.line,
                 .key = use.key,
                 .value = use.written,
                 .expected = what + " (" + use.path.string() + ")"};
}

// Imports every distinct mesh once and reports failures at the first entry naming it.
void CheckMeshes(const std::vector<MeshUse>& uses, std::vector<Problem>& problems) {
  std::set<fs::path> seen;
  for (const MeshUse& use : uses) {
    if (!seen.insert(use.ref.path).second) continue;
    const auto report = [&](const std::string& what) {
      problems.push_back(FileProblem(use.file, what));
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

// The detector settings file must exist (the harness reads it; scenes/ does not).
void CheckDetectorSettings(const FileUse& use, std::vector<Problem>& problems) {
  std::error_code error;
  if (!fs::exists(use.path, error)) {
    problems.push_back(FileProblem(use, "detector settings file not found"));
  } else if (!fs::is_regular_file(use.path, error)) {
    problems.push_back(FileProblem(use, "detector settings path is not a regular file"));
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
  std::optional<TreeNode> tree = LoadSceneTree(path, problems);
  if (tree) ApplyOverrides(*tree, options.overrides, problems);
  SceneDescription scene;
  if (tree) {
    internal::SceneParser parser(problems);
    scene = parser.Parse(*tree);
    if (options.check_meshes) CheckMeshes(parser.mesh_uses(), problems);
    if (options.check_meshes && parser.detector_settings_use()) {
      CheckDetectorSettings(*parser.detector_settings_use(), problems);
    }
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
  if (!trajectory || trajectory->waypoints.size() < 2) return robot_start;
  const Eigen::Vector2d& first = trajectory->waypoints[0];
  const Eigen::Vector2d heading = trajectory->waypoints[1] - first;
  return Pose2{first.x(), first.y(), WrapAngle(std::atan2(heading.y(), heading.x()))};
}

std::vector<Pose2> SceneDescription::TrajectoryFramePoses() const {
  std::vector<Pose2> poses;
  if (!trajectory || trajectory->waypoints.size() < 2 || !(trajectory->frame_spacing_m > 0.0)) {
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
    const double s = static_cast<double>(frame) * trajectory->frame_spacing_m;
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
