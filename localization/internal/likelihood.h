#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/bearing_heatmap.h"
#include "core/pose2.h"
#include "localization/floor_plan.h"
#include "localization/internal/pose_arrays.h"
#include "localization/internal/visibility.h"
#include "localization/particle_filter_options.h"

namespace semloc::localization::internal {

// Sub-samples per bin of the correlation tables; linear interpolation between them is exact to
// ~1e-5 of the peak for sigma >= 1 bin.
inline constexpr int kSubsamples = 16;

// One observed heatmap prepared for per-particle lookups.
struct ObservedClass {
  int class_id = 0;
  int num_bins = 0;
  double bin_width = 0.0;
  int half_bins = 0;  // bump support, bins either side of the centre bin.
  const std::vector<double>* values = nullptr;
  // <z, g_delta> at delta = -pi + m * bin_width / kSubsamples; float halves the tables' cache
  // footprint (and their error, ~1e-6 of a peak, is far below the interpolation's).
  std::vector<float> correlation;
  std::vector<double> energy;  // |g_delta|^2 at the same offsets within one bin (periodic).
  double unit_energy = 1.0;    // E: |g|^2 of a bump centred on a bin.
  // Whether the fast path applies: a bump's support (half_bins + 1 bins either side) is below a
  // quarter turn, so only neighbouring bumps overlap and a bump's tails do not meet.
  bool fast = true;
  // The bump g at offsets (o - 1 - reach) * bin_width / kSubsamples, o = 0 .. 2 reach + 2, where
  // reach = (half_bins + 1) * kSubsamples: zero at both spare ends.
  std::vector<double> kernel;
};

// The weights of seed 000 eq. 6-7 (WeightModel) for a map's landmarks as a VisibilityTable
// holds them. Not thread-safe (Compute reuses scratch space).
class LikelihoodModel {
 public:
  LikelihoodModel() = default;
  LikelihoodModel(const LikelihoodOptions& options, int num_landmarks);

  // Checks `heatmaps` against a map of `num_classes` classes (throws semloc::InputError naming
  // every bad heatmap) and tabulates each for lookups; the result points into `heatmaps`.
  std::vector<ObservedClass> Prepare(const std::vector<BearingHeatmap>& heatmaps,
                                     int num_classes) const;
  // Log-likelihood from s, e (in units of E) and the number n of expected objects. Inline: the
  // fast path calls it once per particle.
  double Combine(double s, double e, int n) const {
    if (options_.weight_model == WeightModel::kInnerProduct) {
      return std::log(options_.inner_product_floor + s);
    }
    const std::size_t k = std::min<std::size_t>(std::max(n, 0), tempering_scale_.size() - 1);
    return tempering_scale_[k] * (2.0 * s - e);
  }

  // Fills out[i] for every pose: the fast path, or the naive one where the fast one's
  // assumptions fail (bumps wider than a quarter turn).
  void Compute(const PoseArrays& poses, const std::vector<BearingHeatmap>& heatmaps,
               const std::vector<ObservedClass>& observed, const VisibilityTable& visibility,
               const FloorPlan* floor_plan, double* out) const;
  // One pose, the fast path (requires every observed class's `fast`).
  double Fast(double x, double y, double yaw, const std::vector<ObservedClass>& observed,
              const VisibilityTable& visibility, const FloorPlan* floor_plan) const;
  // One pose, the reference: renders each expected heatmap (eq. 7) in full.
  double Naive(double x, double y, double yaw, const std::vector<BearingHeatmap>& heatmaps,
               const VisibilityTable& visibility, const FloorPlan* floor_plan) const;
  // Eq. 7: the heatmap a robot at `T_world_robot` expects for `class_id` (a class of the map),
  // `num_bins` bins.
  BearingHeatmap Expected(const Pose2& T_world_robot, int class_id, int num_bins,
                          const VisibilityTable& visibility) const;

 private:
  LikelihoodOptions options_;
  // gain / max(1, n)^tempering_exponent for n = 0 .. number of landmarks (kTempered).
  std::vector<double> tempering_scale_;
  mutable std::vector<int> scratch_cell_start_, scratch_order_;  // Compute.
};

}  // namespace semloc::localization::internal
