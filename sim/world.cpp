#include "sim/world.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <string>

#include "core/error.h"
#include "core/image_io.h"

namespace semloc::sim {
namespace {

namespace fs = std::filesystem;

// Re-raises a mesh problem with the scene entry that named the mesh, so the user sees both.
[[noreturn]] void ThrowForEntry(const scenes::SourceLocation& source, const std::string& key,
                                const std::string& value, const std::string& what) {
  throw InputError(Problem{
      .file = source.file, .line = source.line, .key = key, .value = value, .expected = what});
}

std::shared_ptr<const scenes::MeshAsset> LoadMesh(scenes::MeshCache& cache,
                                                  const scenes::MeshRef& ref,
                                                  const scenes::SourceLocation& source,
                                                  const std::string& key) {
  try {
    return cache.Get(ref);
  } catch (const InputError& error) {
    ThrowForEntry(source, key, ref.path.string(), error.what());
  }
}

// Loads texture-variant files once per path for the whole world.
class VariantTextures {
 public:
  std::shared_ptr<const ImageRgb8> Get(const fs::path& path) {
    if (auto it = cache_.find(path); it != cache_.end()) return it->second;
    auto image = std::make_shared<const ImageRgb8>(ReadRgbPng(path));
    cache_[path] = image;
    return image;
  }

 private:
  std::map<fs::path, std::shared_ptr<const ImageRgb8>> cache_;
};

}  // namespace

Eigen::Vector3f ColourScaleOf(const scenes::Variation& variation) {
  if (!(variation.color_jitter > 0.0)) return Eigen::Vector3f::Ones();
  // std::uniform_real_distribution differs between standard libraries; 53 raw bits do not.
  std::mt19937_64 generator(variation.seed);
  Eigen::Vector3f scale;
  for (int c = 0; c < 3; ++c) {
    const double unit = static_cast<double>(generator() >> 11) * 0x1.0p-53;  // [0, 1).
    scale[c] = static_cast<float>(1.0 + variation.color_jitter * (2.0 * unit - 1.0));
  }
  return scale;
}

fs::path TextureVariantPath(const fs::path& texture, int variant) {
  fs::path result = texture;
  result.replace_filename(texture.stem().string() + "_v" + std::to_string(variant) +
                          texture.extension().string());
  return result;
}

namespace {

// Fills the per-instance appearance and bounds of `instance` from its variation.
void ApplyVariation(const scenes::Variation& variation, const scenes::SourceLocation& source,
                    const std::string& key, VariantTextures& textures, WorldInstance& instance) {
  instance.colour_scale = ColourScaleOf(variation);
  const scenes::MeshAsset& asset = *instance.asset;
  instance.texture_overrides.assign(asset.materials.size(), nullptr);
  if (variation.texture_variant > 0) {
    bool any_texture_file = false;
    for (size_t m = 0; m < asset.materials.size(); ++m) {
      const fs::path& texture = asset.materials[m].texture_path;
      if (texture.empty()) continue;
      any_texture_file = true;
      const fs::path variant = TextureVariantPath(texture, variation.texture_variant);
      std::error_code ec;
      if (!fs::is_regular_file(variant, ec)) {
        ThrowForEntry(source, key + ".texture_variant", std::to_string(variation.texture_variant),
                      "texture variant file " + variant.string() + " (variant of " +
                          texture.string() + ") does not exist");
      }
      try {
        instance.texture_overrides[m] = textures.Get(variant);
      } catch (const InputError& error) {
        ThrowForEntry(source, key + ".texture_variant", std::to_string(variation.texture_variant),
                      error.what());
      }
    }
    if (!any_texture_file) {
      ThrowForEntry(source, key + ".texture_variant", std::to_string(variation.texture_variant),
                    "a mesh with a texture file to vary; " + asset.path.string() + " has none");
    }
  }
}

void ComputeBounds(WorldInstance& instance) {
  const Eigen::AlignedBox3f& box = instance.asset->bounds;
  instance.world_box.setEmpty();
  if (box.isEmpty()) return;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p =
        box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)).cast<double>();
    instance.world_box.extend(instance.T_world_mesh * p);
  }
  // The sphere around the transformed box centre through its farthest mesh-box corner is
  // tighter than the sphere around the world box for yawed meshes.
  instance.sphere_centre = instance.T_world_mesh * box.center().cast<double>();
  instance.sphere_radius = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p =
        instance.T_world_mesh *
        box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)).cast<double>();
    instance.sphere_radius = std::max(instance.sphere_radius, (p - instance.sphere_centre).norm());
  }
}

}  // namespace

