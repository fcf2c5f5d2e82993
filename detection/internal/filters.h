#pragma once

// Filter taps, small formulas and the row-streaming kernels of HOGE and HQC (seed 000 Sec. III-A,
// III-B), for detection/*.cpp only.

// Hot loops are compiled per instruction set and picked at load time (core/simd_clones.h);
// detection/ is compiled without FMA contraction, so a panorama gives the same bits on every CPU
// (tests/detection/isa_bits_main.cpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/simd_clones.h"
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

// QuantiseLevel without the division and rounding per pixel: the same levels (bit for bit, so
// the fast detector and the reference quantise alike), from the smallest float of each level,
// found once by bisection (QuantiseLevel is monotone in the value).
class ColourQuantiser {
 public:
  explicit ColourQuantiser(int k);
  int k() const { return k_; }
  const std::vector<float>& thresholds() const { return thresholds_; }
  int Level(float value) const {
    int level = 0;
    for (float t : thresholds_) level += value >= t;
    return level;
  }
  int Index(float r, float g, float b) const { return (Level(r) * k_ + Level(g)) * k_ + Level(b); }
  // Level of an 8-bit value, as Level(float(value)).
  int Level8(std::uint8_t value) const { return level8_[value]; }

 private:
  int k_ = 0;
  std::vector<float> thresholds_;  // k - 1 values; Level(v) = number of thresholds <= v.
  std::array<std::uint8_t, 256> level8_{};
};

// HOGE block histograms (eq. 1-2) of a grey image one block row at a time, with scratch rows of
// the image's width only: vertical G2 factors first (rows mirrored at the top and bottom), then
// the horizontal ones (columns wrapped or mirrored), then the block sums of the six products of
// the basis responses, whose quadratic form gives every orientation's energy at once. Mirroring
// is cv::BORDER_REFLECT_101, wrapping cv::BORDER_WRAP (several times over for tiny images).
class HogeRowFilter {
 public:
  explicit HogeRowFilter(const HogeOptions& options);
  int num_bins() const { return options_.num_orientations + 1; }
  // Starts on a row-major width x height grey image (kept by pointer until the next Start) whose
  // values lie in [lo, hi] (epsilon of eq. 2 comes from hi - lo, see HogeOptions).
  void Start(const float* grey, int width, int height, bool wrap_columns, float lo, float hi);
  // Histograms of block row `by` (< height / block_px), planar: [bin * blocks + bx] for
  // bx < blocks = width / block_px.
  void BlockRow(int by, float* histograms);

 private:
  HogeOptions options_;
  G2Taps taps_;
  std::vector<SteeringWeights> steer_;
  const float* grey_ = nullptr;
  int width_ = 0, height_ = 0;
  double epsilon_ = 0.0;
  std::vector<int> column_of_padded_;  // padded column -> image column, width + 2 radius.
  std::vector<float> vq_, vp_, vo_;    // vertical factors of one row, padded.
  std::vector<float> products_;        // six product sums over a block row's pixel rows.
  std::vector<const float*> rows_;     // the vertical taps' image rows.
  std::vector<double> sums_, energy_;  // per block of the row: six sums, energies and total.
};

}  // namespace semloc::detection::internal
