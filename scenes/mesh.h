#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/image.h"
#include "scenes/scene.h"

namespace semloc::scenes {

// A surface appearance imported from a mesh file.
struct Material {
  std::string name;
  Eigen::Vector3f diffuse_rgb = Eigen::Vector3f(0.7f, 0.7f, 0.7f);  // linear [0, 1].
  Eigen::Vector3f emissive_rgb = Eigen::Vector3f::Zero();  // added unlit (windows, screens).
  // Diffuse texture (RGB, rows top to bottom), shared between materials that name the same
  // file; null if the material has none.
  std::shared_ptr<const ImageRgb8> diffuse_texture;
  std::filesystem::path texture_path;  // where the texture came from ("" if embedded/none).
};

// One triangle list with a single material. Invariants: normals and uvs have one entry per
// position; indices.size() is a multiple of 3 and every index < positions.size().
struct MeshPart {
  std::vector<Eigen::Vector3f> positions;  // metres, in the mesh frame after `scale` and `up`.
  std::vector<Eigen::Vector3f> normals;    // unit.
  std::vector<Eigen::Vector2f> uvs;        // (0, 0) = texture's bottom-left, as OBJ/assimp.
  std::vector<std::uint32_t> indices;
  int material = 0;  // index into MeshAsset::materials.
};

// A mesh file imported once, in metres, z up (the MeshRef's scale and up axis applied).
struct MeshAsset {
  std::filesystem::path path;
  std::vector<MeshPart> parts;
  std::vector<Material> materials;  // at least one.
  Eigen::AlignedBox3f bounds;       // of all positions.
  // What the import had to make up, one message each: texture files the mesh names that could
  // not be found or decoded (their materials use the diffuse colour), materials it references
  // but does not define (assimp's default material). Not errors — real-world models often
  // ship without some — but `semloc validate` prints them as warnings.
  std::vector<std::string> warnings;

  std::size_t NumTriangles() const;
};

// Imports `mesh` with assimp (any format assimp reads: OBJ, PLY, glTF2, FBX, Collada, ...),
// triangulated, with generated normals where the file has none, and loads its textures
// (external files next to the mesh, or embedded). Throws semloc::InputError naming the file if
// it is missing, unreadable, malformed (assimp fails, or reports an error it recovered from,
// such as an empty face), declares more elements than it has bytes, or has no triangles.
// Thread-safe: imports are serialised because assimp's logger is process-wide.
MeshAsset LoadMeshAsset(const MeshRef& mesh);

// Loads each distinct (path, scale, up) once; later requests return the same asset.
// Not thread-safe.
class MeshCache {
 public:
  std::shared_ptr<const MeshAsset> Get(const MeshRef& mesh);

 private:
  struct Entry {
    MeshRef ref;
    std::shared_ptr<const MeshAsset> asset;
  };
  std::vector<Entry> entries_;
};

// Material names a `box:` structure element may use (scene key `material`), sorted.
const std::vector<std::string>& BoxMaterialNames();

// A closed box of `size_m` (all > 0) centred at the origin with one material from
// BoxMaterialNames() ("" = "concrete"). Throws semloc::InputError for an unknown material.
MeshAsset MakeBoxAsset(const Eigen::Vector3d& size_m, const std::string& material);

// The 4x4 transform from a mesh's frame to the world frame for a placement (translation,
// rotation Rz(yaw) Ry(pitch) Rx(roll), uniform scale). MeshRef scale and up are already applied by
// LoadMeshAsset.
Eigen::Affine3d PlacementTransform(const Placement& placement);

}  // namespace semloc::scenes
