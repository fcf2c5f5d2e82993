#include "core/object_map.h"

#include <cassert>
#include <cmath>
#include <set>
#include <sstream>

namespace semloc {

std::string ObjectMap::Validate() const {
  std::ostringstream out;
  std::set<std::string> names;
  for (size_t k = 0; k < class_names.size(); ++k) {
    if (class_names[k].empty()) out << "ObjectMap.class_names[" << k << "] is empty\n";
    if (!names.insert(class_names[k]).second) {
      out << "ObjectMap.class_names[" << k << "] = " << class_names[k] << ": duplicate\n";
    }
  }
  std::set<int> ids;
  for (size_t i = 0; i < landmarks.size(); ++i) {
    const Landmark& l = landmarks[i];
    if (l.class_id < 1 || l.class_id > static_cast<int>(class_names.size())) {
      out << "ObjectMap.landmarks[" << i << "].class_id = " << l.class_id << ": must be in [1, "
          << class_names.size() << "]\n";
    }
    if (l.instance_id < 1) {
      out << "ObjectMap.landmarks[" << i << "].instance_id = " << l.instance_id
          << ": must be >= 1\n";
    } else if (!ids.insert(l.instance_id).second) {
      out << "ObjectMap.landmarks[" << i << "].instance_id = " << l.instance_id << ": duplicate\n";
    }
    if (!l.xyz_world.allFinite() || !std::isfinite(l.yaw)) {
      out << "ObjectMap.landmarks[" << i << "]: position and yaw must be finite\n";
    }
  }
  return out.str();
}

std::optional<int> ObjectMap::ClassId(const std::string& name) const {
  for (size_t k = 0; k < class_names.size(); ++k) {
    if (class_names[k] == name) return static_cast<int>(k) + 1;
  }
  return std::nullopt;
}

const std::string& ObjectMap::ClassName(int class_id) const {
  assert(class_id >= 1 && class_id <= static_cast<int>(class_names.size()));
  return class_names[class_id - 1];
}

const Landmark* ObjectMap::FindInstance(int instance_id) const {
  for (const Landmark& l : landmarks) {
    if (l.instance_id == instance_id) return &l;
  }
  return nullptr;
}

std::vector<const Landmark*> ObjectMap::OfClass(int class_id) const {
  std::vector<const Landmark*> result;
  for (const Landmark& l : landmarks) {
    if (l.class_id == class_id) result.push_back(&l);
  }
  return result;
}

}  // namespace semloc
