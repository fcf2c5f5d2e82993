#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "scenes/generator/mesh_builder.h"

namespace semloc::scenes::generator {

// A surface appearance written to an MTL file.
struct MaterialSpec {
  std::string name;
  Eigen::Vector3d diffuse = Eigen::Vector3d(0.7, 0.7, 0.7);  // linear RGB [0, 1] (Kd).
  std::string texture;  // PNG file name beside the OBJ (map_Kd); "" for none.
  Eigen::Vector3d emissive = Eigen::Vector3d::Zero();  // Ke: unlit glow (glass, screens).
};

// A named piece of a mesh with one material. `closed` parts are watertight, outward-wound
// solids (tests check their signed volume and edge pairing); open parts are one-sided decals.
struct PartSpec {
  std::string name;
  std::string material;
  Geometry geometry;
  bool closed = true;
};

// One OBJ file (z up, metres, origin and facing as documented per asset) and its materials.
class AssetMesh {
 public:
  explicit AssetMesh(std::string name) : name_(std::move(name)) {}

  // Declares a material; later declarations of the same name replace it.
  void Material(const std::string& name, const Eigen::Vector3d& diffuse,
                const std::string& texture = "",
                const Eigen::Vector3d& emissive = Eigen::Vector3d::Zero());
  // Adds geometry to the part `part`, creating it on first use. The part's material and
  // closedness are fixed by the first call. Throws std::logic_error for an undeclared material.
  void Add(const std::string& part, const std::string& material, const Geometry& geometry,
           bool closed = true);

  const std::string& name() const { return name_; }
  const std::vector<PartSpec>& parts() const { return parts_; }
  const std::vector<MaterialSpec>& materials() const { return materials_; }
  std::size_t NumTriangles() const;
  Eigen::AlignedBox3d Bounds() const;

 private:
  std::string name_;
  std::vector<PartSpec> parts_;
  std::vector<MaterialSpec> materials_;
};

// Everything the generator writes: meshes (NAME.obj + NAME.mtl) and textures (file name ->
// 8-bit BGR image, written as PNG).
struct AssetSet {
  std::vector<AssetMesh> meshes;
  std::map<std::string, cv::Mat> textures;
};

// The OBJ text of `mesh` ("mtllib NAME.mtl", deduplicated v/vt/vn, one `o`/`usemtl` block per
// part). Numbers are printed with "%.5f" so the text is the same on every run and platform.
std::string ObjText(const AssetMesh& mesh);
// The MTL text of `mesh`'s materials (Kd, Ke, map_Kd with a path relative to the OBJ).
std::string MtlText(const AssetMesh& mesh);

// Writes every mesh and texture of `assets` into `dir` (created if missing) and returns the
// file names written, sorted. Throws std::runtime_error if a file cannot be written.
std::vector<std::string> WriteAssetSet(const AssetSet& assets, const std::filesystem::path& dir);

}  // namespace semloc::scenes::generator
