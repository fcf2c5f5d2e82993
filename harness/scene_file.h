#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/detector_settings.h"
#include "scenes/scene.h"

namespace semloc::harness {

// A scene file as a job names it: the resolved scene and the detector settings that go with it
// (semloc's defaults with the scene's `detector_settings:` file read over them).
struct SceneFile {
  scenes::SceneDescription scene;
  DetectorSettings detector_settings;
};

// Loads `path` with per-run overrides ("dotted.key=VALUE", scenes::LoadSceneOptions) and its
// detector settings. Throws InputError listing every problem of the scene (file:line) or of its
// settings file.
SceneFile LoadSceneFile(const std::filesystem::path& path,
                        const std::vector<std::string>& overrides = {});

}  // namespace semloc::harness
