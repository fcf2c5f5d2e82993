#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/panorama_camera.h"
#include "recognition/object_database.h"

namespace semloc::recognition {

// Seed 001 sec. 4.3's hypothesis-and-test recognition. The bin counts are the paper's; the
// thresholds are semloc's choices (docs/recognition.md).
struct RecognizerOptions {
  double max_word_distance = 0.75;  // L2 between unit descriptors: farther parts vote nothing.
  int min_votes = 5;                // a Hough bin's acceptance threshold (distinct parts).
  int min_inliers = 6;              // similarity verification's.
  double inlier_threshold_px = 4.0;
  // A recognized object's scale against its CFCM must lie in [1/max_scale, max_scale].
  double max_scale = 4.0;
  // The panorama's camera is upright on a flat floor (semloc's prior; the paper has none), so a
  // true match neither rotates its CFCM by more than max_tilt (radians) nor moves the CFCM's
  // horizon row off the panorama's horizon by more than max_horizon_error_px plus
  // horizon_error_fraction of the object centre's distance from that row (a scale error moves
  // the horizon in proportion). CFCMs learned without a horizon skip the second check.
  double max_tilt = 0.3490658503988659;  // 20 degrees.
  double max_horizon_error_px = 8.0;
  double horizon_error_fraction = 0.2;
  // Two recognitions of one class closer than this (radians) are one object (the better kept).
  double min_separation = 0.05;
  // Columns of the panorama's left edge repeated past its right edge, so an object across the
  // seam is seen whole; a fraction of the width.
  double seam_margin = 0.125;
  int flann_checks = 64;  // FLANN kd-tree leaves searched per query.

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// One recognized object in a panorama.
struct Recognition {
  int class_id = 0;
  int cfcm = 0;           // index into the database's cfcms.
  double centre_x = 0.0;  // panorama column coordinate of the object's centre, [0, width).
  double centre_y = 0.0;
  double bearing = 0.0;  // radians, robot frame, from centre_x by the camera model.
  double scale = 1.0;    // of the CFCM in the panorama.
  double tilt = 0.0;     // rotation of the CFCM in the panorama, radians.
  // Panorama row of the CFCM's horizon minus the camera's horizon row; NaN if not learned.
  double horizon_error_px = 0.0;
  // Horizontal range of the object from its scale (Cfcm::range_m / scale), metres; NaN if the
  // CFCM has no range.
  double range_m = 0.0;
  int num_inliers = 0;
  double confidence = 0.0;  // [0, 1]: num_inliers / (num_inliers + min_inliers).
  // Inclusive pixel box of the CFCM's parts in the panorama; u1 < u0 across the seam.
  std::array<int, 4> box = {-1, -1, -1, -1};
};

// Recognizes the database's objects in panoramas: nearest library words (FLANN kd-trees,
// seeded so a run is reproducible), generalized Hough voting, similarity verification, one
// report per object. Holds the search index; Recognize is const and thread-compatible.
class Recognizer {
 public:
  // Throws InputError listing every violation of options.Validate(), or if the database is
  // empty or invalid.
  Recognizer(ObjectDatabase database, std::unique_ptr<FeatureExtractor> extractor,
             const RecognizerOptions& options = {});
  ~Recognizer();
  Recognizer(Recognizer&&) noexcept;
  Recognizer& operator=(Recognizer&&) noexcept;

  // Every object found, strongest first. Throws InputError if `rgb` is not `camera.width` x
  // `camera.height` RGB.
  std::vector<Recognition> Recognize(const ImageRgb8& rgb, const PanoramaCamera& camera) const;

  const ObjectDatabase& database() const;
  const FeatureExtractor& extractor() const;
  const RecognizerOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace semloc::recognition
