#include "detection/heatmap_conditioning.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/angles.h"
#include "core/error.h"

namespace semloc::detection {

std::string ToString(ContrastStretch stretch) {
  switch (stretch) {
    case ContrastStretch::kNone:
      return "none";
    case ContrastStretch::kToMaximum:
      return "max";
    case ContrastStretch::kToThreshold:
      return "threshold";
  }
  return "?";
}

ContrastStretch ParseContrastStretch(const std::string& text, const std::string& flag) {
  if (text == "none") return ContrastStretch::kNone;
  if (text == "max") return ContrastStretch::kToMaximum;
  if (text == "threshold") return ContrastStretch::kToThreshold;
  throw InputError(
      Problem{.key = flag, .value = text, .expected = "expected max, threshold or none"});
}

std::string HeatmapConditioningOptions::Validate() const {
  std::ostringstream out;
  if (!(tophat_width >= 0.0 && tophat_width < kPi)) {
    out << "HeatmapConditioningOptions.tophat_width = " << tophat_width
        << ": must be in [0, pi) (radians; 0 = off)\n";
  }
  return out.str();
}

// By hand rather than cv::morphologyEx: the bins are circular (OpenCV's morphology has no
// wrap-around border) and a 360-bin row costs nothing either way.
void WhiteTopHat(BearingHeatmap& heatmap, double width) {
  const int n = heatmap.num_bins();
  const int half = static_cast<int>(std::lround(0.5 * width / (2.0 * kPi / n)));
  if (half < 1 || n < 2 * half + 1) return;
  auto window = [&](const std::vector<double>& in, bool take_min) {
    std::vector<double> out(n);
    for (int b = 0; b < n; ++b) {
      double v = in[b];
      for (int d = -half; d <= half; ++d) {
        const double w = in[((b + d) % n + n) % n];
        v = take_min ? std::min(v, w) : std::max(v, w);
      }
      out[b] = v;
    }
    return out;
  };
  const std::vector<double> opening = window(window(heatmap.values, true), false);
  for (int b = 0; b < n; ++b) heatmap.values[b] = std::max(0.0, heatmap.values[b] - opening[b]);
}

void StretchContrast(BearingHeatmap& heatmap, std::optional<double> threshold) {
  std::vector<double> sorted = heatmap.values;
  if (sorted.empty()) return;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double top =
      threshold ? *threshold : *std::max_element(heatmap.values.begin(), heatmap.values.end());
  const double span = top - median;
  for (double& v : heatmap.values)
    v = span > 1e-9 ? std::clamp((v - median) / span, 0.0, 1.0) : 0.0;
}

void ConditionHeatmaps(std::vector<BearingHeatmap>& heatmaps,
                       const std::vector<std::string>& class_names,
                       const HeatmapConditioningOptions& options,
                       const std::map<std::string, double>& thresholds, double default_threshold) {
  ThrowIfInvalid(options.Validate());
  if (class_names.size() != heatmaps.size()) {
    throw InputError("ConditionHeatmaps: " + std::to_string(class_names.size()) +
                     " class names for " + std::to_string(heatmaps.size()) + " heatmaps");
  }
  if (options.tophat_width > 0.0) {
    for (BearingHeatmap& h : heatmaps) WhiteTopHat(h, options.tophat_width);
  }
  if (options.stretch == ContrastStretch::kNone) return;
  for (size_t c = 0; c < heatmaps.size(); ++c) {
    std::optional<double> threshold;
    if (options.stretch == ContrastStretch::kToThreshold) {
      const auto it = thresholds.find(class_names[c]);
      threshold = it != thresholds.end() ? it->second : default_threshold;
    }
    StretchContrast(heatmaps[c], threshold);
  }
}

}  // namespace semloc::detection
