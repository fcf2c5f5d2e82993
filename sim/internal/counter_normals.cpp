#include "sim/internal/counter_normals.h"

#include <cmath>
#include <vector>

#include "core/random.h"

namespace semloc::sim::internal {
namespace {

constexpr int kTableBits = 16;
constexpr int kCells = 1 << kTableBits;
constexpr double kUnit = 0x1.0p-32;  // 32 random bits to (0, 1): (bits + 0.5) * 2^-32.

// Phi^-1 at p = j / 2^16 for j = 1 .. 2^16 - 1 (the ends are unused: the outer cells are exact).
const std::vector<float>& QuantileTable() {
  static const std::vector<float> table = [] {
    std::vector<float> t(kCells + 1, 0.0f);
    for (int j = 1; j < kCells; ++j) t[j] = static_cast<float>(NormalQuantile(double(j) / kCells));
    return t;
  }();
  return table;
}

float Normal(std::uint32_t bits, const float* table) {
  const std::uint32_t cell = bits >> (32 - kTableBits);
  if (cell == 0 || cell == kCells - 1) {
    return static_cast<float>(NormalQuantile((double(bits) + 0.5) * kUnit));
  }
  const float fraction = static_cast<float>(bits & ((1u << (32 - kTableBits)) - 1)) *
                         (1.0f / (1u << (32 - kTableBits)));
  return table[cell] + fraction * (table[cell + 1] - table[cell]);
}

}  // namespace

double NormalQuantile(double p) {
  // Phi(z) = erfc(-z / sqrt 2) / 2 rises with z: bisect until the bracket stops shrinking.
  double low = -40.0, high = 40.0;
  for (int i = 0; i < 200 && high - low > 1e-13; ++i) {
    const double mid = 0.5 * (low + high);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

void FillCounterNormals(std::uint64_t key, int count, float* out) {
  const float* table = QuantileTable().data();
  for (int i = 0; i < count; i += 2) {
    const std::uint64_t h = SplitMix64(key + static_cast<std::uint64_t>(i / 2));
    out[i] = Normal(static_cast<std::uint32_t>(h), table);
    if (i + 1 < count) out[i + 1] = Normal(static_cast<std::uint32_t>(h >> 32), table);
  }
}

}  // namespace semloc::sim::internal
