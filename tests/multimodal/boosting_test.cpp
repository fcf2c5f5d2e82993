#include "multimodal/boosting.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "core/error.h"

namespace semloc::multimodal {
namespace {

// Four quadrants, positive where x and y have the same sign (XOR), plus a noise feature.
struct Toy {
  Eigen::MatrixXf features;
  std::vector<int> labels;
};

Toy Xor(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Toy toy;
  toy.features.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    toy.features(i, 0) = u(rng);
    toy.features(i, 1) = u(rng);
    toy.features(i, 2) = u(rng);
    toy.labels.push_back(toy.features(i, 0) * toy.features(i, 1) > 0 ? 1 : 0);
  }
  return toy;
}

double Accuracy(const BoostedClassifier& classifier, const Toy& toy) {
  int right = 0;
  for (Eigen::Index i = 0; i < toy.features.rows(); ++i) {
    const Eigen::RowVector3f row = toy.features.row(i);
    right += (classifier.LogOdds(row.data()) > 0.0) == (toy.labels[i] == 1);
  }
  return static_cast<double>(right) / toy.features.rows();
}

TEST(BoostedClassifier, TwoSplitStumpsSeparateXorThatOneSplitCannot) {
  const Toy train = Xor(2000, 1), test = Xor(1000, 2);
  BoostOptions two;
  const BoostedClassifier deep = BoostedClassifier::Train(train.features, train.labels, two);
  BoostOptions one = two;
  one.depth = 1;
  const BoostedClassifier stumps = BoostedClassifier::Train(train.features, train.labels, one);
  EXPECT_GT(Accuracy(deep, test), 0.95);
  // An additive model of one-split stumps cannot express XOR.
  EXPECT_LT(Accuracy(stumps, test), 0.7);
}

TEST(BoostedClassifier, LogOddsAreSignedByClassAndMatchTheProbability) {
  const Toy train = Xor(2000, 3);
  const BoostedClassifier classifier = BoostedClassifier::Train(train.features, train.labels);
  const float inside[3] = {0.8f, 0.8f, 0.0f}, outside[3] = {0.8f, -0.8f, 0.0f};
  EXPECT_GT(classifier.LogOdds(inside), 0.0);
  EXPECT_LT(classifier.LogOdds(outside), 0.0);
  const double s = classifier.LogOdds(inside);
  EXPECT_NEAR(classifier.Probability(inside), 1.0 / (1.0 + std::exp(-s)), 1e-12);
}

TEST(BoostedClassifier, FlattenedTreesGiveOpenCvsSums) {
  const Toy train = Xor(2000, 5), test = Xor(500, 6);
  BoostOptions options;
  options.depth = 3;
  const BoostedClassifier classifier =
      BoostedClassifier::Train(train.features, train.labels, options);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < test.features.rows(); ++i) {
    const Eigen::RowVector3f row = test.features.row(i);
    worst = std::max(
        worst, std::abs(classifier.LogOdds(row.data()) - classifier.ReferenceLogOdds(row.data())));
  }
  EXPECT_LT(worst, 1e-5);
}

TEST(BoostedClassifier, UsedFeaturesAreThoseTheSplitsTest) {
  const Toy train = Xor(2000, 4);
  const BoostedClassifier classifier = BoostedClassifier::Train(train.features, train.labels);
  const std::vector<int> used = classifier.UsedFeatures();
  EXPECT_THAT(used, ::testing::Contains(0));
  EXPECT_THAT(used, ::testing::Contains(1));
}

TEST(BoostedClassifier, TreeByTreeSumsToTheLogOddsWithinEachTreesBound) {
  const Toy train = Xor(2000, 7), test = Xor(300, 8);
  const BoostedClassifier classifier = BoostedClassifier::Train(train.features, train.labels);
  ASSERT_EQ(classifier.num_trees(), 50);
  // Column storage: feature f of example i is columns[f][i].
  std::vector<std::vector<float>> columns(3, std::vector<float>(test.features.rows()));
  for (Eigen::Index i = 0; i < test.features.rows(); ++i) {
    for (int f = 0; f < 3; ++f) columns[f][i] = test.features(i, f);
  }
  const float* column_pointers[3] = {columns[0].data(), columns[1].data(), columns[2].data()};
  std::set<int> tested;
  for (int t = 0; t < classifier.num_trees(); ++t) {
    for (int f : classifier.TreeFeatures(t)) tested.insert(f);
  }
  EXPECT_EQ(std::vector<int>(tested.begin(), tested.end()), classifier.UsedFeatures());
  int above_bound = 0, unequal_sums = 0, unequal_columns = 0;
  for (Eigen::Index i = 0; i < test.features.rows(); ++i) {
    const Eigen::RowVector3f row = test.features.row(i);
    double sum = 0.0;
    for (int t = 0; t < classifier.num_trees(); ++t) {
      const double response = classifier.TreeResponse(t, row.data());
      above_bound += response > classifier.MaxTreeResponse(t);
      unequal_columns += classifier.TreeResponse(t, column_pointers, i) != response;
      sum += response;
    }
    unequal_sums += 2.0 * sum != classifier.LogOdds(row.data());
  }
  EXPECT_EQ(above_bound, 0);
  EXPECT_EQ(unequal_sums, 0);  // the same bits: LogOdds sums in tree order too.
  EXPECT_EQ(unequal_columns, 0);
}

TEST(BoostedClassifier, RefusesOneClassSetsAndBadOptions) {
  Eigen::MatrixXf x(3, 1);
  x << 0, 1, 2;
  EXPECT_THAT(
      [&] {
        BoostedClassifier::Train(x, {0, 0, 0});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("need both labels")));
  BoostOptions options;
  options.rounds = 0;
  EXPECT_THAT(
      [&] {
        BoostedClassifier::Train(x, {0, 1, 1}, options);
      },
      ::testing::ThrowsMessage<InputError>(
          ::testing::HasSubstr("BoostOptions.rounds = 0: must be >= 1")));
}

}  // namespace
}  // namespace semloc::multimodal
