#pragma once

// Scene files written by tests and the messages the scene parser gives for them.

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "scenes/scene.h"

namespace semloc::test_support {

// Writes `text` to <system temp>/<folder>/<name> (folders created) and returns its path.
inline std::filesystem::path WriteTempFile(const std::string& folder, const std::string& name,
                                           const std::string& text) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / folder / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path;
}

// The message scenes::LoadScene throws for `path`, or "" if it loads.
inline std::string SceneLoadError(const std::filesystem::path& path, bool check_meshes = true) {
  try {
    scenes::LoadScene(path, scenes::LoadSceneOptions{.check_meshes = check_meshes});
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace semloc::test_support
