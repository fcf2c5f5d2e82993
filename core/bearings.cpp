#include "core/bearings.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/angles.h"
#include "core/error.h"

namespace semloc {

std::vector<BearingHeatmap> HeatmapsFromBearings(const LabelledBearings& bearings, int num_classes,
                                                 int num_bins, double sigma) {
  std::vector<Problem> problems;
  if (num_classes < 1) {
    problems.push_back(
        {"", 0, "HeatmapsFromBearings.num_classes", std::to_string(num_classes), "must be >= 1"});
  }
  if (num_bins < 1) {
    problems.push_back(
        {"", 0, "HeatmapsFromBearings.num_bins", std::to_string(num_bins), "must be >= 1"});
  }
  if (!(sigma > 0.0) || !std::isfinite(sigma)) {
    problems.push_back(
        {"", 0, "HeatmapsFromBearings.sigma", std::to_string(sigma), "must be > 0 (radians)"});
  }
  for (std::size_t i = 0; i < bearings.size(); ++i) {
    if (bearings[i].class_id < 1 || bearings[i].class_id > num_classes ||
        !std::isfinite(bearings[i].bearing)) {
      problems.push_back(
          {"", 0, "bearings[" + std::to_string(i) + "]",
           "class " + std::to_string(bearings[i].class_id) + ", bearing " +
               std::to_string(bearings[i].bearing),
           "a class id in [1, " + std::to_string(num_classes) + "] and a finite bearing"});
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));

  std::vector<BearingHeatmap> heatmaps;
  for (int c = 1; c <= num_classes; ++c) heatmaps.emplace_back(c, num_bins);
  const double bin_width = kTwoPi / num_bins;
  // Beyond 5 sigma a bump is below 4e-6 of its height.
  const int half = std::min(num_bins / 2, static_cast<int>(std::ceil(5.0 * sigma / bin_width)));
  for (const LabelledBearing& b : bearings) {
    const double confidence = std::clamp(b.confidence, 0.0, 1.0);
    std::vector<double>& values = heatmaps[b.class_id - 1].values;
    const int centre = heatmaps[b.class_id - 1].BinOfBearing(b.bearing);
    for (int k = -half; k <= half; ++k) {
      const int bin = ((centre + k) % num_bins + num_bins) % num_bins;
      const double d = AngleDifference(heatmaps[b.class_id - 1].BearingOfBin(bin), b.bearing);
      values[bin] = std::max(values[bin], confidence * std::exp(-0.5 * d * d / (sigma * sigma)));
    }
  }
  return heatmaps;
}

LabelledBearings PeaksOfHeatmap(const BearingHeatmap& heatmap, double threshold,
                                double min_separation) {
  const int n = heatmap.num_bins();
  const std::vector<double>& v = heatmap.values;
  std::vector<int> candidates;
  for (int i = 0; i < n; ++i) {
    const double left = v[(i + n - 1) % n], right = v[(i + 1) % n];
    // >= on one side so a flat two-bin top yields one peak.
    if (v[i] >= threshold && v[i] > left && v[i] >= right) candidates.push_back(i);
  }
  std::sort(candidates.begin(), candidates.end(), [&](int a, int b) { return v[a] > v[b]; });
  LabelledBearings peaks;
  for (int i : candidates) {
    const double left = v[(i + n - 1) % n], right = v[(i + 1) % n];
    const double curvature = left - 2.0 * v[i] + right;
    const double offset = curvature < 0.0 ? 0.5 * (left - right) / curvature : 0.0;
    const double bearing = WrapAngle(heatmap.BearingOfBin(i) + offset * kTwoPi / n);
    const bool far = std::all_of(peaks.begin(), peaks.end(), [&](const LabelledBearing& p) {
      return std::abs(AngleDifference(p.bearing, bearing)) >= min_separation;
    });
    if (far) peaks.push_back({heatmap.class_id, bearing, v[i]});
  }
  std::sort(peaks.begin(), peaks.end(), [](const LabelledBearing& a, const LabelledBearing& b) {
    return a.bearing < b.bearing;
  });
  return peaks;
}

}  // namespace semloc
