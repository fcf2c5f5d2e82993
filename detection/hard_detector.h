#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/bearing_heatmap.h"

namespace semloc::detection {

// Options for the hard detector (seed 000 Fig. 8: a threshold on the soft heatmap and
// non-maximum suppression, the baseline that soft detection is compared against).
struct HardDetectorOptions {
  double default_threshold = 0.5;            // on the soft 1D heatmap, [0, 1].
  std::map<std::string, double> thresholds;  // per class name; overrides the default.
  double nms_radius = 0.08726646259971647;   // radians (5 deg) suppressed around a detection.
  double detection_half_width = 0.03490658503988659;  // radians (2 deg) of each binary peak.

  std::string Validate() const;
};

struct HardDetection {
  int class_id = 0;
  std::string class_name;
  double bearing = 0.0;  // radians, robot frame, bin centre of the maximum.
  double score = 0.0;    // soft heatmap value there.
};

struct HardResult {
  std::vector<HardDetection> detections;  // all classes, strongest first within a class.
  // One binary heatmap per input heatmap: 1 within detection_half_width of a detection, else 0.
  std::vector<BearingHeatmap> heatmaps;
};

// Thresholds each soft heatmap (`class_names[i]` names `soft[i]`) and keeps greedy
// non-maximum-suppressed maxima. Throws InputError for invalid options or mismatched sizes.
HardResult DetectHard(const std::vector<BearingHeatmap>& soft,
                      const std::vector<std::string>& class_names,
                      const HardDetectorOptions& options);

}  // namespace semloc::detection
