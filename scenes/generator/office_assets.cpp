#include "scenes/generator/assets.h"

namespace semloc::scenes::generator {

void AddOfficeAssets(AssetSet& assets) {}

}  // namespace semloc::scenes::generator
