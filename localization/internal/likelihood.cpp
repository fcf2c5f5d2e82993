#include "localization/internal/likelihood.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/angles.h"
#include "core/error.h"
#include "localization/internal/format.h"

namespace semloc::localization::internal {
namespace {

// Bumps are evaluated within this many sigmas (beyond, exp(-8) ~ 3e-4 of the peak and 6e-5 of
// the bump's mass); bumps closer than twice that are rendered together (max, eq. 7).
constexpr double kBumpSigmas = 4.0;

void CheckHeatmaps(const std::vector<BearingHeatmap>& heatmaps, int num_classes) {
  std::vector<Problem> problems;
  std::vector<bool> seen(num_classes, false);
  for (std::size_t h = 0; h < heatmaps.size(); ++h) {
    const BearingHeatmap& heatmap = heatmaps[h];
    const std::string key = "heatmaps[" + std::to_string(h) + "]";
    if (heatmap.class_id < 1 || heatmap.class_id > num_classes) {
      problems.push_back({"", 0, key + ".class_id", std::to_string(heatmap.class_id),
                          "a class of the map, in [1, " + std::to_string(num_classes) + "]"});
      continue;
    }
    if (seen[heatmap.class_id - 1]) {
      problems.push_back({"", 0, key + ".class_id", std::to_string(heatmap.class_id),
                          "at most one heatmap per class"});
    }
    seen[heatmap.class_id - 1] = true;
    if (heatmap.num_bins() != heatmaps.front().num_bins() || heatmap.num_bins() < 1) {
      problems.push_back({"", 0, key + ".values", std::to_string(heatmap.num_bins()) + " bins",
                          "the same number of bins as heatmaps[0] (" +
                              std::to_string(heatmaps.front().num_bins()) + "), at least 1"});
    }
    for (double value : heatmap.values) {
      if (!(value >= 0.0 && value <= 1.0)) {
        problems.push_back({"", 0, key + ".values", Num(value), "every value in [0, 1]"});
        break;
      }
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
}

// The correlation table of `heatmap` with the kernel: scatter each bin's value times the kernel
// into a table extended by the reach on both sides (a plain multiply-add the compiler
// vectorises), then fold the ends over. Sparse heatmaps (hard detections) skip their zero bins.
void Correlate(const BearingHeatmap& heatmap, ObservedClass& oc) {
  const int n = oc.num_bins;
  const int reach = (oc.half_bins + 1) * kSubsamples;
  const int table_size = n * kSubsamples;
  const std::vector<float> kernel(oc.kernel.begin() + 1, oc.kernel.end() - 1);
  std::vector<float> extended(static_cast<std::size_t>(table_size) + 2 * reach + 1, 0.0f);
  for (int b = 0; b < n; ++b) {
    const float z = static_cast<float>(heatmap.values[b]);
    if (z == 0.0f) continue;
    // Extended index of table entry (bin b's centre - reach) + reach.
    float* out = &extended[b * kSubsamples + kSubsamples / 2];
    for (int o = 0; o <= 2 * reach; ++o) out[o] += z * kernel[o];
  }
  oc.correlation.assign(table_size, 0.0f);
  int m = table_size - reach % table_size;  // table index of extended[0].
  if (m == table_size) m = 0;
  for (float value : extended) {
    oc.correlation[m] += value;
    if (++m == table_size) m = 0;
  }
}

ObservedClass PrepareOne(const BearingHeatmap& heatmap, double sigma) {
  const double inv_two_sigma2 = 0.5 / (sigma * sigma);
  ObservedClass oc;
  oc.class_id = heatmap.class_id;
  oc.num_bins = heatmap.num_bins();
  oc.bin_width = kTwoPi / oc.num_bins;
  oc.half_bins =
      std::min(oc.num_bins / 2, static_cast<int>(std::ceil(kBumpSigmas * sigma / oc.bin_width)));
  oc.values = &heatmap.values;
  const double step = oc.bin_width / kSubsamples;
  // Energy within one bin's offsets (the same for every bin).
  oc.energy.resize(kSubsamples + 1);
  for (int m = 0; m <= kSubsamples; ++m) {
    const double delta = -kPi + 0.5 * oc.bin_width + m * step;  // from bin 0's centre.
    double e = 0.0;
    for (int k = -oc.half_bins - 1; k <= oc.half_bins + 1; ++k) {
      const double d = (0.5 + k) * oc.bin_width - kPi - delta;
      const double g = std::exp(-d * d * inv_two_sigma2);
      e += g * g;
    }
    oc.energy[m] = e;
  }
  oc.unit_energy = oc.energy[0];
  oc.fast = 4.0 * (oc.half_bins + 1) * oc.bin_width < kTwoPi;
  const int reach = (oc.half_bins + 1) * kSubsamples;
  // One spare entry past each end for interpolation at the support's edges.
  oc.kernel.assign(2 * reach + 3, 0.0);
  for (int o = -reach; o <= reach; ++o) {
    oc.kernel[o + reach + 1] = std::exp(-(o * step) * (o * step) * inv_two_sigma2);
  }
  Correlate(heatmap, oc);
  return oc;
}

}  // namespace

LikelihoodModel::LikelihoodModel(const LikelihoodOptions& options, int num_landmarks)
    : options_(options) {
  tempering_scale_.resize(num_landmarks + 1);
  for (std::size_t n = 0; n < tempering_scale_.size(); ++n) {
    tempering_scale_[n] = options_.gain / (options_.tempering_exponent > 0.0
                                               ? std::pow(std::max(1.0, static_cast<double>(n)),
                                                          options_.tempering_exponent)
                                               : 1.0);
  }
}

std::vector<ObservedClass> LikelihoodModel::Prepare(const std::vector<BearingHeatmap>& heatmaps,
                                                    int num_classes) const {
  CheckHeatmaps(heatmaps, num_classes);
  std::vector<ObservedClass> observed;
  for (const BearingHeatmap& heatmap : heatmaps) {
    observed.push_back(PrepareOne(heatmap, options_.sigma));
  }
  return observed;
}

double LikelihoodModel::Naive(double x, double y, double yaw,
                              const std::vector<BearingHeatmap>& heatmaps,
                              const VisibilityTable& visibility,
                              const FloorPlan* floor_plan) const {
  const double inv_two_sigma2 = 0.5 / (options_.sigma * options_.sigma);
  double s = 0.0, e = 0.0, unit = 1.0;
  int n = 0;
  for (std::size_t h = 0; h < heatmaps.size(); ++h) {
    const BearingHeatmap& z = heatmaps[h];
    const int bins = z.num_bins();
    if (h == 0) {
      unit = 0.0;
      for (int b = 0; b < bins; ++b) {
        const double d = AngleDifference(z.BearingOfBin(b), z.BearingOfBin(0));
        unit += std::exp(-2.0 * d * d * inv_two_sigma2);
      }
    }
    std::vector<double> bearings;
    for (int l : visibility.landmarks_of_class(z.class_id - 1)) {
      if (visibility.IsVisible({x, y}, l))
        bearings.push_back(
            Pose2{x, y, yaw}.BearingTo({visibility.landmark_x()[l], visibility.landmark_y()[l]}));
    }
    n += static_cast<int>(bearings.size());
    for (int b = 0; b < bins && !bearings.empty(); ++b) {
      double g = 0.0;
      for (double bearing : bearings) {
        const double d = AngleDifference(z.BearingOfBin(b), bearing);
        g = std::max(g, std::exp(-d * d * inv_two_sigma2));
      }
      s += z.values[b] * g;
      e += g * g;
    }
  }
  double log_likelihood = Combine(s / unit, e / unit, n);
  if (floor_plan && !floor_plan->IsFree({x, y})) log_likelihood -= options_.occupied_log_penalty;
  return log_likelihood;
}

BearingHeatmap LikelihoodModel::Expected(const Pose2& T_world_robot, int class_id, int num_bins,
                                         const VisibilityTable& visibility) const {
  BearingHeatmap heatmap(class_id, num_bins);
  const double inv_two_sigma2 = 0.5 / (options_.sigma * options_.sigma);
  for (int l : visibility.landmarks_of_class(class_id - 1)) {
    if (!visibility.IsVisible({T_world_robot.x, T_world_robot.y}, l)) continue;
    const double bearing =
        T_world_robot.BearingTo({visibility.landmark_x()[l], visibility.landmark_y()[l]});
    for (int b = 0; b < num_bins; ++b) {
      const double d = AngleDifference(heatmap.BearingOfBin(b), bearing);
      heatmap.values[b] = std::max(heatmap.values[b], std::exp(-d * d * inv_two_sigma2));
    }
  }
  return heatmap;
}

}  // namespace semloc::localization::internal
