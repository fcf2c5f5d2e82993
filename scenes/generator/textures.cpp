#include "scenes/generator/textures.h"

#include "scenes/generator/texture_sets.h"

namespace semloc::scenes::generator {

double Uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

std::map<std::string, cv::Mat> DrawTextures(std::mt19937_64& rng) {
  std::map<std::string, cv::Mat> textures;
  DrawStationTextures(rng, textures);
  DrawOfficeTextures(rng, textures);
  return textures;
}

}  // namespace semloc::scenes::generator
