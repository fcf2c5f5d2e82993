#pragma once

// The texture sets of the shipped scenes (scenes/generator/textures.h draws both, in this order,
// from one generator).

#include <map>
#include <opencv2/core.hpp>
#include <random>
#include <string>

namespace semloc::scenes::generator {

// Adds the station's textures (stone, tiles, clock face, trashcans, posters, people, ...) to
// `textures`.
void DrawStationTextures(std::mt19937_64& rng, std::map<std::string, cv::Mat>& textures);
// Adds the office's textures (book spines, carpet, devices, mugs, ...) to `textures`.
void DrawOfficeTextures(std::mt19937_64& rng, std::map<std::string, cv::Mat>& textures);

}  // namespace semloc::scenes::generator
