#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace semloc {

// One landmark of the map: a class instance at a known place in the world frame W.
struct Landmark {
  int instance_id = 0;  // >= 1, unique in the map; 0 is reserved for "not a landmark".
  int class_id = 0;     // 1-based index into ObjectMap::class_names.
  Eigen::Vector3d xyz_world = Eigen::Vector3d::Zero();  // metres; where the mesh origin sits.
  double yaw = 0.0;                                     // radians about z.
};

// How far the objects of a class reach below and above their map position (the mesh origin),
// metres, bottom_m <= top_m: the lowest and highest point of the class's mesh (after its scale).
// What occlusion-aware visibility and detectors' elevation bands need to know of a class's shape.
struct VerticalExtent {
  double bottom_m = 0.0;
  double top_m = 0.0;
};

// Heights above the floor at which the centres of a class's objects are found, metres,
// min_centre_m <= max_centre_m (e.g. "clocks hang 5-6 m up"): no positions, only heights.
struct ClassHeightRange {
  double min_centre_m = 0.0;
  double max_centre_m = 0.0;
};

// The object map used by localization: landmark classes and instances.
// Invariants (checked by Validate): class names unique and non-empty; every landmark's
// class_id in [1, class_names.size()]; instance ids >= 1 and unique; positions finite;
// class_extents empty or one finite extent per class.
struct ObjectMap {
  std::vector<std::string> class_names;  // class id k is class_names[k - 1].
  std::vector<Landmark> landmarks;
  // Per class (index class_id - 1), from the class meshes; empty when the shapes are unknown.
  std::vector<VerticalExtent> class_extents;

  std::string Validate() const;
  // Per class with at least one instance: the range of its instances' z plus the middle of the
  // class's extent. Throws InputError if class_extents is empty.
  std::map<std::string, ClassHeightRange> ClassHeights() const;
  // 1-based class id of `name`, or nullopt.
  std::optional<int> ClassId(const std::string& name) const;
  const std::string& ClassName(int class_id) const;  // class_id must be valid.
  // Landmark with `instance_id`, or nullptr.
  const Landmark* FindInstance(int instance_id) const;
  // Landmarks of one class, in map order.
  std::vector<const Landmark*> OfClass(int class_id) const;
};

}  // namespace semloc
