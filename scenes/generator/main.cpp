// semloc-make-assets OUT_DIR: writes the shipped scene assets (OBJ, MTL, PNG) into OUT_DIR.
// The output is byte-identical on every run; scenes/assets/ holds exactly this output.
#include <cstdio>
#include <exception>
#include <filesystem>

#include "scenes/generator/assets.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: semloc-make-assets OUT_DIR\n");
    return 2;
  }
  try {
    using namespace semloc::scenes::generator;
    const AssetSet assets = BuildAssetSet();
    const auto files = WriteAssetSet(assets, std::filesystem::path(argv[1]));
    std::size_t triangles = 0;
    for (const auto& mesh : assets.meshes) triangles += mesh.NumTriangles();
    std::printf("wrote %zu files (%zu meshes, %zu triangles) to %s\n", files.size(),
                assets.meshes.size(), triangles, argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "semloc-make-assets: %s\n", e.what());
    return 1;
  }
  return 0;
}
