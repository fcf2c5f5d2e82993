#include "recognition/local_features.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/features2d.hpp>

#include "core/angles.h"
#include "core/error.h"
#include "recognition/grif.h"
#include "recognition/internal/matching.h"
#include "tests/recognition/synthetic_objects.h"

namespace semloc::recognition {
namespace {

using ::testing::HasSubstr;

// The similarity that maps `a`'s features onto `b`'s, from ratio-tested nearest neighbours.
std::optional<internal::VerifiedSimilarity> FitBetween(const LocalFeatures& a,
                                                       const LocalFeatures& b) {
  const cv::Mat qa(a.size(), a.dim, CV_32F, const_cast<float*>(a.descriptors.data()));
  const cv::Mat qb(b.size(), b.dim, CV_32F, const_cast<float*>(b.descriptors.data()));
  std::vector<std::vector<cv::DMatch>> knn;
  cv::BFMatcher(cv::NORM_L2).knnMatch(qa, qb, knn, 2);
  std::vector<PartPose> from, to;
  for (const auto& m : knn) {
    if (m.size() == 2 && m[0].distance < 0.8f * m[1].distance) {
      from.push_back(a.poses[m[0].queryIdx]);
      to.push_back(b.poses[m[0].trainIdx]);
    }
  }
  return internal::FitSimilarity(from, to, 2.0, 8);
}

class Extractors : public ::testing::TestWithParam<ExtractorKind> {};

TEST_P(Extractors, FindTheSameFeaturesInARotatedAndScaledCopy) {
  const auto extractor = MakeExtractor(GetParam());
  const ImageRgb8 object = testing::TexturedObject(200, 200, 7);
  const ImageRgb8 moved = testing::Warped(object, 0.8, 25.0);
  const LocalFeatures a = extractor->Extract(object, nullptr);
  const LocalFeatures b = extractor->Extract(moved, nullptr);
  ASSERT_GT(a.size(), 40);
  const auto fit = FitBetween(a, b);
  ASSERT_TRUE(fit.has_value());
  EXPECT_GE(fit->inliers.size(), 20u);
  EXPECT_NEAR(fit->transform.scale, 0.8, 0.02);
  // OpenCV's rotation by +25 degrees turns the image counter-clockwise as seen: -25 in the
  // y-down frame.
  EXPECT_NEAR(RadToDeg(fit->transform.angle), -25.0, 1.0);
}

TEST_P(Extractors, KeepOnlyPartsOnTheMask) {
  const auto extractor = MakeExtractor(GetParam());
  const ImageRgb8 object = testing::TexturedObject(160, 160, 3);
  Image<std::uint8_t> left_half(160, 160, 1, 0);
  for (int v = 0; v < 160; ++v) {
    for (int u = 0; u < 80; ++u) left_half.at(u, v) = 255;
  }
  const LocalFeatures features = extractor->Extract(object, &left_half);
  ASSERT_GT(features.size(), 5);
  for (const PartPose& pose : features.poses) EXPECT_LT(pose.x, 80.0f);
}

TEST_P(Extractors, GiveUnitDescriptorsAndTheSameFeaturesTwice) {
  const auto extractor = MakeExtractor(GetParam());
  const ImageRgb8 object = testing::TexturedObject(120, 90, 11);
  const LocalFeatures a = extractor->Extract(object, nullptr);
  const LocalFeatures b = extractor->Extract(object, nullptr);
  ASSERT_GT(a.size(), 5);
  EXPECT_EQ(a.descriptors, b.descriptors);
  EXPECT_EQ(a.dim, GetParam() == ExtractorKind::kGrif ? 189 : 128);
  for (int i = 0; i < a.size(); ++i) {
    double norm = 0.0;
    for (int k = 0; k < a.dim; ++k) norm += a.descriptor(i)[k] * a.descriptor(i)[k];
    EXPECT_NEAR(std::sqrt(norm), 1.0, 1e-4);
  }
}

TEST_P(Extractors, RejectAMaskOfAnotherSize) {
  const auto extractor = MakeExtractor(GetParam());
  const ImageRgb8 object = testing::TexturedObject(64, 64, 1);
  const Image<std::uint8_t> mask(32, 64, 1, 255);
  try {
    extractor->Extract(object, &mask);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("mask is 32x64x1; expected one channel of the image's 64x64"));
  }
}

INSTANTIATE_TEST_SUITE_P(GrifAndSift, Extractors,
                         ::testing::Values(ExtractorKind::kGrif, ExtractorKind::kSift),
                         [](const auto& info) { return ToString(info.param); });

TEST(GrifOptions, ReportsEveryViolation) {
  GrifOptions options;
  options.intervals = 0;
  options.support_radius = -1.0;
  const std::string errors = options.Validate();
  EXPECT_THAT(errors, HasSubstr("GrifOptions.intervals = 0: must be in [1, 8]"));
  EXPECT_THAT(errors, HasSubstr("GrifOptions.support_radius = -1: must be > 0"));
}

TEST(ExtractorKind, ParsesItsNamesAndRejectsOthersNamingTheKey) {
  EXPECT_EQ(ParseExtractorKind("grif"), ExtractorKind::kGrif);
  EXPECT_EQ(ParseExtractorKind("sift"), ExtractorKind::kSift);
  try {
    ParseExtractorKind("surf", "--extractor");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--extractor = surf: grif or sift"));
  }
}

}  // namespace
}  // namespace semloc::recognition
