#include "recognition/feature_detector.h"

#include "core/bearings.h"
#include "core/error.h"
#include "core/validation.h"

namespace semloc::recognition {

std::string FeatureDetectorOptions::Validate() const {
  std::string v;
  const std::string p = "FeatureDetectorOptions";
  RequireFinite(v, num_bins >= 1, p, "num_bins", num_bins, ">= 1");
  RequireFinite(v, heatmap_sigma > 0.0, p, "heatmap_sigma", heatmap_sigma, "> 0 (radians)");
  return v;
}

FeatureDetector::FeatureDetector(Recognizer recognizer, const FeatureDetectorOptions& options)
    : recognizer_(std::move(recognizer)), options_(options) {
  ThrowIfInvalid(options_.Validate());
}

detection::Observation FeatureDetector::Detect(const Frame& frame) {
  if (frame.panorama.rgb.empty()) {
    throw InputError("features detector: frame " + std::to_string(frame.index) +
                     " has no RGB panorama");
  }
  const std::vector<Recognition> found =
      recognizer_.Recognize(frame.panorama.rgb, frame.panorama.camera);
  detection::Observation observation;
  for (const Recognition& r : found) {
    observation.bearings.push_back({r.class_id, r.bearing, r.confidence, r.range_m});
    observation.boxes.push_back({r.class_id, r.box, r.confidence, r.bearing});
  }
  observation.heatmaps = HeatmapsFromBearings(
      observation.bearings, static_cast<int>(recognizer_.database().class_names.size()),
      options_.num_bins, options_.heatmap_sigma);
  return observation;
}

}  // namespace semloc::recognition
