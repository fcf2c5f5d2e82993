#pragma once

#include <filesystem>

#include "core/object_map.h"
#include "core/panorama.h"
#include "harness/locate_job.h"
#include "scenes/scene.h"

namespace semloc::harness::internal {

// Seed 001 Fig. 14's picture: the panorama with each recognized object's box and centre line
// above the floor plan with the landmarks, the true pose (green), the estimate (red) and dotted
// lines from the estimate to the landmarks it associated. Throws std::runtime_error if the file
// cannot be written.
void WriteLocatePicture(const std::filesystem::path& path, const Panorama& panorama,
                        const LocateSummary& summary, const ObjectMap& map,
                        const scenes::SceneDescription& scene);

}  // namespace semloc::harness::internal