World::World(const scenes::SceneDescription& scene)
    : object_map_(scene.MakeObjectMap()), lighting_(scene.lighting) {
  scenes::MeshCache cache;
  VariantTextures textures;
  // Boxes are generated per element; identical boxes share one asset.
  std::map<std::pair<std::array<double, 3>, std::string>, std::shared_ptr<const scenes::MeshAsset>>
      boxes;

  auto add = [&](WorldInstance instance, const scenes::Placement& placement,
                 const scenes::Variation& variation, const scenes::SourceLocation& source,
                 const std::string& key) {
    instance.T_world_mesh = scenes::PlacementTransform(placement);
    ApplyVariation(variation, source, key, textures, instance);
    ComputeBounds(instance);
    bounds_.extend(instance.world_box);
    instances_.push_back(std::move(instance));
  };

  for (size_t i = 0; i < scene.structure.size(); ++i) {
    const scenes::StructureElement& element = scene.structure[i];
    const std::string key = "structure[" + std::to_string(i) + "]";
    WorldInstance instance;
    instance.kind = InstanceKind::kStructure;
    if (element.mesh) {
      instance.asset = LoadMesh(cache, *element.mesh, element.source, key + ".mesh");
    } else if (element.box_size) {
      const std::array<double, 3> size = {element.box_size->x(), element.box_size->y(),
                                          element.box_size->z()};
      auto& asset = boxes[{size, element.material}];
      if (!asset) {
        try {
          asset = std::make_shared<const scenes::MeshAsset>(
              scenes::MakeBoxAsset(*element.box_size, element.material));
        } catch (const InputError& error) {
          ThrowForEntry(element.source, key + ".material", element.material, error.what());
        }
      }
      instance.asset = asset;
    } else {
      ThrowForEntry(element.source, key, "", "a mesh or a box");
    }
    add(std::move(instance), element.placement, element.variation, element.source, key);
  }

  std::vector<std::shared_ptr<const scenes::MeshAsset>> class_assets;
  for (const scenes::LandmarkClass& landmark_class : scene.classes) {
    class_assets.push_back(LoadMesh(cache, landmark_class.mesh, landmark_class.source,
                                    "classes." + landmark_class.name + ".mesh"));
  }
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const scenes::ObjectInstance& object = scene.objects[i];
    const std::string key = "objects[" + std::to_string(i) + "]";
    if (object.class_id < 1 || object.class_id > static_cast<int>(class_assets.size())) {
      ThrowForEntry(object.source, key + ".class", object.class_name, "a class of `classes`");
    }
    // Panoramas store ids as 16-bit images.
    if (object.instance_id < 1 || object.instance_id > 65535) {
      ThrowForEntry(object.source, key, std::to_string(object.instance_id),
                    "an instance id in [1, 65535] (panoramas store 16-bit ids)");
    }
    WorldInstance instance;
    instance.kind = InstanceKind::kLandmark;
    instance.asset = class_assets[object.class_id - 1];
    instance.class_id = object.class_id;
    instance.instance_id = object.instance_id;
    add(std::move(instance), object.placement, object.variation, object.source, key);
  }

  for (size_t i = 0; i < scene.distractors.size(); ++i) {
    const scenes::Distractor& distractor = scene.distractors[i];
    const std::string key = "distractors[" + std::to_string(i) + "]";
    WorldInstance instance;
    instance.kind = InstanceKind::kDistractor;
    instance.asset = LoadMesh(cache, distractor.mesh, distractor.source, key + ".mesh");
    add(std::move(instance), distractor.placement, distractor.variation, distractor.source, key);
  }
}

int World::LandmarkIndex(int instance_id) const {
  for (size_t i = 0; i < instances_.size(); ++i) {
    if (instances_[i].kind == InstanceKind::kLandmark && instances_[i].instance_id == instance_id) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace semloc::sim
