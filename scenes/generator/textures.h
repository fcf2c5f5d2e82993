#pragma once

#include <cstdint>
#include <map>
#include <opencv2/core.hpp>
#include <random>
#include <string>

namespace semloc::scenes::generator {

// Draws every texture of the shipped assets (file name -> 8-bit BGR image). Variants of a
// texture NAME.png are NAME_v1.png, NAME_v2.png, ... (the renderer's `texture_variant`).
// All randomness (stone grain, noise) comes from `rng`, so equal seeds give equal pixels.
std::map<std::string, cv::Mat> DrawTextures(std::mt19937_64& rng);

// A uniform number in [0, 1) from the raw engine output. Unlike std::uniform_real_distribution,
// whose algorithm the standard leaves open, this gives the same value with every library.
double Uniform01(std::mt19937_64& rng);

}  // namespace semloc::scenes::generator
