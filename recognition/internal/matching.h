#pragma once

#include <optional>
#include <vector>

#include "recognition/local_features.h"

namespace semloc::recognition::internal {

// A scene part that looks like a model part of a CFCM.
struct Correspondence {
  int cfcm = 0;
  int model = 0;  // index into the CFCM's parts.
  int scene = 0;  // index into the scene's features.
};

// The similarity transform scene = s * R(angle) * model + t (pixels, radians).
struct Similarity {
  double scale = 1.0;
  double angle = 0.0;
  double tx = 0.0;
  double ty = 0.0;
  void Apply(double x, double y, double& out_x, double& out_y) const;
};

// Generalized Hough transform over (CFCM, scale, orientation, centre position), seed 001 sec.
// 4.3: 11 scale bins and 8 orientation bins as the paper gives; the centre position bins (a
// quarter of the model's extent at the bin's scale, as Lowe 2004) separate instances of one
// class in a panorama (semloc's addition). Each correspondence votes in the two nearest bins of
// every dimension.
struct HoughOptions {
  int scale_bins = 11;       // half-octave bins centred on scale 1.
  int orientation_bins = 8;  // 45 degrees each.
  double location_bin_fraction = 0.25;
  int min_votes = 5;  // the acceptance threshold on a bin's count.
};

// A bin's correspondences, all of one CFCM, most votes first.
struct Hypothesis {
  int cfcm = 0;
  std::vector<Correspondence> matches;
};

// Per-CFCM geometry the votes need: the object's centre and extent (pixels) in the model frame.
struct ModelFrame {
  double centre_x = 0.0;
  double centre_y = 0.0;
  double extent = 1.0;  // > 0.
};

// Bins with at least min_votes distinct scene parts, sorted by count (then by CFCM and bin, so
// the order is deterministic). `model_poses[c]` are CFCM c's part poses.
std::vector<Hypothesis> HoughVote(const std::vector<Correspondence>& correspondences,
                                  const std::vector<std::vector<PartPose>>& model_poses,
                                  const std::vector<ModelFrame>& frames,
                                  const std::vector<PartPose>& scene, const HoughOptions& options);

// A similarity fitted to matched points by RANSAC (OpenCV's estimateAffinePartial2D with its own
// fixed-seed generator) and refined on the inliers; nullopt if fewer than `min_inliers` pairs
// lie within `threshold_px`. `inliers` lists the indices of the pairs that do.
struct VerifiedSimilarity {
  Similarity transform;
  std::vector<int> inliers;
  double mean_residual_px = 0.0;  // over the inliers.
};
std::optional<VerifiedSimilarity> FitSimilarity(const std::vector<PartPose>& model,
                                                const std::vector<PartPose>& scene,
                                                double threshold_px, int min_inliers);

}  // namespace semloc::recognition::internal
