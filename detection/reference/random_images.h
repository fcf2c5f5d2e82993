#pragma once

// Random images for the detector's tests and benches: deterministic, no GL context needed.

#include <algorithm>
#include <cstddef>
#include <random>

#include "core/image.h"

namespace semloc::detection::reference {

// Piecewise-constant random colour patches of `patch` px with per-pixel noise: structure at
// block scale for HOGE and a spread of colours for HQC. Same seed, same image.
inline ImageRgb8 RandomImage(int width, int height, int patch, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> colour(0, 255), noise(-12, 12);
  const int pw = (width + patch - 1) / patch, ph = (height + patch - 1) / patch;
  std::vector<int> patches(static_cast<size_t>(pw) * ph * 3);
  for (int& c : patches) c = colour(rng);
  ImageRgb8 image(width, height, 3);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      for (int c = 0; c < 3; ++c) {
        const int base = patches[(static_cast<size_t>(v / patch) * pw + u / patch) * 3 + c];
        image.at(u, v, c) = static_cast<std::uint8_t>(std::clamp(base + noise(rng), 0, 255));
      }
    }
  }
  return image;
}

inline ImageF32 RandomGrey(int width, int height, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> value(0.0f, 255.0f);
  ImageF32 image(width, height, 1);
  for (float& v : image.data) v = value(rng);
  return image;
}

}  // namespace semloc::detection::reference
