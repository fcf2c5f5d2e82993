#include "localization/internal/resampling.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "core/angles.h"

namespace semloc::localization::internal {

void AugmentedMcl::Observe(double average_likelihood) {
  if (!(options_.alpha_slow > 0.0)) return;
  if (w_slow_ == 0.0) w_slow_ = w_fast_ = average_likelihood;
  w_slow_ += options_.alpha_slow * (average_likelihood - w_slow_);
  w_fast_ += options_.alpha_fast * (average_likelihood - w_fast_);
}

bool AugmentedMcl::WantsInjection(int num_particles) const {
  return options_.alpha_slow > 0.0 && w_slow_ > 0.0 &&
         (1.0 - w_fast_ / w_slow_) * num_particles >= 1.0;
}

double AugmentedMcl::InjectionFraction() const {
  double inject = options_.fraction;
  if (options_.alpha_slow > 0.0 && w_slow_ > 0.0) {
    inject = std::max(inject, 1.0 - w_fast_ / w_slow_);
  }
  return std::clamp(inject, 0.0, 1.0);
}

double CumulativeSums(const std::vector<double>& w, int n, std::vector<double>& cumulative) {
  cumulative.resize(n);
  double running = 0.0;
  for (int i = 0; i < n; ++i) cumulative[i] = (running += w[i]);
  return running;
}

void LowVarianceResample(const PoseArrays& from, const std::vector<double>& cumulative,
                         double total, int kept, std::mt19937_64& rng, PoseArrays& to) {
  const int n = from.size();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double spacing = total / std::max(1, kept);
  const double offset = unit(rng) * spacing;
  int i = 0;
  for (int m = 0; m < kept; ++m) {
    const double u = offset + m * spacing;
    while (i < n - 1 && cumulative[i] < u) ++i;
    to.Append(from.x[i], from.y[i], from.yaw[i]);
  }
}

int KldResample(const PoseArrays& from, const std::vector<double>& cumulative, double total,
                const KldSamplingOptions& options, int max_count, std::mt19937_64& rng,
                PoseArrays& to) {
  const int n = from.size();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::unordered_set<long long> bins;
  const int start = to.size();
  int needed = options.min_particles;
  while (to.size() - start < max_count && to.size() - start < needed) {
    const double u = unit(rng) * total;
    const int i = static_cast<int>(std::lower_bound(cumulative.begin(), cumulative.end(), u) -
                                   cumulative.begin());
    const int j = std::min(i, n - 1);
    to.Append(from.x[j], from.y[j], from.yaw[j]);
    const long long bx = static_cast<long long>(std::floor(from.x[j] / options.bin_xy_m));
    const long long by = static_cast<long long>(std::floor(from.y[j] / options.bin_xy_m));
    const long long bt = static_cast<long long>(std::floor((from.yaw[j] + kPi) / options.bin_yaw));
    if (bins.insert(((bx & 0xFFFFF) << 40) | ((by & 0xFFFFF) << 20) | (bt & 0xFFFFF)).second) {
      const int k = static_cast<int>(bins.size());
      if (k > 1) {
        const double a = 2.0 / (9.0 * (k - 1));
        const double c = 1.0 - a + std::sqrt(a) * options.z;
        needed =
            std::max(options.min_particles,
                     static_cast<int>(std::ceil((k - 1) / (2.0 * options.epsilon) * c * c * c)));
      }
    }
  }
  return to.size() - start;
}

}  // namespace semloc::localization::internal
