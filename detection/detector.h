#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/bearing_heatmap.h"
#include "core/frame.h"
#include "core/labelled_bearing.h"

namespace semloc::detection {

// An object found in the image: a class, a pixel box and a score (seed 002's detectors report
// these; bearing-only localization reads `bearing`).
struct BoxDetection {
  int class_id = 0;  // 1-based, as in ObjectMap.
  // Inclusive pixel box [u0, v0, u1, v1] of the frame's panorama; u1 < u0 when it wraps across
  // the seam (as in annotations).
  std::array<int, 4> box = {-1, -1, -1, -1};
  double score = 0.0;    // [0, 1].
  double bearing = 0.0;  // radians, robot frame, of the box's centre column.
};

// What a detector reports for one frame, in the forms localizers consume. A detector fills what
// it naturally produces; each field may be empty.
struct Observation {
  // At most one heatmap per class (any subset of the map's classes), all with the same bins,
  // values in [0, 1]: the particle filter's eq. 6 input.
  std::vector<BearingHeatmap> heatmaps;
  // Labelled bearings with confidences in [0, 1]: the grid localizer's eq. 1-3 input.
  LabelledBearings bearings;
  // Image-space detections (empty for detectors that work on bearings only).
  std::vector<BoxDetection> boxes;
};

// What of a frame a detector reads, so a frame source can skip producing the rest.
struct DetectorNeeds {
  bool rgb = false;
  bool range = false;        // panorama.range (metres).
  bool annotations = false;  // ground truth (the oracle's input).
  // Annotations' visible_fraction counted by rendering each landmark alone (costly).
  bool visible_fraction = false;
  bool laser_scans = false;
};

// Turns a frame into an observation. Implementations: SoftBearingDetector and
// HardBearingDetector (seed 000, detection/bearing_detectors.h) and OracleDetector (ground truth
// with an error model, detection/oracle_detector.h). Detect may keep state (a random generator);
// a detector serves one sequence of frames on one thread.
class Detector {
 public:
  virtual ~Detector() = default;

  // "soft", "hard", "oracle", ...: what reports and metrics.json call it.
  virtual std::string name() const = 0;
  virtual DetectorNeeds needs() const = 0;
  // Throws InputError if the frame lacks what needs() asks for or does not fit the detector
  // (a panorama of another size, an annotation of an unknown class).
  virtual Observation Detect(const Frame& frame) = 0;
};

}  // namespace semloc::detection
