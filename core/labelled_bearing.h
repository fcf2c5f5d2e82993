#pragma once

#include <vector>

namespace semloc {

// One detection reduced to what bearing-only localization uses: "an object of class
// `class_id` lies at `bearing`" (hard detections, recognizer output, peaks of a soft heatmap,
// an oracle). Produced by detection or the harness, consumed by localization.
struct LabelledBearing {
  int class_id = 0;         // 1-based, as in ObjectMap.
  double bearing = 0.0;     // radians, robot frame, counter-clockwise from x_R, [-pi, pi).
  double confidence = 1.0;  // [0, 1]; 1 for a hard detection.
};

using LabelledBearings = std::vector<LabelledBearing>;

}  // namespace semloc
