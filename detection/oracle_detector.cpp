#include "detection/oracle_detector.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/bearings.h"
#include "core/error.h"

namespace semloc::detection {

std::string OracleDetectorOptions::Validate() const {
  std::ostringstream out;
  const std::string p = "OracleDetectorOptions.";
  auto in_unit = [&](const char* name, double value) {
    if (!(value >= 0.0 && value <= 1.0))
      out << p << name << " = " << value << ": must be in [0, 1]\n";
  };
  auto non_negative = [&](const char* name, double value) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
      out << p << name << " = " << value << ": must be >= 0\n";
    }
  };
  non_negative("bearing_sigma", bearing_sigma);
  in_unit("miss_base", miss_base);
  non_negative("miss_per_m", miss_per_m);
  non_negative("miss_occlusion", miss_occlusion);
  in_unit("min_visible_fraction", min_visible_fraction);
  if (!(max_range_m > 0.0))
    out << p << "max_range_m = " << max_range_m << ": must be > 0 (metres)\n";
  non_negative("hallucinations_per_frame", hallucinations_per_frame);
  in_unit("confusion_probability", confusion_probability);
  if (num_bins < 1) out << p << "num_bins = " << num_bins << ": must be >= 1\n";
  if (!(heatmap_sigma > 0.0)) {
    out << p << "heatmap_sigma = " << heatmap_sigma << ": must be > 0 (radians)\n";
  }
  return out.str();
}

OracleDetector::OracleDetector(const OracleDetectorOptions& options,
                               std::vector<std::string> class_names, std::mt19937_64 rng)
    : options_(options), class_names_(std::move(class_names)), rng_(std::move(rng)) {
  std::string violations = options.Validate();
  if (class_names_.empty())
    violations += "OracleDetector: no classes: expected the map's classes\n";
  ThrowIfInvalid(violations);
}

LabelledBearings OracleDetector::DetectBearings(const FrameAnnotations& frame,
                                                std::mt19937_64& rng) const {
  const int num_classes = static_cast<int>(class_names_.size());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  LabelledBearings detections;
  for (const LandmarkAnnotation& landmark : frame.landmarks) {
    const auto it = std::find(class_names_.begin(), class_names_.end(), landmark.class_name);
    if (it == class_names_.end()) {
      throw InputError(Problem{.key = "annotations.landmarks[instance " +
                                      std::to_string(landmark.instance_id) + "].class",
                               .value = landmark.class_name,
                               .expected = "a class of the map"});
    }
    // Draws in a fixed order per landmark (miss, noise, confusion) so a run is reproducible.
    const double miss = std::clamp(options_.miss_base + options_.miss_per_m * landmark.range_m +
                                       options_.miss_occlusion * (1.0 - landmark.visible_fraction),
                                   0.0, 1.0);
    const double u_miss = unit(rng), n = noise(rng), u_confuse = unit(rng), u_class = unit(rng);
    if (landmark.visible_fraction < options_.min_visible_fraction ||
        landmark.range_m > options_.max_range_m || u_miss < miss) {
      continue;
    }
    int class_id = static_cast<int>(it - class_names_.begin()) + 1;
    if (num_classes > 1 && u_confuse < options_.confusion_probability) {
      // Another class, uniformly.
      const int other = std::min(num_classes - 2, static_cast<int>(u_class * (num_classes - 1)));
      class_id = other + 1 >= class_id ? other + 2 : other + 1;
    }
    detections.push_back({class_id, WrapAngle(landmark.bearing + options_.bearing_sigma * n), 1.0});
  }
  if (options_.hallucinations_per_frame > 0.0) {
    std::poisson_distribution<int> count(options_.hallucinations_per_frame);
    const int k = count(rng);
    std::uniform_int_distribution<int> pick_class(1, num_classes);
    std::uniform_real_distribution<double> bearing(-kPi, kPi);
    std::uniform_real_distribution<double> confidence(0.3, 1.0);
    for (int i = 0; i < k; ++i) {
      const int class_id = pick_class(rng);
      const double b = bearing(rng);
      detections.push_back({class_id, b, confidence(rng)});
    }
  }
  return detections;
}

std::vector<BearingHeatmap> OracleDetector::DetectHeatmaps(const FrameAnnotations& frame,
                                                           std::mt19937_64& rng) const {
  return HeatmapsFromBearings(DetectBearings(frame, rng), static_cast<int>(class_names_.size()),
                              options_.num_bins, options_.heatmap_sigma);
}

Observation OracleDetector::Detect(const Frame& frame) {
  Observation observation;
  observation.bearings = DetectBearings(frame.annotations, rng_);
  observation.heatmaps =
      HeatmapsFromBearings(observation.bearings, static_cast<int>(class_names_.size()),
                           options_.num_bins, options_.heatmap_sigma);
  return observation;
}

}  // namespace semloc::detection
