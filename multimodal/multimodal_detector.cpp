#include "multimodal/multimodal_detector.h"

#include <algorithm>
#include <cmath>

namespace semloc::multimodal {
namespace {

// The f^3d indices of each partial set (Features3d's order).
std::vector<int> Indices(FeatureSet set) {
  switch (set) {
    case FeatureSet::kImageOnly:
      return {};
    case FeatureSet::kHeight:
      return {0, 1};
    case FeatureSet::kDistance:
      return {2, 3};
    case FeatureSet::kSurfaceVariation:
      return {4, 5, 6, 7, 8, 9, 10};
    case FeatureSet::kObjectDimensions:
      return {11, 12, 13, 14, 15, 16};
    case FeatureSet::kLaserOnly:
    case FeatureSet::kMultimodal:
      break;
  }
  std::vector<int> all(kNumFeatures3d);
  for (int i = 0; i < kNumFeatures3d; ++i) all[i] = i;
  return all;
}

}  // namespace

const std::vector<std::pair<FeatureSet, std::string>>& FeatureSets() {
  static const std::vector<std::pair<FeatureSet, std::string>> sets = {
      {FeatureSet::kImageOnly, "image_only"},
      {FeatureSet::kHeight, "height"},
      {FeatureSet::kDistance, "distance"},
      {FeatureSet::kSurfaceVariation, "surface_variation"},
      {FeatureSet::kObjectDimensions, "object_dimensions"},
      {FeatureSet::kLaserOnly, "laser_only"},
      {FeatureSet::kMultimodal, "multimodal"}};
  return sets;
}

Eigen::VectorXd FeatureVector(FeatureSet set, double f2d, const Features3d& f3d) {
  const std::vector<int> indices = Indices(set);
  const bool with_2d = set != FeatureSet::kLaserOnly;
  Eigen::VectorXd v(static_cast<Eigen::Index>(indices.size()) + (with_2d ? 1 : 0));
  Eigen::Index k = 0;
  if (with_2d) v[k++] = f2d;
  for (int i : indices) v[k++] = f3d.values[i];
  return v;
}

std::vector<MultimodalExample> BuildTrainingSet(
    const std::vector<TrainingImage>& images, const Features3dOptions& features,
    const std::function<double(int, const PixelBox&)>& score_box, double min_probability,
    double max_overlap) {
  const double min_log_odds = std::log(min_probability / (1.0 - min_probability));
  std::vector<MultimodalExample> examples;
  for (size_t i = 0; i < images.size(); ++i) {
    const TrainingImage& image = images[i];
    std::vector<Detection> candidates;
    for (const Detection& d : image.detections) {
      if (d.score > min_log_odds) candidates.push_back(d);
    }
    candidates = NonMaximumSuppression(std::move(candidates), max_overlap);
    std::vector<bool> found(image.labelled.size(), false);
    for (const Detection& d : candidates) {
      MultimodalExample e{.image = static_cast<int>(i), .box = d.box, .f2d = d.score};
      e.f3d = ComputeFeatures3d(*image.scene, d.box, image.T_floor_camera, features);
      for (size_t t = 0; t < image.labelled.size(); ++t) {
        if (Overlap(d.box, image.labelled[t]) > 0.5) {
          e.label = 1;
          found[t] = true;
        }
      }
      examples.push_back(e);
    }
    for (size_t t = 0; t < image.labelled.size(); ++t) {
      if (found[t]) continue;
      MultimodalExample e{.image = static_cast<int>(i),
                          .box = image.labelled[t],
                          .f2d = score_box(static_cast<int>(i), image.labelled[t]),
                          .label = 1,
                          .added = true};
      e.f3d = ComputeFeatures3d(*image.scene, e.box, image.T_floor_camera, features);
      examples.push_back(e);
    }
  }
  return examples;
}

double MultimodalModel::Probability(double f2d, const Features3d& f3d) const {
  return logistic.Probability(FeatureVector(set, f2d, f3d));
}

MultimodalModel FitMultimodal(FeatureSet set, const std::vector<MultimodalExample>& examples,
                              const std::vector<int>& fold,
                              const std::vector<double>& l2_candidates) {
  const Eigen::Index d = FeatureVector(set, 0.0, Features3d{}).size();
  Eigen::MatrixXd x(static_cast<Eigen::Index>(examples.size()), d);
  std::vector<int> labels;
  for (size_t i = 0; i < examples.size(); ++i) {
    x.row(static_cast<Eigen::Index>(i)) =
        FeatureVector(set, examples[i].f2d, examples[i].f3d).transpose();
    labels.push_back(examples[i].label);
  }
  LogisticOptions options;
  options.l2 = ChooseL2ByCrossValidation(x, labels, fold, l2_candidates, options);
  return {set, FitLogistic(x, labels, options)};
}

}  // namespace semloc::multimodal
