#include "detection/hard_detector.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/angles.h"
#include "core/error.h"

namespace semloc::detection {

std::string HardDetectorOptions::Validate() const {
  std::ostringstream out;
  if (!(default_threshold >= 0.0 && default_threshold <= 1.0)) {
    out << "HardDetectorOptions.default_threshold = " << default_threshold
        << ": must be in [0, 1]\n";
  }
  for (const auto& [name, value] : thresholds) {
    if (!(value >= 0.0 && value <= 1.0)) {
      out << "HardDetectorOptions.thresholds[" << name << "] = " << value
          << ": must be in [0, 1]\n";
    }
  }
  if (!(nms_radius >= 0.0 && nms_radius <= kPi)) {
    out << "HardDetectorOptions.nms_radius = " << nms_radius << ": must be in [0, pi] radians\n";
  }
  if (!(detection_half_width >= 0.0 && detection_half_width <= kPi)) {
    out << "HardDetectorOptions.detection_half_width = " << detection_half_width
        << ": must be in [0, pi] radians\n";
  }
  return out.str();
}

HardResult DetectHard(const std::vector<BearingHeatmap>& soft,
                      const std::vector<std::string>& class_names,
                      const HardDetectorOptions& options) {
  ThrowIfInvalid(options.Validate());
  if (soft.size() != class_names.size()) {
    throw InputError("DetectHard: " + std::to_string(soft.size()) + " heatmaps but " +
                     std::to_string(class_names.size()) + " class names: expected one each");
  }
  HardResult result;
  for (size_t k = 0; k < soft.size(); ++k) {
    const BearingHeatmap& map = soft[k];
    ThrowIfInvalid(map.Validate(), "heatmap of " + class_names[k]);
    const auto it = options.thresholds.find(class_names[k]);
    const double threshold =
        it != options.thresholds.end() ? it->second : options.default_threshold;
    const int n = map.num_bins();
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return map.values[a] > map.values[b]; });
    std::vector<double> kept;
    BearingHeatmap binary(map.class_id, n);
    for (int bin : order) {
      if (map.values[bin] < threshold || map.values[bin] <= 0.0) break;
      const double bearing = map.BearingOfBin(bin);
      const bool suppressed = std::any_of(kept.begin(), kept.end(), [&](double b) {
        return std::abs(AngleDifference(bearing, b)) <= options.nms_radius;
      });
      if (suppressed) continue;
      kept.push_back(bearing);
      result.detections.push_back({map.class_id, class_names[k], bearing, map.values[bin]});
      for (int i = 0; i < n; ++i) {
        if (std::abs(AngleDifference(binary.BearingOfBin(i), bearing)) <=
            options.detection_half_width + 1e-12) {
          binary.values[i] = 1.0;
        }
      }
    }
    result.heatmaps.push_back(std::move(binary));
  }
  return result;
}

}  // namespace semloc::detection
