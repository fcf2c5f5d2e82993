#include "harness/validate_job.h"

#include <algorithm>
#include <sstream>

#include "harness/scene_file.h"
#include "scenes/mesh.h"

namespace semloc::harness {

SceneSummary ValidateSceneFile(const std::filesystem::path& path) {
  const scenes::SceneDescription scene = LoadSceneFile(path).scene;
  SceneSummary summary;
  summary.name = scene.name;
  summary.floor_width_m = scene.floor_max.x() - scene.floor_min.x();
  summary.floor_depth_m = scene.floor_max.y() - scene.floor_min.y();
  summary.ceiling_height_m = scene.ceiling_height_m;
  summary.landmarks = static_cast<int>(scene.objects.size());
  summary.structure_elements = static_cast<int>(scene.structure.size());
  summary.distractors = static_cast<int>(scene.distractors.size());
  summary.trajectory_frames = static_cast<int>(scene.TrajectoryFramePoses().size());

  scenes::MeshCache meshes;
  auto count = [&](const scenes::MeshRef& ref, std::size_t instances) {
    const auto asset = meshes.Get(ref);
    summary.triangles += asset->NumTriangles() * instances;
    for (const std::string& w : asset->warnings) {
      summary.warnings.push_back(ref.path.string() + ": " + w);
    }
  };
  for (const auto& s : scene.structure) {
    if (s.mesh) count(*s.mesh, 1);
  }
  for (const auto& c : scene.classes) {
    const int n =
        static_cast<int>(std::count_if(scene.objects.begin(), scene.objects.end(),
                                       [&](const auto& o) { return o.class_id == c.class_id; }));
    summary.classes.emplace_back(c.name, n);
    count(c.mesh, n);
  }
  for (const auto& d : scene.distractors) count(d.mesh, 1);
  std::sort(summary.warnings.begin(), summary.warnings.end());
  summary.warnings.erase(std::unique(summary.warnings.begin(), summary.warnings.end()),
                         summary.warnings.end());
  return summary;
}

std::string SceneSummaryText(const SceneSummary& s, const std::string& shown_path) {
  std::ostringstream out;
  for (const std::string& w : s.warnings) out << "warning: " << w << "\n";
  out << shown_path << ": valid semloc-scene/1 scene '" << s.name << "'\n"
      << "  floor " << s.floor_width_m << " m x " << s.floor_depth_m << " m, ceiling "
      << s.ceiling_height_m << " m\n"
      << "  " << s.classes.size() << " classes, " << s.landmarks << " landmarks, "
      << s.structure_elements << " structure elements, " << s.distractors << " distractors, "
      << s.triangles << " triangles\n";
  for (const auto& [name, n] : s.classes) out << "    " << name << ": " << n << "\n";
  out << "  trajectory: " << s.trajectory_frames << " frames\n";
  return out.str();
}

}  // namespace semloc::harness
