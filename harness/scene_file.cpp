#include "harness/scene_file.h"

namespace semloc::harness {

SceneFile LoadSceneFile(const std::filesystem::path& path,
                        const std::vector<std::string>& overrides) {
  SceneFile file{.scene = scenes::LoadScene(path, {.overrides = overrides})};
  file.detector_settings = DetectorSettingsOf(file.scene);
  return file;
}

}  // namespace semloc::harness
