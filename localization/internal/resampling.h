#pragma once

#include <random>
#include <vector>

#include "localization/internal/pose_arrays.h"
#include "localization/particle_filter_options.h"

namespace semloc::localization::internal {

// Augmented MCL's running means w_slow, w_fast of the average likelihood and the injection
// share they ask for (Thrun et al., Probabilistic Robotics 8.3.5; see InjectionOptions).
class AugmentedMcl {
 public:
  AugmentedMcl() = default;
  explicit AugmentedMcl(const InjectionOptions& options) : options_(options) {}

  // Forgets the running means (a fresh cloud).
  void Reset() { w_slow_ = w_fast_ = 0.0; }
  // Folds in one update's average likelihood (> 0); no-op with the adaptive part off.
  void Observe(double average_likelihood);
  // Whether the adaptive share alone injects at least one of `num_particles` particles.
  bool WantsInjection(int num_particles) const;
  // The share of particles to inject at the next resampling, in [0, 1].
  double InjectionFraction() const;

 private:
  InjectionOptions options_;
  double w_slow_ = 0.0, w_fast_ = 0.0;
};

// cumulative[i] = w[0] + ... + w[i] for the first `n` weights; returns the sum.
double CumulativeSums(const std::vector<double>& w, int n, std::vector<double>& cumulative);

// Low-variance (systematic) resampling: one uniform offset, `kept` evenly spaced pointers over
// `cumulative` (of `from`'s weights, sum `total`); appends the poses picked to `to`.
void LowVarianceResample(const PoseArrays& from, const std::vector<double>& cumulative,
                         double total, int kept, std::mt19937_64& rng, PoseArrays& to);

// KLD-sampling (Fox 2003): multinomial draws from `from` (weights as `cumulative`, sum `total`)
// appended to `to` until the bound for the bins filled so far is met or `max_count` are drawn;
// returns how many were drawn.
int KldResample(const PoseArrays& from, const std::vector<double>& cumulative, double total,
                const KldSamplingOptions& options, int max_count, std::mt19937_64& rng,
                PoseArrays& to);

}  // namespace semloc::localization::internal
