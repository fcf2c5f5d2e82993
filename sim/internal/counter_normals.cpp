#include "sim/internal/counter_normals.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/random.h"
#include "core/simd_clones.h"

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

// Phi^-1 of (bits + 0.5) 2^-32: the exact quantile in the outer cells, else the table
// interpolated.
float Normal(std::uint32_t bits, const float* table) {
  const std::uint32_t cell = bits >> (32 - kTableBits);
  if (cell == 0 || cell == kCells - 1) {
    return static_cast<float>(NormalQuantile((double(bits) + 0.5) * kUnit));
  }
  const float fraction = static_cast<float>(bits & ((1u << (32 - kTableBits)) - 1)) *
                         (1.0f / (1u << (32 - kTableBits)));
  return table[cell] + fraction * (table[cell + 1] - table[cell]);
}

// bits[2j], bits[2j + 1] = the low and high halves of SplitMix64(key + first_pair + j).
SEMLOC_SIMD_CLONES
void HashPairs(std::uint64_t key, int pairs, std::uint32_t* bits) {
  for (int j = 0; j < pairs; ++j) {
    const std::uint64_t h = SplitMix64(key + static_cast<std::uint64_t>(j));
    bits[2 * j] = static_cast<std::uint32_t>(h);
    bits[2 * j + 1] = static_cast<std::uint32_t>(h >> 32);
  }
}

// Normal() for every cell, the outer two interpolated from the table's unused ends, and whether
// any draw fell in those (2 in 2^16 do): FillCounterNormals then replaces them with the exact
// values. Branch-free, so it vectorises.
SEMLOC_SIMD_CLONES
bool TableNormals(const std::uint32_t* bits, int count, const float* table, float* out) {
  int outer = 0;
  for (int i = 0; i < count; ++i) {
    const std::uint32_t cell = bits[i] >> (32 - kTableBits);
    const float fraction = static_cast<float>(bits[i] & ((1u << (32 - kTableBits)) - 1)) *
                           (1.0f / (1u << (32 - kTableBits)));
    out[i] = table[cell] + fraction * (table[cell + 1] - table[cell]);
    outer |= static_cast<int>(cell == 0) | static_cast<int>(cell == kCells - 1);
  }
  return outer != 0;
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
  // In chunks through a buffer on the stack: the hash pass and the table pass each vectorise.
  constexpr int kChunk = 512;
  std::uint32_t bits[kChunk];
  for (int start = 0; start < count; start += kChunk) {
    const int n = std::min(kChunk, count - start);
    HashPairs(key + static_cast<std::uint64_t>(start / 2), (n + 1) / 2, bits);
    if (!TableNormals(bits, n, table, out + start)) continue;
    for (int i = 0; i < n; ++i) {
      const std::uint32_t cell = bits[i] >> (32 - kTableBits);
      if (cell == 0 || cell == kCells - 1) out[start + i] = Normal(bits[i], table);
    }
  }
}

}  // namespace semloc::sim::internal
