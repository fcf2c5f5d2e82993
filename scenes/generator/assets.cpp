#include "scenes/generator/assets.h"

#include <random>

#include "scenes/generator/textures.h"

namespace semloc::scenes::generator {

AssetSet BuildAssetSet(std::uint64_t seed) {
  AssetSet assets;
  std::mt19937_64 rng(seed);
  assets.textures = DrawTextures(rng);
  AddStationAssets(assets);
  AddOfficeAssets(assets);
  return assets;
}

}  // namespace semloc::scenes::generator
