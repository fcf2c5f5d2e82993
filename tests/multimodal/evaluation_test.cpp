#include "multimodal/evaluation.h"

#include <gtest/gtest.h>

namespace semloc::multimodal {
namespace {

TEST(Overlap, IsIntersectionOverUnionOfInclusiveBoxes) {
  // 10 x 10 boxes shifted by 5 px: 50 shared pixels of 150.
  EXPECT_NEAR(Overlap({0, 0, 9, 9}, {5, 0, 14, 9}), 50.0 / 150.0, 1e-12);
  EXPECT_EQ(Overlap({0, 0, 9, 9}, {0, 0, 9, 9}), 1.0);
  EXPECT_EQ(Overlap({0, 0, 9, 9}, {20, 20, 29, 29}), 0.0);
  EXPECT_EQ(Overlap({0, 0, -1, 9}, {0, 0, 9, 9}), 0.0);
}

TEST(NonMaximumSuppression, KeepsTheBestOfOverlappingBoxesPerImage) {
  const std::vector<Detection> kept = NonMaximumSuppression({{0, {0, 0, 9, 9}, 0.5},
                                                             {0, {1, 0, 10, 9}, 0.9},
                                                             {1, {1, 0, 10, 9}, 0.3},
                                                             {0, {30, 30, 39, 39}, 0.1}},
                                                            0.5);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0].score, 0.9);
  EXPECT_EQ(kept[1].image, 1);  // another image's box is never suppressed.
  EXPECT_EQ(kept[2].score, 0.1);
}

TEST(PrecisionRecall, FollowsAHandBuiltRankingAndItsMaxF1) {
  // Three objects in two images; ranked detections: hit, miss, hit, duplicate of the first
  // object (a false positive), hit.
  const std::vector<LabelledBox> truth = {
      {0, {0, 0, 9, 9}}, {0, {50, 50, 59, 59}}, {1, {0, 0, 9, 9}}};
  const std::vector<Detection> detections = {{0, {0, 0, 9, 9}, 0.9},
                                             {1, {30, 30, 39, 39}, 0.8},
                                             {0, {50, 50, 59, 58}, 0.7},
                                             {0, {0, 0, 9, 8}, 0.6},
                                             {1, {1, 0, 9, 9}, 0.5}};
  const PrCurve curve = PrecisionRecall(detections, truth);
  ASSERT_EQ(curve.points.size(), 5u);
  const double precision[5] = {1.0, 0.5, 2.0 / 3, 0.5, 0.6};
  const double recall[5] = {1.0 / 3, 1.0 / 3, 2.0 / 3, 2.0 / 3, 1.0};
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(curve.points[k].precision, precision[k], 1e-12) << k;
    EXPECT_NEAR(curve.points[k].recall, recall[k], 1e-12) << k;
  }
  // F1 at the last point: 2 * 0.6 * 1 / 1.6 = 0.75; at the third: 2/3.
  EXPECT_NEAR(curve.max_f1, 0.75, 1e-12);
  EXPECT_EQ(curve.labelled, 3);
}

TEST(PrecisionRecall, LeavesOutDetectionsOfIgnoredObjects) {
  // One object sought, one too small to seek: a detection on the small one is neither found
  // nor a false alarm; one elsewhere is a false alarm.
  const std::vector<LabelledBox> truth = {{0, {0, 0, 9, 9}}};
  const std::vector<LabelledBox> ignored = {{0, {50, 50, 57, 57}}};
  const std::vector<Detection> detections = {
      {0, {50, 50, 57, 57}, 0.9}, {0, {0, 0, 9, 9}, 0.8}, {0, {30, 30, 39, 39}, 0.7}};
  const PrCurve curve = PrecisionRecall(detections, truth, 0.5, ignored);
  ASSERT_EQ(curve.points.size(), 2u);
  EXPECT_NEAR(curve.points[0].precision, 1.0, 1e-12);
  EXPECT_NEAR(curve.points[1].precision, 0.5, 1e-12);
  EXPECT_NEAR(curve.max_f1, 1.0, 1e-12);
  EXPECT_NEAR(PrecisionRecall(detections, truth).max_f1, 2 * 0.5 / 1.5, 1e-12);
}

}  // namespace
}  // namespace semloc::multimodal
