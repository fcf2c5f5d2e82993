#pragma once

#include <Eigen/Core>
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

// The object map used by localization: landmark classes and instances.
// Invariants (checked by Validate): class names unique and non-empty; every landmark's
// class_id in [1, class_names.size()]; instance ids >= 1 and unique; positions finite.
struct ObjectMap {
  std::vector<std::string> class_names;  // class id k is class_names[k - 1].
  std::vector<Landmark> landmarks;

  std::string Validate() const;
  // 1-based class id of `name`, or nullopt.
  std::optional<int> ClassId(const std::string& name) const;
  const std::string& ClassName(int class_id) const;  // class_id must be valid.
  // Landmark with `instance_id`, or nullptr.
  const Landmark* FindInstance(int instance_id) const;
  // Landmarks of one class, in map order.
  std::vector<const Landmark*> OfClass(int class_id) const;
};

}  // namespace semloc
