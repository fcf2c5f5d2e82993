#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "core/scene_representation.h"
#include "multimodal/evaluation.h"
#include "multimodal/features_3d.h"
#include "multimodal/logistic.h"

namespace semloc::multimodal {

// The rows of seed 002's Fig. 9: which features the logistic model (eq. 12) sees.
enum class FeatureSet {
  kImageOnly,         // f^2d alone.
  kHeight,            // f^2d + height above ground (eq. 6).
  kDistance,          // f^2d + distance from robot (eq. 7).
  kSurfaceVariation,  // f^2d + surface variation and orientation (eq. 8).
  kObjectDimensions,  // f^2d + width, height, area and their squares (eq. 9-11).
  kLaserOnly,         // f^3d alone.
  kMultimodal,        // f^2d + f^3d.
};

// Every feature set in Fig. 9's order, with its name in max_f1.csv ("image_only", "height",
// "distance", "surface_variation", "object_dimensions", "laser_only", "multimodal").
const std::vector<std::pair<FeatureSet, std::string>>& FeatureSets();

// The model's input for one candidate window.
Eigen::VectorXd FeatureVector(FeatureSet set, double f2d, const Features3d& f3d);

// One candidate window of one image, with its features and label.
struct MultimodalExample {
  int image = 0;
  PixelBox box;
  double f2d = 0.0;  // the image-only detector's log-odds (eq. 4).
  Features3d f3d;
  int label = 0;  // 1 if it overlaps a labelled box of the class by > 50 % (IoU).
  // A labelled box no detection found, added as a positive (training only; not a detection).
  bool added = false;
};

// What BuildTrainingSet needs of one image.
struct TrainingImage {
  const SceneRepresentation* scene = nullptr;
  Eigen::Isometry3d T_floor_camera = Eigen::Isometry3d::Identity();
  std::vector<Detection> detections;  // the image-only detector's windows, score = f^2d.
  std::vector<PixelBox> labelled;     // the class's labelled boxes.
};

// Seed 002 sec. 4.3's training set: every detection with P^image > min_probability (after
// non-maximum suppression at max_overlap), positive if it overlaps a labelled box by more than
// 50 %; a labelled box no detection overlaps is added as a positive with f^2d =
// score_box(image, box) (the image-only detector run on that box). Deterministic.
std::vector<MultimodalExample> BuildTrainingSet(
    const std::vector<TrainingImage>& images, const Features3dOptions& features,
    const std::function<double(int, const PixelBox&)>& score_box, double min_probability = 0.001,
    double max_overlap = 0.3);

// A multi-modal detector: the logistic model over one feature set.
struct MultimodalModel {
  FeatureSet set = FeatureSet::kMultimodal;
  LogisticModel logistic;

  double Probability(double f2d, const Features3d& f3d) const;
};

// Fits the model for `set` on `examples` with l2 chosen by cross-validation over `fold` (one
// id per example, e.g. its scene) among `l2_candidates`. Throws InputError as FitLogistic and
// ChooseL2ByCrossValidation do.
MultimodalModel FitMultimodal(FeatureSet set, const std::vector<MultimodalExample>& examples,
                              const std::vector<int>& fold,
                              const std::vector<double>& l2_candidates);

}  // namespace semloc::multimodal
