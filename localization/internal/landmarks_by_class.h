#pragma once

#include <vector>

#include "core/object_map.h"

namespace semloc::localization::internal {

// Indices into map.landmarks grouped by class: element c lists class c + 1's instances in map
// order. The map must be valid (every class_id in [1, class_names.size()]).
inline std::vector<std::vector<int>> LandmarksByClass(const ObjectMap& map) {
  std::vector<std::vector<int>> by_class(map.class_names.size());
  for (std::size_t i = 0; i < map.landmarks.size(); ++i) {
    by_class[map.landmarks[i].class_id - 1].push_back(static_cast<int>(i));
  }
  return by_class;
}

}  // namespace semloc::localization::internal
