#include "core/object_map.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <set>
#include <sstream>

#include "core/error.h"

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
  if (!class_extents.empty() && class_extents.size() != class_names.size()) {
    out << "ObjectMap.class_extents: " << class_extents.size()
        << " entries: must be empty or one per class (" << class_names.size() << ")\n";
  }
  for (size_t k = 0; k < class_extents.size(); ++k) {
    const VerticalExtent& e = class_extents[k];
    if (!std::isfinite(e.bottom_m) || !std::isfinite(e.top_m) || e.top_m < e.bottom_m) {
      out << "ObjectMap.class_extents[" << k << "] = [" << e.bottom_m << ", " << e.top_m
          << "]: must be finite with top_m >= bottom_m (metres)\n";
    }
  }
  return out.str();
}

std::map<std::string, ClassHeightRange> ObjectMap::ClassHeights() const {
  if (class_extents.size() != class_names.size()) {
    throw InputError(Problem{.key = "ObjectMap.class_extents",
                             .value = std::to_string(class_extents.size()) + " entries",
                             .expected = "expected one per class of the map (" +
                                         std::to_string(class_names.size()) +
                                         "): class heights need the classes' shapes"});
  }
  std::map<std::string, ClassHeightRange> heights;
  for (size_t c = 0; c < class_names.size(); ++c) {
    const double middle = 0.5 * (class_extents[c].bottom_m + class_extents[c].top_m);
    bool any = false;
    ClassHeightRange range;
    for (const Landmark& l : landmarks) {
      if (l.class_id != static_cast<int>(c) + 1) continue;
      const double z = l.xyz_world.z() + middle;
      range.min_centre_m = any ? std::min(range.min_centre_m, z) : z;
      range.max_centre_m = any ? std::max(range.max_centre_m, z) : z;
      any = true;
    }
    if (any) heights[class_names[c]] = range;
  }
  return heights;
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
