// Fuzzes the mesh import wrapper: LoadMeshAsset on the input's mesh file, which must give a
// MeshAsset that keeps MeshPart's invariants. The mesh is the first file named mesh.EXT for a
// format the scenes use or assimp reads commonly (OBJ, PLY, STL, glTF, GLB, OFF); the other
// files are what it refers to (MTL files, textures).
// Input: fuzz_input.h's multi-file format, the bytes before the first marker being mesh.obj.
// Anything but semloc::InputError escaping is a bug.
#include <cstdlib>
#include <iostream>

#include "core/error.h"
#include "fuzz/fuzz_input.h"
#include "scenes/mesh.h"

namespace {

void Require(bool condition, const char* what) {
  if (condition) return;
  std::cerr << "LoadMeshAsset broke an invariant: " << what << "\n";
  std::abort();
}

void CheckAsset(const semloc::scenes::MeshAsset& asset) {
  Require(!asset.materials.empty(), "no materials");
  for (const semloc::scenes::MeshPart& part : asset.parts) {
    Require(part.normals.size() == part.positions.size(), "normals.size() != positions.size()");
    Require(part.uvs.size() == part.positions.size(), "uvs.size() != positions.size()");
    Require(part.indices.size() % 3 == 0, "indices.size() not a multiple of 3");
    for (std::uint32_t index : part.indices) {
      Require(index < part.positions.size(), "index >= positions.size()");
    }
    Require(part.material >= 0 && part.material < static_cast<int>(asset.materials.size()),
            "material out of range");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static semloc::fuzz::ScratchFolder scratch("mesh", {});
  const auto files = semloc::fuzz::SplitInput(data, size, "mesh.obj");
  if (!files) return -1;
  const char* const kMeshNames[] = {"mesh.obj",  "mesh.ply", "mesh.stl",
                                    "mesh.gltf", "mesh.glb", "mesh.off"};
  std::string mesh;
  for (const semloc::fuzz::InputFile& file : *files) {
    for (const char* name : kMeshNames) {
      if (mesh.empty() && file.name == name) mesh = name;
    }
  }
  if (mesh.empty()) return -1;
  scratch.Reset(*files);
  try {
    CheckAsset(semloc::scenes::LoadMeshAsset({.path = scratch.root() / mesh}));
  } catch (const semloc::InputError& error) {
    semloc::fuzz::ReportRefusal(error);
  }
  return 0;
}
