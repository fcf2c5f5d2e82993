#include "detection/internal/filters.h"

#include <numbers>

namespace semloc::detection::internal {

G2Taps MakeG2Taps(double sigma_px) {
  G2Taps taps;
  taps.radius = static_cast<int>(std::ceil(3.0 * sigma_px));
  const int n = 2 * taps.radius + 1;
  std::vector<double> g(n), p(n), o(n);
  double g_sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = (i - taps.radius) / sigma_px;
    g[i] = std::exp(-0.5 * x * x);
    g_sum += g[i];
  }
  double p_mean = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = (i - taps.radius) / sigma_px;
    g[i] /= g_sum;
    p[i] = (x * x - 1.0) * g[i];
    o[i] = x * g[i];
    p_mean += p[i] / n;
  }
  taps.p.resize(n);
  taps.q.resize(n);
  taps.o.resize(n);
  for (int i = 0; i < n; ++i) {
    // Removing the mean keeps the second derivative's zero DC response after sampling.
    taps.p[i] = static_cast<float>(p[i] - p_mean);
    taps.q[i] = static_cast<float>(g[i]);
    taps.o[i] = static_cast<float>(o[i]);
  }
  return taps;
}

std::vector<SteeringWeights> SteeringOf(int num_orientations) {
  std::vector<SteeringWeights> weights(num_orientations);
  for (int t = 0; t < num_orientations; ++t) {
    const double angle = t * std::numbers::pi / num_orientations;
    const double c = std::cos(angle), s = std::sin(angle);
    weights[t] = {c * c, 2.0 * c * s, s * s};
  }
  return weights;
}

double HogeEpsilon(const G2Taps& taps, const HogeOptions& options, double grey_range) {
  // Response of p(x) q(y) (sum q = 1) at offset x0 from a unit vertical step: the sum of the taps
  // that land on the bright side.
  double largest = 0.0;
  const int n = static_cast<int>(taps.p.size());
  for (int start = 0; start < n; ++start) {
    double response = 0.0;
    for (int i = start; i < n; ++i) response += taps.p[i];
    largest = std::max(largest, std::abs(response));
  }
  const double peak = largest * grey_range;
  return options.epsilon_fraction * options.block_px * options.block_px * peak * peak;
}

}  // namespace semloc::detection::internal
