#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "core/image.h"
#include "core/object_map.h"
#include "scenes/mesh.h"
#include "scenes/scene.h"

namespace semloc::sim {

// What a rendered instance is in the scene; only landmarks carry non-zero ids.
enum class InstanceKind { kStructure, kLandmark, kDistractor };

// One placed mesh of the world.
struct WorldInstance {
  InstanceKind kind = InstanceKind::kStructure;
  std::shared_ptr<const scenes::MeshAsset> asset;  // shared between instances of one mesh.
  Eigen::Affine3d T_world_mesh = Eigen::Affine3d::Identity();  // PlacementTransform.
  int class_id = 0;     // landmarks: the ObjectMap's 1-based class id; else 0.
  int instance_id = 0;  // landmarks: the ObjectMap's instance id; else 0.
  // Per-instance appearance (scenes::Variation): each diffuse RGB channel of every material is
  // multiplied by colour_scale (1 +- color_jitter, drawn from Variation::seed).
  Eigen::Vector3f colour_scale = Eigen::Vector3f::Ones();
  // One entry per asset material: the texture to use instead of the material's own (the
  // `_vN` file of Variation::texture_variant), or null to keep the material's.
  std::vector<std::shared_ptr<const ImageRgb8>> texture_overrides;
  Eigen::AlignedBox3d world_box;  // axis-aligned bounds of the placed mesh, metres.
  Eigen::Vector3d sphere_centre = Eigen::Vector3d::Zero();  // bounding sphere, world frame.
  double sphere_radius = 0.0;                               // metres.
};

// Everything the simulator draws, built once from a scene: structure, landmarks and
// distractors as instances of shared meshes, and the object map localization uses.
class World {
 public:
  // Loads every mesh (through one MeshCache, so repeated meshes load once) and applies each
  // entry's placement and variation. Throws InputError naming the scene entry for a mesh that
  // cannot be imported, a box material that does not exist, or a texture variant whose file
  // (`name_vN.png` next to `name.png`) is missing.
  explicit World(const scenes::SceneDescription& scene);

  const std::vector<WorldInstance>& instances() const { return instances_; }
  const ObjectMap& object_map() const { return object_map_; }
  const scenes::LightingSpec& lighting() const { return lighting_; }
  // Bounds of every instance (empty box if there are none).
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }
  // Index into instances() of the landmark with `instance_id`, or -1.
  int LandmarkIndex(int instance_id) const;

 private:
  std::vector<WorldInstance> instances_;
  ObjectMap object_map_;
  scenes::LightingSpec lighting_;
  Eigen::AlignedBox3d bounds_;
};

// Draws the colour multipliers of a Variation: three factors in [1 - jitter, 1 + jitter] from
// its seed, computed from raw generator bits so they are the same on every platform.
Eigen::Vector3f ColourScaleOf(const scenes::Variation& variation);

// The file used for texture variant `variant` (>= 1) of `texture`: `name.png` -> `name_vN.png`.
std::filesystem::path TextureVariantPath(const std::filesystem::path& texture, int variant);

}  // namespace semloc::sim
