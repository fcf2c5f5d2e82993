#pragma once

#include <limits>
#include <vector>

namespace semloc {

// One detection reduced to what bearing-only localization uses: "an object of class
// `class_id` lies at `bearing`" (hard detections, recognizer output, peaks of a soft heatmap,
// an oracle). Produced by detection or the harness, consumed by localization.
struct LabelledBearing {
  int class_id = 0;         // 1-based, as in ObjectMap.
  double bearing = 0.0;     // radians, robot frame, counter-clockwise from x_R, [-pi, pi).
  double confidence = 1.0;  // [0, 1]; 1 for a hard detection.
  // Horizontal range to the object if the detector estimates one (the recognizer does, from
  // the model's scale), metres; NaN if not.
  double range_m = std::numeric_limits<double>::quiet_NaN();
};

using LabelledBearings = std::vector<LabelledBearing>;

}  // namespace semloc
