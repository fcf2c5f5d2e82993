#pragma once

#include <filesystem>
#include <vector>

#include "core/bearing_heatmap.h"
#include "core/panorama.h"
#include "detection/evaluation.h"
#include "detection/soft_detector.h"

namespace semloc::harness::internal {

// Seed 000 Fig. 3-4 style picture of one frame: per class, the panorama with its 2D heatmap
// overlaid (half size), and below it the 1D heatmap with the true bearings marked (green:
// counted landmarks, grey: visible but too far or too occluded to count); `hard`, if given, in
// red. Throws std::runtime_error if the file cannot be written.
void WriteDetectEvalPicture(const std::filesystem::path& path, const Panorama& panorama,
                            const detection::SoftDetection& detection,
                            const std::vector<std::vector<detection::LandmarkTruth>>& truths,
                            const std::vector<BearingHeatmap>& soft,
                            const std::vector<detection::ElevationBand>& bands,
                            const std::vector<BearingHeatmap>* hard);

}  // namespace semloc::harness::internal
