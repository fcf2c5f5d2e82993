#pragma once

#include <cstdint>

// The per-row loops of the image degradations (sim/degradation.cpp), written so the compiler
// vectorises them and compiled per instruction set (core/simd_clones.h). sim/ is compiled without
// FMA contraction, so every version rounds as the baseline does: a frame gets the same bytes on
// every CPU (tests/sim/degradation_isa_bits_main.cpp). Rows are `width` pixels; planar rows hold
// one colour each, interleaved ones RGB triples.
namespace semloc::sim::internal {

// r[u], g[u], b[u] = rgb[3u], rgb[3u + 1], rgb[3u + 2].
void SplitRgbRow(const std::uint8_t* rgb, int width, float* r, float* g, float* b);

// gain[u] += weight * across[u].
void AddScaledRow(float weight, const float* across, int width, float* gain);

// row[u] *= gain[u].
void MultiplyRow(const float* gain, int width, float* row);

// row[u] = min(row[u] * factor, 255).
void ExposeRow(float factor, int width, float* row);

// One row's motion-blur shift in pixels (sim::MotionBlurShiftPx): a static point's bearing rate
// -angular_speed + linear_speed sin_relative[u] / rho with rho = range_m[u] cos_elevation (the
// second term only where rho is finite and > 0), times -px_per_rad_s, clamped to
// [-max_shift_px, max_shift_px]. range_m may be null (every point at infinity).
struct ShiftRow {
  double px_per_rad_s = 0.0;
  double angular_speed = 0.0;
  double linear_speed = 0.0;
  double cos_elevation = 1.0;
  double max_shift_px = 0.0;
};
void BlurShiftRow(const ShiftRow& p, const double* sin_relative, const float* range_m, int width,
                  double* shift_px);

// Each pixel's blur window in a row padded by `pad` columns of wrap on either side: the window
// [a, b) = u + pad + 0.5 -+ |shift| / 2, its first and last columns, the covered fractions of
// those two, and 1 / |shift|. first = -1 marks a pixel that does not move (|shift| < 1e-9).
struct BlurWindows {
  int* first;
  int* last;
  double* first_weight;
  double* last_weight;
  double* inverse_length;
};
void BlurWindowRow(const double* shift_px, int width, int pad, const BlurWindows& windows);

// ext[3i + c] = rows[c][(i - pad) mod width] for i in [0, width + 2 pad): the three planar rows
// interleaved and wrapped at the seam.
void InterleavePadded(const float* r, const float* g, const float* b, int width, int pad,
                      float* ext);

// Each pixel the mean of its window over ext (BlurWindowRow), written into the planar rows; the
// three colours share one pass over the window. Sums are in double, in column order.
void BlurRow(const float* ext, const BlurWindows& windows, int width, float* r, float* g, float* b);

// values[3u + c] = rows[c][u].
void InterleaveRow(const float* r, const float* g, const float* b, int width, float* values);

// out[i] = the nearest level in [0, 255] of values[i] + sqrt(read_variance + shot *
// max(values[i], 0)) * normal[i], or of values[i] when normal is null. Values are NaN-free.
void NoisyLevelsRow(const float* values, const float* normal, float read_variance, float shot,
                    int count, std::uint8_t* out);

}  // namespace semloc::sim::internal
