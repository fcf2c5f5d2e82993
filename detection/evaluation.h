#pragma once

#include <string>
#include <vector>

#include "core/bearing_heatmap.h"
#include "detection/hard_detector.h"

namespace semloc::detection {

// How 1D heatmaps are scored against ground truth (`semloc detect-eval`, docs/detection.md).
struct HeatmapEvalOptions {
  double tolerance = 0.05235987755982988;    // radians (3 deg): a peak or bin "at" a landmark.
  double peak_window = 0.05235987755982988;  // radians (3 deg): a peak is the maximum within it.
  // A peak must also lie in the top (1 - peak_min_relative) of the heatmap's range
  // (min + peak_min_relative * (max - min)), so the ripple of a soft heatmap's high floor does not
  // count as peaks (the evaluation's choice; seed 000 defines no peaks).
  double peak_min_relative = 0.5;
  double peak_min_value = 1e-6;  // and this absolute value (a flat zero heatmap has no peaks).

  std::string Validate() const;
};

// One landmark of the evaluated class seen from one panorama.
struct LandmarkTruth {
  double bearing = 0.0;  // radians, robot frame.
  // Counts for recall and as an AUC positive (detect-eval: within 20 m and at least half visible).
  // Visible landmarks that are not eligible are neither positives nor false peaks.
  bool eligible = false;
};

// Bins that are peaks: the largest value within +-peak_window (across the seam; the first bin of
// a plateau), at least peak_min_value and min + peak_min_relative * (max - min) of the map.
std::vector<int> FindPeaks(const BearingHeatmap& heatmap, const HeatmapEvalOptions& options);

// Area under the ROC curve of `scores` against `labels` (Mann-Whitney, ties count half); 0.5
// if either class is empty.
double AreaUnderRoc(const std::vector<double>& scores, const std::vector<bool>& labels);

struct ClassEvalResult {
  int n_landmarks = 0;  // eligible landmark sightings over all panoramas.
  int n_found = 0;      // of those, with a peak within tolerance.
  int n_panoramas = 0;
  int n_false_peaks = 0;  // peaks with no visible landmark of the class within tolerance.
  double recall = 0.0;
  double auc = 0.5;
  double false_peaks_per_panorama = 0.0;
};

// Accumulates one class's scores over panoramas.
class ClassEvaluator {
 public:
  explicit ClassEvaluator(const HeatmapEvalOptions& options = {});
  // `truths`: every landmark of the class with a visible pixel in this panorama.
  void AddPanorama(const BearingHeatmap& heatmap, const std::vector<LandmarkTruth>& truths);
  ClassEvalResult Result() const;

 private:
  HeatmapEvalOptions options_;
  ClassEvalResult counts_;
  std::vector<double> scores_;
  std::vector<bool> labels_;
};

// A hard-detector threshold for one class (seed 000 Fig. 8: "chosen appropriately for each object
// category"; the paper does not say how) and how it scored on the panoramas it was chosen on.
struct ThresholdChoice {
  double threshold = 0.5;
  double f1 = 0.0;          // 2 TP / (2 TP + FP + FN); 0 when there is nothing to find or detect.
  int true_positives = 0;   // eligible landmarks with a detection within tolerance.
  int false_negatives = 0;  // eligible landmarks without one.
  int false_positives = 0;  // detections with no visible landmark of the class within tolerance.
};

// The threshold in {0, step, 2 step, ..., 1} that maximises F1 of DetectHard (`hard`'s NMS, its
// thresholds replaced) on one class's soft heatmaps, scored as ClassEvaluator scores peaks:
// `truths[i]` are the landmarks of the class visible in panorama i. F1 weighs missed landmarks and
// false detections alike, which is what the particle filter pays for either. Ties go to the lowest
// threshold (more recall). Choose it on frames the threshold will not be evaluated on. Throws
// InputError if the sizes differ, step is not in (0, 1], or the options are invalid.
ThresholdChoice ChooseHardThreshold(const std::vector<BearingHeatmap>& soft,
                                    const std::vector<std::vector<LandmarkTruth>>& truths,
                                    const HardDetectorOptions& hard,
                                    const HeatmapEvalOptions& options = {}, double step = 0.01);

}  // namespace semloc::detection
