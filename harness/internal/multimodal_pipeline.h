#pragma once

#include <vector>

#include "harness/multimodal_eval.h"
#include "multimodal/image_detector.h"
#include "multimodal/multimodal_detector.h"
#include "scenes/scene.h"

namespace semloc::harness::internal {

// What an evaluated view contributes, per class: its candidates (and the added missed boxes)
// with 3D features and labels, the labelled objects to find and those neither sought nor
// false alarms (MultimodalEvalOptions::min_object_px).
struct EvaluatedView {
  int scene = 0;
  std::vector<std::vector<multimodal::MultimodalExample>> examples;  // [class]
  std::vector<std::vector<multimodal::PixelBox>> truth;              // [class]
  std::vector<std::vector<multimodal::PixelBox>> ignored;            // [class]
};

// The classes to use: options.classes, or seed 002's six.
std::vector<std::string> ClassNames(const MultimodalEvalOptions& options);

// Generates the detector views (scenes after the evaluated ones) and trains one image-only
// detector per class of `summary.classes`, filling their training figures; sets
// summary.detector_views. Throws InputError for a class without any positive.
std::vector<multimodal::ImageDetector> TrainDetectors(const scenes::SceneDescription& office,
                                                      const MultimodalEvalOptions& options,
                                                      MultimodalEvalSummary& summary);

// Generates the evaluated views and for each runs every detector and builds its candidates
// (seed 002 sec. 4.3's training set, missed boxes added) from the view's scene representation;
// fills summary.views, the per-view times and the class counts.
std::vector<EvaluatedView> EvaluateViews(const scenes::SceneDescription& office,
                                         const MultimodalEvalOptions& options,
                                         const std::vector<multimodal::ImageDetector>& detectors,
                                         MultimodalEvalSummary& summary);

}  // namespace semloc::harness::internal
