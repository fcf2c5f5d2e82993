#include "detection/evaluation.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/angles.h"
#include "core/error.h"

namespace semloc::detection {

std::string HeatmapEvalOptions::Validate() const {
  std::ostringstream out;
  if (!(tolerance > 0.0 && tolerance < kPi)) {
    out << "HeatmapEvalOptions.tolerance = " << tolerance << ": must be in (0, pi) radians\n";
  }
  if (!(peak_window >= 0.0 && peak_window < kPi)) {
    out << "HeatmapEvalOptions.peak_window = " << peak_window << ": must be in [0, pi) radians\n";
  }
  if (!(peak_min_relative >= 0.0 && peak_min_relative <= 1.0)) {
    out << "HeatmapEvalOptions.peak_min_relative = " << peak_min_relative
        << ": must be in [0, 1]\n";
  }
  if (!(peak_min_value >= 0.0)) {
    out << "HeatmapEvalOptions.peak_min_value = " << peak_min_value << ": must be >= 0\n";
  }
  return out.str();
}

std::vector<int> FindPeaks(const BearingHeatmap& heatmap, const HeatmapEvalOptions& options) {
  const int n = heatmap.num_bins();
  const auto [low, high] = std::minmax_element(heatmap.values.begin(), heatmap.values.end());
  const double floor =
      std::max(options.peak_min_value, *low + options.peak_min_relative * (*high - *low));
  const int half = static_cast<int>(std::floor(options.peak_window / (kTwoPi / n) + 1e-9));
  std::vector<int> peaks;
  for (int i = 0; i < n; ++i) {
    const double v = heatmap.values[i];
    if (v < floor) continue;
    bool peak = true;
    for (int d = -std::min(half, n / 2); d <= std::min(half, n / 2) && peak; ++d) {
      if (d == 0) continue;
      const double w = heatmap.values[((i + d) % n + n) % n];
      // Plateaus: only the first bin (counter-clockwise) of equal values is the peak.
      if (w > v || (w == v && d < 0)) peak = false;
    }
    if (peak) peaks.push_back(i);
  }
  return peaks;
}

double AreaUnderRoc(const std::vector<double>& scores, const std::vector<bool>& labels) {
  std::vector<size_t> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return scores[a] < scores[b]; });
  double positives = 0, negatives = 0, rank_sum = 0;
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j < order.size() && scores[order[j]] == scores[order[i]]) ++j;
    const double mean_rank = 0.5 * (i + 1 + j);  // ranks i+1 .. j share their mean.
    for (size_t k = i; k < j; ++k) {
      if (labels[order[k]]) {
        positives += 1;
        rank_sum += mean_rank;
      } else {
        negatives += 1;
      }
    }
    i = j;
  }
  if (positives == 0 || negatives == 0) return 0.5;
  return (rank_sum - positives * (positives + 1) / 2) / (positives * negatives);
}

ClassEvaluator::ClassEvaluator(const HeatmapEvalOptions& options) : options_(options) {
  ThrowIfInvalid(options.Validate());
}

void ClassEvaluator::AddPanorama(const BearingHeatmap& heatmap,
                                 const std::vector<LandmarkTruth>& truths) {
  ThrowIfInvalid(heatmap.Validate(), "heatmap");
  const std::vector<int> peaks = FindPeaks(heatmap, options_);
  auto near = [&](double a, double b) {
    return std::abs(AngleDifference(a, b)) <= options_.tolerance;
  };
  ++counts_.n_panoramas;
  for (const LandmarkTruth& truth : truths) {
    if (!truth.eligible) continue;
    ++counts_.n_landmarks;
    counts_.n_found += std::any_of(peaks.begin(), peaks.end(), [&](int p) {
      return near(heatmap.BearingOfBin(p), truth.bearing);
    });
  }
  for (int p : peaks) {
    const bool at_landmark = std::any_of(truths.begin(), truths.end(), [&](const auto& t) {
      return near(heatmap.BearingOfBin(p), t.bearing);
    });
    counts_.n_false_peaks += !at_landmark;
  }
  for (int bin = 0; bin < heatmap.num_bins(); ++bin) {
    bool positive = false, dont_care = false;
    for (const LandmarkTruth& truth : truths) {
      if (!near(heatmap.BearingOfBin(bin), truth.bearing)) continue;
      (truth.eligible ? positive : dont_care) = true;
    }
    if (!positive && dont_care) continue;
    scores_.push_back(heatmap.values[bin]);
    labels_.push_back(positive);
  }
}

ClassEvalResult ClassEvaluator::Result() const {
  ClassEvalResult r = counts_;
  r.recall = r.n_landmarks > 0 ? static_cast<double>(r.n_found) / r.n_landmarks : 0.0;
  r.false_peaks_per_panorama =
      r.n_panoramas > 0 ? static_cast<double>(r.n_false_peaks) / r.n_panoramas : 0.0;
  r.auc = AreaUnderRoc(scores_, labels_);
  return r;
}

ThresholdChoice ChooseHardThreshold(const std::vector<BearingHeatmap>& soft,
                                    const std::vector<std::vector<LandmarkTruth>>& truths,
                                    const HardDetectorOptions& hard,
                                    const HeatmapEvalOptions& options, double step) {
  ThrowIfInvalid(options.Validate());
  ThrowIfInvalid(hard.Validate());
  if (soft.size() != truths.size()) {
    throw InputError("ChooseHardThreshold: " + std::to_string(soft.size()) + " heatmaps but " +
                     std::to_string(truths.size()) + " truth lists: expected one each");
  }
  if (!(step > 0.0 && step <= 1.0)) {
    throw InputError("ChooseHardThreshold: step = " + std::to_string(step) +
                     ": expected a value in (0, 1]");
  }
  auto near = [&](double a, double b) {
    return std::abs(AngleDifference(a, b)) <= options.tolerance;
  };
  ThresholdChoice best;
  best.f1 = -1.0;
  const int steps = static_cast<int>(std::floor(1.0 / step + 1e-9));
  for (int i = 0; i <= steps; ++i) {
    HardDetectorOptions o = hard;
    o.thresholds.clear();
    o.default_threshold = std::min(1.0, i * step);
    ThresholdChoice c;
    c.threshold = o.default_threshold;
    for (size_t p = 0; p < soft.size(); ++p) {
      const HardResult result = DetectHard({soft[p]}, {"class"}, o);
      for (const LandmarkTruth& t : truths[p]) {
        if (!t.eligible) continue;
        const bool found =
            std::any_of(result.detections.begin(), result.detections.end(),
                        [&](const HardDetection& d) { return near(d.bearing, t.bearing); });
        ++(found ? c.true_positives : c.false_negatives);
      }
      for (const HardDetection& d : result.detections) {
        c.false_positives +=
            std::none_of(truths[p].begin(), truths[p].end(),
                         [&](const LandmarkTruth& t) { return near(d.bearing, t.bearing); });
      }
    }
    const int denominator = 2 * c.true_positives + c.false_positives + c.false_negatives;
    c.f1 = denominator > 0 ? 2.0 * c.true_positives / denominator : 0.0;
    if (c.f1 > best.f1) best = c;
  }
  return best;
}

}  // namespace semloc::detection
