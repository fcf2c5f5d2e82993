#include "detection/bearing_detectors.h"

#include <sstream>

#include "core/bearings.h"
#include "core/error.h"

namespace semloc::detection {
namespace {

std::vector<std::string> ClassNames(const std::vector<SoftTemplate>& templates) {
  std::vector<std::string> names;
  for (const SoftTemplate& t : templates) names.push_back(t.class_name);
  return names;
}

std::vector<BearingHeatmap> BearingHeatmaps(const SoftDetection& detection) {
  std::vector<BearingHeatmap> heatmaps;
  for (const ClassHeatmaps& c : detection.classes) heatmaps.push_back(c.bearing);
  return heatmaps;
}

}  // namespace

std::string SoftBearingDetectorOptions::Validate() const {
  std::ostringstream out;
  out << soft.Validate() << conditioning.Validate();
  if (!(peak_threshold >= 0.0 && peak_threshold <= 1.0)) {
    out << "SoftBearingDetectorOptions.peak_threshold = " << peak_threshold
        << ": must be in [0, 1]\n";
  }
  if (!(peak_separation >= 0.0)) {
    out << "SoftBearingDetectorOptions.peak_separation = " << peak_separation
        << ": must be >= 0 (radians)\n";
  }
  return out.str();
}

SoftBearingDetector::SoftBearingDetector(const SoftBearingDetectorOptions& options,
                                         std::vector<SoftTemplate> templates,
                                         const PanoramaCamera& camera)
    : options_((ThrowIfInvalid(options.Validate()), options)),
      soft_(options.soft, templates, camera),
      class_names_(ClassNames(templates)) {}

Observation SoftBearingDetector::Detect(const Frame& frame) {
  Observation observation;
  observation.heatmaps = BearingHeatmaps(soft_.Detect(frame.panorama.rgb, workspace_));
  ConditionHeatmaps(observation.heatmaps, class_names_, options_.conditioning,
                    options_.stretch_thresholds, options_.default_stretch_threshold);
  for (const BearingHeatmap& heatmap : observation.heatmaps) {
    const LabelledBearings peaks =
        PeaksOfHeatmap(heatmap, options_.peak_threshold, options_.peak_separation);
    observation.bearings.insert(observation.bearings.end(), peaks.begin(), peaks.end());
  }
  return observation;
}

HardBearingDetector::HardBearingDetector(const SoftDetectorOptions& soft,
                                         const HardDetectorOptions& hard,
                                         std::vector<SoftTemplate> templates,
                                         const PanoramaCamera& camera)
    : hard_((ThrowIfInvalid(hard.Validate()), hard)),
      soft_(soft, templates, camera),
      class_names_(ClassNames(templates)) {}

Observation HardBearingDetector::Detect(const Frame& frame) {
  const HardResult hard = DetectHard(BearingHeatmaps(soft_.Detect(frame.panorama.rgb, workspace_)),
                                     class_names_, hard_);
  Observation observation;
  observation.heatmaps = hard.heatmaps;
  for (const HardDetection& d : hard.detections) {
    observation.bearings.push_back({d.class_id, d.bearing, 1.0});
  }
  return observation;
}

}  // namespace semloc::detection
