#pragma once

// Filter taps and small formulas of HOGE and HQC (seed 000 Sec. III-A, III-B), for
// detection/*.cpp only.

#include <algorithm>
#include <cmath>
#include <vector>

#include "detection/features.h"

namespace semloc::detection::internal {

// Sampled 1D factors of the separable G2 basis (Freeman & Adelson):
//   G2a = p(x) q(y) ~ d2/dx2 G,  G2b = o(x) o(y) ~ d2/dxdy G,  G2c = q(x) p(y) ~ d2/dy2 G,
// with q the Gaussian (sum 1), p = (x^2/s^2 - 1) q made exactly zero-sum and o = (x/s) q (odd),
// so every steered filter has zero DC response: the "bandpass" that makes eq. 1 blind to I + b.
// Index d + radius holds the tap at offset d in [-radius, radius].
struct G2Taps {
  int radius = 0;
  std::vector<float> p, q, o;
};
G2Taps MakeG2Taps(double sigma_px);

// Coefficients steering the basis to orientation t: d2/du2 along u = (cos t, sin t) is
// cos^2 t G2a + 2 cos t sin t G2b + sin^2 t G2c (exact for the sampled basis too).
struct SteeringWeights {
  double a = 0.0, b = 0.0, c = 0.0;
};
std::vector<SteeringWeights> SteeringOf(int num_orientations);

// Eq. 2's epsilon: options.epsilon_fraction of the energy of a block whose every pixel gives the
// largest |G2_0| response to a step edge of height grey_range (see HogeOptions).
double HogeEpsilon(const G2Taps& taps, const HogeOptions& options, double grey_range);

// HQC colour index of an RGB value in [0, 255]: nearest level of k per channel (for a uniform
// grid the nearest colour in RGB is the nearest level in each channel), (r * k + g) * k + b.
inline int QuantiseLevel(float value, int k) {
  const long level = std::lround(static_cast<double>(value) * (k - 1) / 255.0);
  return static_cast<int>(std::clamp<long>(level, 0, k - 1));
}
inline int ColourIndex(float r, float g, float b, int k) {
  return (QuantiseLevel(r, k) * k + QuantiseLevel(g, k)) * k + QuantiseLevel(b, k);
}

}  // namespace semloc::detection::internal
