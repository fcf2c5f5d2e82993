#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace semloc::harness {

// What `semloc validate` reports of a scene file that loads.
struct SceneSummary {
  std::string name;
  double floor_width_m = 0.0;
  double floor_depth_m = 0.0;
  double ceiling_height_m = 0.0;
  std::vector<std::pair<std::string, int>> classes;  // name and number of landmarks.
  int landmarks = 0;
  int structure_elements = 0;
  int distractors = 0;
  std::size_t triangles = 0;  // every mesh instance's (landmarks counted per instance).
  int trajectory_frames = 0;
  // What mesh imports had to make up (missing textures, undefined materials), sorted, once each.
  std::vector<std::string> warnings;
};

// Loads `path` (its includes, every mesh and the detector settings file) and summarises it.
// Throws InputError listing every problem of the file.
SceneSummary ValidateSceneFile(const std::filesystem::path& path);

// The summary as `semloc validate` prints it, warnings first.
std::string SceneSummaryText(const SceneSummary& summary, const std::string& shown_path);

}  // namespace semloc::harness
