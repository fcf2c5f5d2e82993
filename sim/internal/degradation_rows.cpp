#include "sim/internal/degradation_rows.h"

#include <algorithm>
#include <cmath>

#include "core/simd_clones.h"

namespace semloc::sim::internal {

SEMLOC_SIMD_CLONES
void SplitRgbRow(const std::uint8_t* rgb, int width, float* r, float* g, float* b) {
  for (int u = 0; u < width; ++u) {
    r[u] = rgb[3 * u];
    g[u] = rgb[3 * u + 1];
    b[u] = rgb[3 * u + 2];
  }
}

SEMLOC_SIMD_CLONES
void AddScaledRow(float weight, const float* across, int width, float* gain) {
  for (int u = 0; u < width; ++u) gain[u] += weight * across[u];
}

SEMLOC_SIMD_CLONES
void MultiplyRow(const float* gain, int width, float* row) {
  for (int u = 0; u < width; ++u) row[u] *= gain[u];
}

SEMLOC_SIMD_CLONES
void ExposeRow(float factor, int width, float* row) {
  for (int u = 0; u < width; ++u) row[u] = std::min(row[u] * factor, 255.0f);
}

SEMLOC_SIMD_CLONES
void BlurShiftRow(const ShiftRow& p, const double* sin_relative, const float* range_m, int width,
                  double* shift_px) {
  const double rotation = -p.angular_speed;
  const double limit = p.max_shift_px;
  if (p.linear_speed == 0.0 || range_m == nullptr) {
    const double shift = std::clamp(-p.px_per_rad_s * rotation, -limit, limit);
    std::fill(shift_px, shift_px + width, shift);
    return;
  }
  constexpr double kInfinity = HUGE_VAL;
  for (int u = 0; u < width; ++u) {
    const double rho = static_cast<double>(range_m[u]) * p.cos_elevation;
    // Both comparisons fail for NaN: the translation term counts only where rho is finite and
    // positive. Computed everywhere and selected, so the loop has no branch.
    const bool near = rho > 0.0 && rho < kInfinity;
    const double translation = p.linear_speed * sin_relative[u] / rho;
    const double rate = near ? rotation + translation : rotation;
    shift_px[u] = std::clamp(-p.px_per_rad_s * rate, -limit, limit);
  }
}

SEMLOC_SIMD_CLONES
void BlurWindowRow(const double* shift_px, int width, int pad, const BlurWindows& windows) {
  for (int u = 0; u < width; ++u) {
    const double length = std::abs(shift_px[u]);
    const double a = u + 0.5 - 0.5 * length + pad, b = a + length;
    const int first = static_cast<int>(a), last = static_cast<int>(b);
    windows.first[u] = length < 1e-9 ? -1 : first;
    windows.last[u] = last;
    windows.first_weight[u] = first + 1 - a;
    windows.last_weight[u] = b - last;
    windows.inverse_length[u] = 1.0 / length;
  }
}

SEMLOC_SIMD_CLONES
void InterleavePadded(const float* r, const float* g, const float* b, int width, int pad,
                      float* ext) {
  const auto put = [&](int i, int u) {
    ext[3 * i] = r[u];
    ext[3 * i + 1] = g[u];
    ext[3 * i + 2] = b[u];
  };
  for (int i = 0; i < pad; ++i) put(i, width - pad + i);
  for (int u = 0; u < width; ++u) put(pad + u, u);
  for (int i = 0; i < pad; ++i) put(pad + width + i, i);
}

// The window's length varies per pixel (up to the model's max_motion_blur_px), so this loop does
// not vectorise; the three colours in one pass share its control and run as three chains.
void BlurRow(const float* ext, const BlurWindows& windows, int width, float* r, float* g,
             float* b) {
  for (int u = 0; u < width; ++u) {
    const int ia = windows.first[u], ib = windows.last[u];
    if (ia < 0) continue;
    const float* first = ext + 3 * ia;
    if (ia == ib) {
      r[u] = first[0];
      g[u] = first[1];
      b[u] = first[2];
      continue;
    }
    const double wa = windows.first_weight[u], wb = windows.last_weight[u];
    const float* last = ext + 3 * ib;
    double sr = wa * first[0] + wb * last[0];
    double sg = wa * first[1] + wb * last[1];
    double sb = wa * first[2] + wb * last[2];
    for (const float* p = first + 3; p < last; p += 3) {
      sr += p[0];
      sg += p[1];
      sb += p[2];
    }
    const double inverse = windows.inverse_length[u];
    r[u] = static_cast<float>(sr * inverse);
    g[u] = static_cast<float>(sg * inverse);
    b[u] = static_cast<float>(sb * inverse);
  }
}

SEMLOC_SIMD_CLONES
void InterleaveRow(const float* r, const float* g, const float* b, int width, float* values) {
  for (int u = 0; u < width; ++u) {
    values[3 * u] = r[u];
    values[3 * u + 1] = g[u];
    values[3 * u + 2] = b[u];
  }
}

namespace {

// The nearest level, clamped: floor(value + 0.5) in [0, 255]. Clamping first leaves value + 0.5
// >= 0, where truncation is floor, so this is exact without a call to floor (baseline x86-64
// has no rounding instruction) and vectorises.
inline std::uint8_t Level(float value) {
  const float clamped = std::min(std::max(value, 0.0f), 255.0f);
  return static_cast<std::uint8_t>(static_cast<int>(clamped + 0.5f));
}

}  // namespace

SEMLOC_SIMD_CLONES
void NoisyLevelsRow(const float* values, const float* normal, float read_variance, float shot,
                    int count, std::uint8_t* out) {
  if (normal == nullptr) {
    for (int i = 0; i < count; ++i) out[i] = Level(values[i]);
    return;
  }
  for (int i = 0; i < count; ++i) {
    const float sigma = std::sqrt(read_variance + shot * std::max(values[i], 0.0f));
    out[i] = Level(values[i] + sigma * normal[i]);
  }
}

}  // namespace semloc::sim::internal
