#include "recognition/internal/matching.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/angles.h"

namespace semloc::recognition::internal {
namespace {

// 30 model parts seen through a known similarity, plus 30 pairs that point anywhere.
struct HandBuiltCase {
  Similarity truth{1.5, DegToRad(40.0), 300.0, 120.0};
  std::vector<PartPose> model;
  std::vector<PartPose> scene;
  std::vector<Correspondence> pairs;

  HandBuiltCase() {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<float> xy(0.0f, 100.0f), size(1.0f, 6.0f), angle(-3.0f, 3.0f);
    for (int i = 0; i < 30; ++i) {
      const PartPose m{xy(rng), xy(rng), size(rng), angle(rng)};
      double x = 0.0, y = 0.0;
      truth.Apply(m.x, m.y, x, y);
      model.push_back(m);
      scene.push_back({static_cast<float>(x), static_cast<float>(y),
                       static_cast<float>(m.size * truth.scale),
                       static_cast<float>(WrapAngle(m.orientation + truth.angle))});
      pairs.push_back({0, i, i});
    }
    std::uniform_real_distribution<float> far(0.0f, 800.0f);
    for (int i = 0; i < 30; ++i) {
      scene.push_back({far(rng), far(rng), size(rng), angle(rng)});
      pairs.push_back({0, i % 30, 30 + i});
    }
  }
};

TEST(HoughVote, TheStrongestBinHoldsTheObjectsPairs) {
  const HandBuiltCase c;
  const ModelFrame frame{50.0, 50.0, 100.0};
  const auto hypotheses = HoughVote(c.pairs, {c.model}, {frame}, c.scene, HoughOptions{});
  ASSERT_FALSE(hypotheses.empty());
  int true_pairs = 0;
  for (const Correspondence& m : hypotheses[0].matches) true_pairs += m.scene < 30 ? 1 : 0;
  EXPECT_EQ(true_pairs, 30);
  EXPECT_LE(hypotheses[0].matches.size(), 34u);
}

TEST(HoughVote, BinsBelowTheAcceptanceThresholdAreDropped) {
  const HandBuiltCase c;
  HoughOptions options;
  options.min_votes = 31;
  EXPECT_TRUE(HoughVote(c.pairs, {c.model}, {{50.0, 50.0, 100.0}}, c.scene, options).empty());
}

TEST(FitSimilarity, RecoversTheTransformDespiteOutliers) {
  const HandBuiltCase c;
  std::vector<PartPose> from, to;
  for (const Correspondence& p : c.pairs) {
    from.push_back(c.model[p.model]);
    to.push_back(c.scene[p.scene]);
  }
  const auto fit = FitSimilarity(from, to, 2.0, 10);
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->inliers.size(), 30u);
  EXPECT_NEAR(fit->transform.scale, 1.5, 1e-4);
  EXPECT_NEAR(fit->transform.angle, DegToRad(40.0), 1e-4);
  EXPECT_NEAR(fit->transform.tx, 300.0, 1e-2);
  EXPECT_NEAR(fit->transform.ty, 120.0, 1e-2);
  EXPECT_LT(fit->mean_residual_px, 1e-3);
}

TEST(FitSimilarity, RefusesTooFewInliers) {
  const HandBuiltCase c;
  std::vector<PartPose> from(c.model.begin(), c.model.begin() + 4);
  std::vector<PartPose> to(c.scene.begin(), c.scene.begin() + 4);
  EXPECT_FALSE(FitSimilarity(from, to, 2.0, 5).has_value());
}

}  // namespace
}  // namespace semloc::recognition::internal
