#include "multimodal/logistic.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"

namespace semloc::multimodal {
namespace {

// Labels drawn from a known logistic model over two features of different scales.
struct Sample {
  Eigen::MatrixXd features;
  std::vector<int> labels;
};

Sample Draw(int n, const Eigen::Vector2d& theta, double bias, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> a(0.0, 1.0), b(5.0, 20.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Sample s;
  s.features.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    s.features(i, 0) = a(rng);
    s.features(i, 1) = b(rng);
    const double p = 1.0 / (1.0 + std::exp(-(theta.dot(s.features.row(i).transpose()) + bias)));
    s.labels.push_back(u(rng) < p ? 1 : 0);
  }
  return s;
}

TEST(FitLogistic, NewtonRecoversTheGeneratingParameters) {
  const Eigen::Vector2d theta(1.5, -0.08);
  const Sample s = Draw(20000, theta, 0.7, 3);
  LogisticOptions options;
  options.l2 = 0.0;
  const LogisticModel model = FitLogistic(s.features, s.labels, options);
  EXPECT_TRUE(model.converged);
  EXPECT_LT(model.iterations, 15);  // Newton's quadratic convergence.
  EXPECT_NEAR(model.theta[0], 1.5, 0.08);
  EXPECT_NEAR(model.theta[1], -0.08, 0.005);
  EXPECT_NEAR(model.bias, 0.7, 0.08);
}

TEST(FitLogistic, TheL2PenaltyShrinksTheWeights) {
  const Sample s = Draw(2000, Eigen::Vector2d(1.5, -0.08), 0.7, 4);
  LogisticOptions weak, strong;
  weak.l2 = 0.0;
  strong.l2 = 500.0;
  const double free = FitLogistic(s.features, s.labels, weak).theta[0];
  const double shrunk = FitLogistic(s.features, s.labels, strong).theta[0];
  EXPECT_GT(free, 1.2);
  EXPECT_LT(std::abs(shrunk), 0.6 * std::abs(free));
}

TEST(FitLogistic, SeparableDataStaysFiniteWithAPenalty) {
  Eigen::MatrixXd x(4, 1);
  x << -2, -1, 1, 2;
  const LogisticModel model = FitLogistic(x, {0, 0, 1, 1});
  EXPECT_TRUE(std::isfinite(model.theta[0]));
  EXPECT_GT(model.Probability(Eigen::VectorXd::Constant(1, 2.0)), 0.9);
  EXPECT_LT(model.Probability(Eigen::VectorXd::Constant(1, -2.0)), 0.1);
}

TEST(FitLogistic, RefusesBadLabelsAndOneClassSets) {
  Eigen::MatrixXd x(3, 1);
  x << 0, 1, 2;
  EXPECT_THAT(
      [&] {
        FitLogistic(x, {0, 2, 1});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("label 1 = 2: must be 0 or 1")));
  EXPECT_THAT(
      [&] {
        FitLogistic(x, {1, 1, 1});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("need both labels")));
  EXPECT_THAT(
      [&] {
        FitLogistic(x, {1, 0});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("3 examples but 2 labels")));
  LogisticOptions options;
  options.l2 = -1.0;
  EXPECT_THAT(
      [&] {
        FitLogistic(x, {0, 1, 1}, options);
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("LogisticOptions.l2 = -1")));
}

TEST(ChooseL2ByCrossValidation, PrefersAStrongPenaltyForFewNoisyExamples) {
  // 40 examples, one informative feature and 25 of noise: unpenalized fits overfit.
  std::mt19937_64 rng(8);
  std::normal_distribution<double> z(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::MatrixXd x(40, 26);
  std::vector<int> labels, fold;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 26; ++j) x(i, j) = z(rng);
    labels.push_back(u(rng) < 1.0 / (1.0 + std::exp(-x(i, 0))) ? 1 : 0);
    fold.push_back(i % 4);
  }
  EXPECT_GE(ChooseL2ByCrossValidation(x, labels, fold, {1e-4, 1.0, 10.0, 100.0}), 10.0);
}

TEST(ChooseL2ByCrossValidation, PrefersAWeakPenaltyForPlentifulCleanData) {
  const Sample s = Draw(4000, Eigen::Vector2d(1.5, -0.08), 0.7, 9);
  std::vector<int> fold;
  for (size_t i = 0; i < s.labels.size(); ++i) fold.push_back(static_cast<int>(i % 5));
  EXPECT_LE(ChooseL2ByCrossValidation(s.features, s.labels, fold, {1e-4, 1.0, 100.0, 3000.0}), 1.0);
}

TEST(ChooseL2ByCrossValidation, RefusesNegativeCandidatesAndMismatchedFolds) {
  Eigen::MatrixXd x(4, 1);
  x << 0, 1, 2, 3;
  EXPECT_THAT(
      [&] {
        ChooseL2ByCrossValidation(x, {0, 1, 0, 1}, {0, 1}, {1.0});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("2 fold ids")));
  EXPECT_THAT(
      [&] {
        ChooseL2ByCrossValidation(x, {0, 1, 0, 1}, {0, 1, 0, 1}, {-1.0});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("must be >= 0")));
}

}  // namespace
}  // namespace semloc::multimodal
