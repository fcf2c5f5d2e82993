#include "multimodal/multimodal_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace semloc::multimodal {
namespace {

// Objects on desks (0.75 m up) and look-alikes on the floor that the image cannot tell apart:
// f^2d is drawn from one distribution for both, height tells them apart.
std::vector<MultimodalExample> DeskAndFloor(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> f2d(1.0, 1.0), height_noise(0.0, 0.05);
  std::vector<MultimodalExample> examples;
  for (int i = 0; i < n; ++i) {
    MultimodalExample e;
    e.image = i;
    e.label = i % 3 == 0 ? 1 : 0;
    e.f2d = f2d(rng);
    e.f3d.valid = true;
    const double h = (e.label == 1 ? 0.75 : 0.05) + height_noise(rng);
    e.f3d.values[0] = h;
    e.f3d.values[1] = h * h;
    e.f3d.values[2] = 2.0;
    e.f3d.values[3] = 4.0;
    examples.push_back(e);
  }
  return examples;
}

double MaxF1(const MultimodalModel& model, const std::vector<MultimodalExample>& examples) {
  std::vector<Detection> detections;
  std::vector<LabelledBox> truth;
  for (const MultimodalExample& e : examples) {
    detections.push_back({e.image, {0, 0, 9, 9}, model.Probability(e.f2d, e.f3d)});
    if (e.label == 1) truth.push_back({e.image, {0, 0, 9, 9}});
  }
  return PrecisionRecall(detections, truth).max_f1;
}

TEST(FeatureVector, HoldsTheFeaturesOfEachSetInFigureNinesOrder) {
  Features3d f3d;
  for (int i = 0; i < kNumFeatures3d; ++i) f3d.values[i] = 10 + i;
  EXPECT_EQ(FeatureVector(FeatureSet::kImageOnly, 2.5, f3d).size(), 1);
  EXPECT_EQ(FeatureVector(FeatureSet::kHeight, 2.5, f3d), Eigen::Vector3d(2.5, 10, 11));
  EXPECT_EQ(FeatureVector(FeatureSet::kDistance, 2.5, f3d), Eigen::Vector3d(2.5, 12, 13));
  EXPECT_EQ(FeatureVector(FeatureSet::kSurfaceVariation, 2.5, f3d).size(), 8);
  EXPECT_EQ(FeatureVector(FeatureSet::kObjectDimensions, 2.5, f3d)[1], 21.0);
  EXPECT_EQ(FeatureVector(FeatureSet::kLaserOnly, 2.5, f3d).size(), 17);
  EXPECT_EQ(FeatureVector(FeatureSet::kMultimodal, 2.5, f3d).size(), 18);
  EXPECT_EQ(FeatureSets().size(), 7u);
  EXPECT_EQ(FeatureSets()[3].second, "surface_variation");
}

TEST(FitMultimodal, HeightSeparatesDeskObjectsFromFloorLookAlikes) {
  const std::vector<MultimodalExample> train = DeskAndFloor(600, 1), test = DeskAndFloor(600, 2);
  std::vector<int> fold;
  for (size_t i = 0; i < train.size(); ++i) fold.push_back(static_cast<int>(i % 4));
  const std::vector<double> l2 = {1e-3, 0.1, 10.0};
  const double image_only = MaxF1(FitMultimodal(FeatureSet::kImageOnly, train, fold, l2), test);
  const double height = MaxF1(FitMultimodal(FeatureSet::kHeight, train, fold, l2), test);
  const double all = MaxF1(FitMultimodal(FeatureSet::kMultimodal, train, fold, l2), test);
  EXPECT_LT(image_only, 0.6);  // a third are objects: chance F1 is 0.5.
  EXPECT_GT(height, 0.95);
  EXPECT_GT(all, 0.95);
}

TEST(BuildTrainingSet, LabelsDetectionsAndAddsMissedBoxes) {
  // A 40 x 40 wall 2 m ahead, points and normals everywhere.
  SceneRepresentation scene;
  scene.rgb = ImageRgb8(40, 40, 3);
  scene.points_m = ImageF32(40, 40, 3);
  scene.normals = ImageF32(40, 40, 3);
  for (int v = 0; v < 40; ++v) {
    for (int u = 0; u < 40; ++u) {
      scene.points_m.at(u, v, 0) = 0.01f * (u - 20);
      scene.points_m.at(u, v, 1) = 0.01f * (v - 20);
      scene.points_m.at(u, v, 2) = 2.0f;
      scene.normals.at(u, v, 2) = -1.0f;
    }
  }
  TrainingImage image;
  image.scene = &scene;
  image.labelled = {{0, 0, 9, 9}, {25, 25, 34, 34}};
  image.detections = {{0, {0, 0, 9, 9}, 2.0},        // a hit on the first object.
                      {0, {1, 0, 10, 9}, 1.5},       // its duplicate, suppressed.
                      {0, {15, 0, 24, 9}, 0.5},      // a false positive.
                      {0, {20, 20, 29, 29}, -9.0}};  // p < 0.001: dropped.
  const std::vector<MultimodalExample> examples =
      BuildTrainingSet({image}, Features3dOptions{}, [](int, const PixelBox&) { return -1.25; });
  ASSERT_EQ(examples.size(), 3u);
  EXPECT_EQ(examples[0].label, 1);
  EXPECT_EQ(examples[0].f2d, 2.0);
  EXPECT_EQ(examples[1].label, 0);
  // The second object no detection found, scored by the image-only detector on its box.
  EXPECT_EQ(examples[2].label, 1);
  EXPECT_EQ(examples[2].f2d, -1.25);
  EXPECT_EQ(examples[2].box.u0, 25);
  EXPECT_TRUE(examples[2].f3d.valid);
  EXPECT_NEAR(examples[2].f3d.values[2], 2.0, 1e-5);  // identity floor frame: z is depth.
}

}  // namespace
}  // namespace semloc::multimodal
