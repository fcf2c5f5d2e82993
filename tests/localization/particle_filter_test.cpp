#include "localization/particle_filter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <map>

#include "core/bearings.h"
#include "core/error.h"
#include "localization/metrics.h"

namespace semloc::localization {
namespace {

using ::testing::HasSubstr;

ObjectMap MapOf(int num_classes, const std::vector<std::pair<int, Eigen::Vector2d>>& landmarks) {
  ObjectMap map;
  for (int c = 1; c <= num_classes; ++c) map.class_names.push_back("class" + std::to_string(c));
  int id = 1;
  for (const auto& [class_id, xy] : landmarks) {
    map.landmarks.push_back({id++, class_id, Eigen::Vector3d(xy.x(), xy.y(), 1.0), 0.0});
  }
  return map;
}

// A frame's odometry composed at once (MotionNoiseOptions::compose_readings) against eq. 5 once
// per reading: 20 readings of 50 ms along a curve, the loop's sigmas; the moments of the two
// clouds agree within five standard errors.
struct CloudMoments {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
};

CloudMoments PredictFrame(bool compose, std::uint64_t seed) {
  ParticleFilterOptions options;
  options.num_particles = 200000;
  options.motion.compose_readings = compose;
  ParticleFilter filter(options, MapOf(1, {{1, {0, 0}}}), std::mt19937_64{seed});
  filter.InitializeGaussian({1.0, 2.0, 0.3}, 0.0, 0.0);
  std::vector<OdometrySample> readings;
  for (int k = 0; k <= 20; ++k) readings.push_back({0.05 * k, 1.2, 0.4 + 0.02 * k});
  filter.PredictOdometry(readings);
  CloudMoments m;
  const std::vector<Pose2> poses = filter.Poses();
  for (const Pose2& p : poses) m.mean += Eigen::Vector3d(p.x, p.y, p.yaw);
  m.mean /= poses.size();
  for (const Pose2& p : poses) {
    const Eigen::Vector3d d = Eigen::Vector3d(p.x, p.y, p.yaw) - m.mean;
    m.cov += d * d.transpose();
  }
  m.cov /= poses.size() - 1.0;
  return m;
}

TEST(ParticleFilterMotion, ComposedReadingsMatchOneReadingAtATimeInDistribution) {
  const CloudMoments composed = PredictFrame(true, 3);
  const CloudMoments stepwise = PredictFrame(false, 4);
  const double n = 200000.0;
  for (int i = 0; i < 3; ++i) {
    // Two independent samples: the difference of means has twice the variance of one.
    EXPECT_NEAR(composed.mean(i), stepwise.mean(i), 5.0 * std::sqrt(2.0 * stepwise.cov(i, i) / n))
        << "mean " << i;
    for (int j = 0; j < 3; ++j) {
      const double se = std::sqrt(
          2.0 *
          (stepwise.cov(i, i) * stepwise.cov(j, j) + stepwise.cov(i, j) * stepwise.cov(i, j)) / n);
      EXPECT_NEAR(composed.cov(i, j), stepwise.cov(i, j), 5.0 * se) << "cov " << i << "," << j;
    }
  }
  // Not a degenerate agreement: the frame moves the cloud and spreads it.
  EXPECT_GT(composed.mean.x() - 1.0, 0.5);
  EXPECT_GT(composed.cov(2, 2), 1e-5);
}

TEST(ParticleFilterMotion, PredictOdometryRefusesABadReadingBeforeMovingAnything) {
  ParticleFilterOptions options;
  options.num_particles = 10;
  ParticleFilter filter(options, MapOf(1, {{1, {0, 0}}}), std::mt19937_64{1});
  filter.InitializeGaussian({1.0, 2.0, 0.3}, 0.0, 0.0);
  const std::vector<OdometrySample> readings = {{0.0, 1.0, 0.0}, {0.1, 1.0, 0.0}, {0.05, 1.0, 0.0}};
  try {
    filter.PredictOdometry(readings);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("PredictOdometry: reading 2 (v 1, w 0, dt -0.05): expected "
                                    "finite values and dt >= 0"));
  }
  EXPECT_EQ(filter.Poses()[0].x, 1.0);
}

// Seed 000 eq. 5 with Gaussian dV, dOmega from a known pose: with a = yaw + w dt / 2,
// b = sigma_w dt / 2 and Z ~ N(0, 1), x = x0 + V cos(a + b Z), yaw = yaw0 + w dt + 2 b Z, so the
// moments follow from E cos(a + bZ) = cos(a) exp(-b^2 / 2) and its relatives.
TEST(ParticleFilterMotion, SampleMeanAndCovarianceMatchTheAnalyticMoments) {
  ParticleFilterOptions options;
  options.num_particles = 400000;
  options.motion.sigma_v_mps = 0.2;
  options.motion.sigma_w_radps = 0.3;
  ParticleFilter filter(options, MapOf(1, {{1, {0, 0}}}), std::mt19937_64{11});
  const Pose2 start{1.0, 2.0, 0.3};
  filter.InitializeGaussian(start, 0.0, 0.0);
  const double v = 1.5, w = 0.4, dt = 1.0;
  filter.Predict(v, w, dt);

  const double a = start.yaw + 0.5 * w * dt, b = 0.5 * options.motion.sigma_w_radps * dt;
  const double ev = v * dt,
               ev2 = (v * v + options.motion.sigma_v_mps * options.motion.sigma_v_mps) * dt * dt;
  const double damp = std::exp(-0.5 * b * b), damp2 = std::exp(-2.0 * b * b);
  const double ec = std::cos(a) * damp, es = std::sin(a) * damp;
  Eigen::Vector3d mean(start.x + ev * ec, start.y + ev * es, start.yaw + w * dt);
  Eigen::Matrix3d cov;
  cov(0, 0) = ev2 * 0.5 * (1 + std::cos(2 * a) * damp2) - ev * ev * ec * ec;
  cov(1, 1) = ev2 * 0.5 * (1 - std::cos(2 * a) * damp2) - ev * ev * es * es;
  cov(0, 1) = cov(1, 0) = ev2 * 0.5 * std::sin(2 * a) * damp2 - ev * ev * ec * es;
  cov(0, 2) = cov(2, 0) = ev * 2 * b * (-b * std::sin(a) * damp);
  cov(1, 2) = cov(2, 1) = ev * 2 * b * (b * std::cos(a) * damp);
  cov(2, 2) = 4 * b * b;

  Eigen::Vector3d sample_mean = Eigen::Vector3d::Zero();
  const std::vector<Pose2> poses = filter.Poses();
  for (const Pose2& p : poses) sample_mean += Eigen::Vector3d(p.x, p.y, p.yaw);
  sample_mean /= poses.size();
  Eigen::Matrix3d sample_cov = Eigen::Matrix3d::Zero();
  for (const Pose2& p : poses) {
    const Eigen::Vector3d d = Eigen::Vector3d(p.x, p.y, p.yaw) - sample_mean;
    sample_cov += d * d.transpose();
  }
  sample_cov /= poses.size() - 1.0;
  const double n = static_cast<double>(poses.size());
  for (int i = 0; i < 3; ++i) {
    // Five standard errors of the mean.
    EXPECT_NEAR(sample_mean(i), mean(i), 5.0 * std::sqrt(cov(i, i) / n)) << "mean " << i;
    for (int j = 0; j < 3; ++j) {
      // Standard error of a sample covariance is about sqrt((S_ii S_jj + S_ij^2) / n).
      const double se = std::sqrt((cov(i, i) * cov(j, j) + cov(i, j) * cov(i, j)) / n);
      EXPECT_NEAR(sample_cov(i, j), cov(i, j), 5.0 * se) << "cov " << i << "," << j;
    }
  }
}

// Two identical triples of landmarks (classes 1, 2, 3) 6 m apart, a 3 m visibility range: a
// robot in one triple sees what it would see in the other, so the posterior has two equal
// modes.
struct TwinWorld {
  ObjectMap map =
      MapOf(3, {{1, {2, 2}}, {2, {3, 3}}, {3, {1, 3}}, {1, {8, 8}}, {2, {9, 9}}, {3, {7, 9}}});
  Pose2 truth{2.5, 1.5, 0.4};
  Pose2 twin{8.5, 7.5, 0.4};
};

ParticleFilterOptions TwinOptions() {
  ParticleFilterOptions options;
  options.likelihood.sigma = DegToRad(10.0);
  options.visibility.range_m = 3.0;
  // Untempered, so poses that explain all three objects beat those that explain one; three
  // observations then put most of the mass on the two twins.
  options.likelihood.gain = 1.5;
  options.likelihood.tempering_exponent = 0.0;
  options.motion.sigma_v_mps = 0.0;
  options.motion.sigma_w_radps = 0.0;
  return options;
}

TEST(ParticleFilterPosterior, MatchesABruteForceGridPosteriorAfterThreeObservations) {
  TwinWorld world;
  ParticleFilterOptions options = TwinOptions();
  options.num_particles = 400000;
  const FloorPlan floor({0, 0}, {10, 10}, 0.1);
  ParticleFilter filter(options, world.map, std::mt19937_64{5}, floor);
  std::vector<BearingHeatmap> heatmaps;
  for (int c = 1; c <= 3; ++c) heatmaps.push_back(filter.ExpectedHeatmap(world.truth, c, 360));
  constexpr int kObservations = 3;
  ParticleFilterSummary summary;
  for (int k = 0; k < kObservations; ++k) summary = filter.Update(heatmaps);

  // Brute force: every 0.1 m x 2 deg cell centre, posterior = k * log-likelihood (flat prior),
  // marginalised onto 1 m x 1 m cells like the particles.
  ParticleFilterOptions grid_options = options;
  grid_options.num_particles = 100 * 100 * 180;
  ParticleFilter grid(grid_options, world.map, std::mt19937_64{1}, floor);
  std::vector<Pose2> cells;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j)
      for (int h = 0; h < 180; ++h)
        cells.push_back({0.05 + 0.1 * i, 0.05 + 0.1 * j, -kPi + DegToRad(2.0 * h + 1.0)});
  grid.SetParticles(cells, std::vector<double>(cells.size(), 1.0));
  const std::vector<double> log_likelihood =
      grid.LogLikelihoods(heatmaps, LikelihoodImplementation::kFast);
  const double max_log = *std::max_element(log_likelihood.begin(), log_likelihood.end());
  std::vector<double> p(100, 0.0), q(100, 0.0);
  double p_total = 0.0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const double w = std::exp(kObservations * (log_likelihood[i] - max_log));
    p[static_cast<int>(cells[i].x) * 10 + static_cast<int>(cells[i].y)] += w;
    p_total += w;
  }
  const std::vector<Pose2> poses = filter.Poses();
  const std::vector<double> weights = filter.Weights();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const int cx = std::clamp(static_cast<int>(poses[i].x), 0, 9);
    const int cy = std::clamp(static_cast<int>(poses[i].y), 0, 9);
    q[cx * 10 + cy] += weights[i];
  }
  double kl = 0.0;
  for (int c = 0; c < 100; ++c) {
    const double pc = p[c] / p_total;
    if (pc > 0.0) kl += pc * std::log(pc / std::max(q[c], 1e-9));
  }
  // 400k particles over 100 cells: the sampling part of KL is ~ (cells - 1) / (2 N) ~ 1e-4;
  // 0.02 nats leaves room for the few dozen particles that carry each peak at the start.
  EXPECT_LT(kl, 0.02);
  // Same modes: two, at the truth and its twin, with about half the mass each.
  ASSERT_GE(summary.num_modes, 2);
  std::vector<Pose2> found = {summary.modes[0].pose, summary.modes[1].pose};
  std::sort(found.begin(), found.end(), [](const Pose2& a, const Pose2& b) { return a.x < b.x; });
  EXPECT_NEAR(found[0].x, world.truth.x, 0.3);
  EXPECT_NEAR(found[0].y, world.truth.y, 0.3);
  EXPECT_NEAR(found[1].x, world.twin.x, 0.3);
  EXPECT_NEAR(found[1].y, world.twin.y, 0.3);
  EXPECT_NEAR(summary.modes[0].mass, summary.modes[1].mass, 0.2);
  // The grid's own masses in the two halves agree.
  double low = 0.0;
  for (int c = 0; c < 100; ++c) low += (c / 10 < 5) ? p[c] / p_total : 0.0;
  EXPECT_NEAR(low, 0.5, 0.05);
}

TEST(ParticleFilterLikelihood, FastLookupsMatchTheNaiveRenderedHeatmaps) {
  // Station-like: 4 classes, a cluster of 3 look-alikes (overlapping bumps), wrap-around.
  const ObjectMap map = MapOf(4, {{1, {22, 1}},
                                  {1, {44, 1}},
                                  {2, {26.6, 40.7}},
                                  {2, {27.5, 40.7}},
                                  {2, {28.4, 40.7}},
                                  {3, {0.5, 8}},
                                  {4, {35.5, 0.3}},
                                  {3, {30, 20}},
                                  {4, {60, 20}}});
  ParticleFilterOptions options;
  options.num_particles = 3000;
  ParticleFilter filter(options, map, std::mt19937_64{3});
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<BearingHeatmap> heatmaps;
  for (int c = 1; c <= 4; ++c) {
    BearingHeatmap h = filter.ExpectedHeatmap({27.0, 30.0, 1.0}, c, 360);
    for (double& v : h.values) v = std::min(1.0, 0.7 * v + 0.3 * unit(rng));
    heatmaps.push_back(h);
  }
  const std::vector<double> fast = filter.LogLikelihoods(heatmaps, LikelihoodImplementation::kFast);
  const std::vector<double> naive =
      filter.LogLikelihoods(heatmaps, LikelihoodImplementation::kNaive);
  double worst = 0.0;
  for (std::size_t i = 0; i < fast.size(); ++i)
    worst = std::max(worst, std::abs(fast[i] - naive[i]));
  // Log-likelihoods span about [-gain, 2 gain]; 1e-3 is far below what moves a weight.
  EXPECT_LT(worst, 1e-3);
}

TEST(ParticleFilterResampling, KeepsEachParticlesExpectedShareOfTheCloud) {
  const std::vector<double> weights = {0.31, 0.02, 0.17, 0.0, 0.05, 0.25, 0.2};
  std::vector<Pose2> poses;
  for (std::size_t i = 0; i < weights.size(); ++i) poses.push_back({double(i), 0.0, 0.0});
  ParticleFilterOptions options;
  options.num_particles = 50;
  ParticleFilter filter(options, MapOf(1, {{1, {0, 0}}}), std::mt19937_64{21});
  constexpr int kRuns = 4000;
  std::vector<double> copies(weights.size(), 0.0);
  double mean_after = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    filter.SetParticles(poses, weights);
    filter.Resample(50);
    const std::vector<Pose2> after = filter.Poses();
    const std::vector<double> w = filter.Weights();
    std::vector<int> count(weights.size(), 0);
    for (std::size_t i = 0; i < after.size(); ++i) {
      ++count[static_cast<int>(after[i].x)];
      mean_after += w[i] * after[i].x / kRuns;
      ASSERT_DOUBLE_EQ(w[i], 1.0 / 50);
    }
    for (std::size_t i = 0; i < weights.size(); ++i) {
      // Low-variance resampling: floor or ceil of N w_i copies.
      ASSERT_GE(count[i], std::floor(50 * weights[i] - 1e-9));
      ASSERT_LE(count[i], std::ceil(50 * weights[i] + 1e-9));
      copies[i] += count[i] / double(kRuns);
    }
  }
  double mean_before = 0.0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    EXPECT_NEAR(copies[i], 50 * weights[i], 0.03) << "particle " << i;
    mean_before += weights[i] * i;
  }
  EXPECT_NEAR(mean_after, mean_before, 0.005);
}

TEST(ParticleFilterDeterminism, SameSeedGivesIdenticalParticlesAndAnotherSeedDoesNot) {
  TwinWorld world;
  ParticleFilterOptions options;
  options.num_particles = 2000;
  options.injection.fraction = 0.05;
  auto run = [&](std::uint64_t seed) {
    ParticleFilter filter(options, world.map, std::mt19937_64{seed},
                          FloorPlan({0, 0}, {10, 10}, 0.1));
    std::vector<BearingHeatmap> heatmaps;
    for (int c = 1; c <= 3; ++c) heatmaps.push_back(filter.ExpectedHeatmap(world.truth, c, 360));
    for (int k = 0; k < 5; ++k) {
      filter.Predict(0.5, 0.1, 1.0);
      filter.Update(heatmaps);
    }
    return filter.Poses();
  };
  const std::vector<Pose2> a = run(42), b = run(42), c = run(43);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].x, b[i].x);
    ASSERT_EQ(a[i].y, b[i].y);
    ASSERT_EQ(a[i].yaw, b[i].yaw);
    differs = differs || a[i].x != c[i].x;
  }
  EXPECT_TRUE(differs);
}

TEST(ParticleFilterModes, ReportsTwoModesForTwoSeparatedClusters) {
  ParticleFilterOptions options;
  options.num_particles = 1000;
  ParticleFilter filter(options, MapOf(1, {{1, {0, 0}}, {1, {20, 20}}}), std::mt19937_64{2});
  filter.InitializeGaussian({5, 5, 0.2}, 0.3, 0.05);
  std::vector<Pose2> poses = filter.Poses();
  filter.InitializeGaussian({15, 12, -1.0}, 0.3, 0.05);
  const std::vector<Pose2> second = filter.Poses();
  poses.insert(poses.end(), second.begin(), second.begin() + 600);
  std::vector<double> weights(poses.size(), 1.0);
  filter.SetParticles(poses, weights);
  const ParticleFilterSummary summary = filter.Summarize();
  ASSERT_EQ(summary.num_modes, 2);
  EXPECT_NEAR(summary.estimate.x, 5.0, 0.1);
  EXPECT_NEAR(summary.estimate.y, 5.0, 0.1);
  EXPECT_NEAR(summary.estimate.yaw, 0.2, 0.02);
  EXPECT_NEAR(summary.modes[0].mass, 1000.0 / 1600.0, 0.01);
  EXPECT_NEAR(summary.modes[1].pose.x, 15.0, 0.1);
}

// Kidnapping in a small asymmetric world: the cloud sits on the truth for three updates, then
// 5 m away (the robot was carried off) while the observations stay the truth's. Augmented
// MCL must inject 1 - w_fast / w_slow of the cloud, and sensor resetting must put the
// injected particles where the observation says the robot is.
struct KidnapWorld {
  ObjectMap map = MapOf(3, {{1, {1, 1}}, {1, {8, 2}}, {2, {5, 9}}, {2, {2, 6}}, {3, {9, 8}}});
  Pose2 truth{3.0, 3.0, 0.5};
  Pose2 away{7.0, 6.0, -1.0};
};

struct KidnapOutcome {
  ParticleFilterSummary lost;  // the update that finds the cloud lost.
  ParticleFilterSummary next;  // the update after it.
};

KidnapOutcome Kidnap(double sensor_reset_share) {
  KidnapWorld world;
  ParticleFilterOptions options;
  options.num_particles = 2000;
  options.injection.alpha_slow = 0.05;
  options.injection.alpha_fast = 0.5;
  options.sensor_reset.share = sensor_reset_share;
  options.motion.sigma_v_mps = 0.0;
  options.motion.sigma_w_radps = 0.0;
  // Sharp and untempered: a pose explaining all five objects scores 3 * 5 = 15 nats, so the
  // lost cloud's average likelihood is a vanishing fraction of the tracked one's.
  options.likelihood.gain = 3.0;
  options.likelihood.tempering_exponent = 0.0;
  ParticleFilter filter(options, world.map, std::mt19937_64{7}, FloorPlan({0, 0}, {10, 10}, 0.1));
  std::vector<BearingHeatmap> heatmaps;
  for (int c = 1; c <= 3; ++c) heatmaps.push_back(filter.ExpectedHeatmap(world.truth, c, 360));
  // Every particle on the truth: each update's average likelihood is the same L1.
  filter.InitializeGaussian(world.truth, 0.0, 0.0);
  for (int k = 0; k < 3; ++k) filter.Update(heatmaps);
  // Carried off (SetParticles keeps w_slow and w_fast): every particle on `away`.
  filter.SetParticles(std::vector<Pose2>(2000, world.away), std::vector<double>(2000, 1.0));
  KidnapOutcome outcome;
  outcome.lost = filter.Update(heatmaps);
  outcome.next = filter.Update(heatmaps);
  return outcome;
}

TEST(ParticleFilterKidnapping, AugmentedMclInjectsAndSensorResettingLandsOnTheTruth) {
  const KidnapOutcome reset = Kidnap(0.8);
  // On the truth, w_slow = w_fast = L1. Lost, the average likelihood falls to L2 << L1: w_fast = L1
  // + 0.5 (L2 - L1), w_slow = L1 + 0.05 (L2 - L1), so the injected share 1 - w_fast / w_slow tends
  // to 1 - 0.5 / 0.95 = 0.474 as L2 / L1 -> 0.
  EXPECT_TRUE(reset.lost.resampled);
  EXPECT_NEAR(reset.lost.num_injected / 2000.0, 0.474, 0.01);
  EXPECT_EQ(reset.lost.num_sensor_reset, std::lround(0.8 * reset.lost.num_injected));
  // One update later the dominant mode is the truth, holding most of the weight.
  const PoseError reset_error = ComputePoseError(reset.next.estimate, KidnapWorld{}.truth);
  EXPECT_LT(reset_error.position_m, 0.2);
  EXPECT_LT(RadToDeg(reset_error.heading), 2.0);
  ASSERT_GE(reset.next.num_modes, 1);
  EXPECT_GT(reset.next.modes[0].mass, 0.9);

  // The same with uniform injection: ~950 particles over 100 m^2 x 360 deg are too sparse
  // to hold the truth after one update.
  const KidnapOutcome uniform = Kidnap(0.0);
  EXPECT_EQ(uniform.lost.num_injected, reset.lost.num_injected);
  EXPECT_EQ(uniform.lost.num_sensor_reset, 0);
  EXPECT_GT(ComputePoseError(uniform.next.estimate, KidnapWorld{}.truth).position_m, 0.5);
}

// Global localization from the first panorama: with initial_share the first update starts
// from the poses that observation supports, so one update finds the truth that a uniform cloud
// of the same size misses.
ParticleFilterSummary FirstUpdate(double initial_share) {
  KidnapWorld world;
  ParticleFilterOptions options;
  options.num_particles = 1000;
  options.sensor_reset.initial_share = initial_share;
  options.likelihood.gain = 3.0;
  options.likelihood.tempering_exponent = 0.0;
  ParticleFilter filter(options, world.map, std::mt19937_64{5}, FloorPlan({0, 0}, {10, 10}, 0.1));
  std::vector<BearingHeatmap> heatmaps;
  for (int c = 1; c <= 3; ++c) heatmaps.push_back(filter.ExpectedHeatmap(world.truth, c, 360));
  return filter.Update(heatmaps);
}

TEST(ParticleFilterInitialReset, TheFirstUpdateStartsAtTheObservationsGridModes) {
  const ParticleFilterSummary reset = FirstUpdate(0.5);
  const PoseError error = ComputePoseError(reset.estimate, KidnapWorld{}.truth);
  EXPECT_LT(error.position_m, 0.5);
  EXPECT_LT(RadToDeg(error.heading), 5.0);
  ASSERT_GE(reset.num_modes, 1);
  EXPECT_GT(reset.modes[0].mass, 0.5);
  // 1000 uniform particles over 100 m^2 x 360 deg: too sparse to hold the truth at once.
  EXPECT_GT(ComputePoseError(FirstUpdate(0.0).estimate, KidnapWorld{}.truth).position_m, 0.5);
}

// Global localization over a denser first cloud: 50,000 particles weighted by the first
// observation, then resampled to the 1,000 the filter keeps, hold the truth that 1,000 uniform
// particles miss (TheFirstUpdateStartsAtTheObservationsGridModes).
// With the filter's own weights on the grid, the first update of a half-turn symmetric world
// holds both the truth and its twin, each as a mode with a fair share of the mass.
TEST(ParticleFilterInitialReset, LikelihoodModesHoldTheTruthAndItsTwin) {
  const ObjectMap map = MapOf(2, {{1, {2, 2}}, {1, {8, 8}}, {2, {2, 8}}, {2, {8, 2}}});
  const Pose2 truth{3.0, 4.0, 0.3};
  const Pose2 twin{7.0, 6.0, WrapAngle(0.3 + kPi)};
  ParticleFilterOptions options;
  options.num_particles = 1000;
  options.sensor_reset.initial_share = 0.5;
  options.sensor_reset.initial_modes = ResetModes::kLikelihood;
  ParticleFilter filter(options, map, std::mt19937_64{3}, FloorPlan({0, 0}, {10, 10}, 0.1));
  std::vector<BearingHeatmap> heatmaps;
  for (int c = 1; c <= 2; ++c) heatmaps.push_back(filter.ExpectedHeatmap(truth, c, 360));
  const ParticleFilterSummary first = filter.Update(heatmaps);
  double truth_mass = 0.0, twin_mass = 0.0;
  for (const PoseMode& m : first.modes) {
    const PoseError to_truth = ComputePoseError(m.pose, truth);
    const PoseError to_twin = ComputePoseError(m.pose, twin);
    if (to_truth.position_m < 0.5 && RadToDeg(to_truth.heading) < 5.0) truth_mass += m.mass;
    if (to_twin.position_m < 0.5 && RadToDeg(to_twin.heading) < 5.0) twin_mass += m.mass;
  }
  EXPECT_GT(truth_mass, 0.2);
  EXPECT_GT(twin_mass, 0.2);
}

TEST(ParticleFilterInitialParticles, TheFirstUpdateWeighsTheLargerCloudThenKeepsNumParticles) {
  KidnapWorld world;
  ParticleFilterOptions options;
  options.num_particles = 1000;
  options.initial_particles = 50000;
  options.likelihood.gain = 3.0;
  options.likelihood.tempering_exponent = 0.0;
  ParticleFilter filter(options, world.map, std::mt19937_64{5}, FloorPlan({0, 0}, {10, 10}, 0.1));
  EXPECT_EQ(filter.num_particles(), 50000);
  std::vector<BearingHeatmap> heatmaps;
  for (int c = 1; c <= 3; ++c) heatmaps.push_back(filter.ExpectedHeatmap(world.truth, c, 360));
  const ParticleFilterSummary first = filter.Update(heatmaps);
  EXPECT_TRUE(first.resampled);
  EXPECT_EQ(first.num_particles, 1000);
  EXPECT_EQ(filter.num_particles(), 1000);
  const PoseError error = ComputePoseError(first.estimate, world.truth);
  EXPECT_LT(error.position_m, 0.5);
  EXPECT_LT(RadToDeg(error.heading), 5.0);
  // A re-initialization draws the larger cloud again.
  filter.InitializeUniform();
  EXPECT_EQ(filter.num_particles(), 50000);
}

std::string ErrorOf(const ParticleFilterOptions& options, const ObjectMap& map) {
  try {
    ParticleFilter filter(options, map, std::mt19937_64{1});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParticleFilterInput, RejectsZeroOrNegativeParticlesWithExactMessages) {
  const ObjectMap map = MapOf(1, {{1, {0, 0}}});
  ParticleFilterOptions options;
  options.num_particles = 0;
  options.kld.min_particles = 1;
  EXPECT_EQ(ErrorOf(options, map), "ParticleFilterOptions.num_particles = 0: must be > 0");
  options.num_particles = -5;
  EXPECT_EQ(ErrorOf(options, map), "ParticleFilterOptions.num_particles = -5: must be > 0");
}

TEST(ParticleFilterInput, RejectsAFirstCloudSmallerThanNumParticles) {
  const ObjectMap map = MapOf(1, {{1, {0, 0}}});
  ParticleFilterOptions options;
  options.num_particles = 1000;
  options.initial_particles = 10;
  EXPECT_EQ(ErrorOf(options, map),
            "ParticleFilterOptions.initial_particles = 10: must be 0 (num_particles) or >= "
            "num_particles (1000)");
}

TEST(ParticleFilterInput, RejectsNonPositiveSigmaAndListsEveryViolation) {
  const ObjectMap map = MapOf(1, {{1, {0, 0}}});
  ParticleFilterOptions options;
  options.likelihood.sigma = 0.0;
  EXPECT_EQ(ErrorOf(options, map),
            "ParticleFilterOptions.likelihood.sigma = 0: must be > 0 (radians)");
  options.likelihood.sigma = -0.1;
  options.visibility.range_m = 0.0;
  options.resampling.ess_fraction = 1.5;
  EXPECT_EQ(ErrorOf(options, map),
            "ParticleFilterOptions.likelihood.sigma = -0.1: must be > 0 (radians)\n"
            "ParticleFilterOptions.visibility.range_m = 0: must be > 0 (metres)\n"
            "ParticleFilterOptions.resampling.ess_fraction = 1.5: must be in (0, 1]");
}

TEST(ParticleFilterInput, NestedOptionsReportEveryViolationWithDottedNames) {
  ParticleFilterOptions options;
  options.motion.sigma_w_radps = -1.0;
  options.injection.fraction = -1.0;
  options.injection.alpha_slow = 0.5;
  options.injection.alpha_fast = 0.1;
  options.sensor_reset.num_modes = 0;
  options.kld.enabled = true;
  options.kld.min_particles = 20000;
  options.modes.min_mass = 0.0;
  EXPECT_EQ(options.Validate(),
            "ParticleFilterOptions.motion.sigma_w_radps = -1: must be >= 0 (rad/s)\n"
            "ParticleFilterOptions.injection.fraction = -1: must be in [0, 1)\n"
            "ParticleFilterOptions.injection.alpha_fast = 0.1: must be > alpha_slow (0.5)\n"
            "ParticleFilterOptions.sensor_reset.num_modes = 0: must be >= 1\n"
            "ParticleFilterOptions.kld.min_particles = 20000: must be <= num_particles (10000)\n"
            "ParticleFilterOptions.modes.min_mass = 0: must be in (0, 1]\n");
  // Each part validates on its own too, under the name it is given.
  EXPECT_EQ(options.injection.Validate(),
            "InjectionOptions.fraction = -1: must be in [0, 1)\n"
            "InjectionOptions.alpha_fast = 0.1: must be > alpha_slow (0.5)\n");
  EXPECT_EQ(ParticleFilterOptions{}.Validate(), "");
}

TEST(ParticleFilterInput, RejectsAMapWithoutLandmarks) {
  ObjectMap map;
  map.class_names = {"clock"};
  EXPECT_EQ(ErrorOf(ParticleFilterOptions{}, map),
            "ObjectMap: no landmarks: the particle filter needs at least one");
}

TEST(ParticleFilterInput, RejectsAHeatmapOfAClassNotInTheMap) {
  ParticleFilterOptions options;
  options.num_particles = 10;
  ParticleFilter filter(options, MapOf(1, {{1, {0, 0}}}), std::mt19937_64{1});
  try {
    filter.Update({BearingHeatmap(1, 360), BearingHeatmap(2, 360)});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "heatmaps[1].class_id = 2: a class of the map, in [1, 1]");
  }
}

}  // namespace
}  // namespace semloc::localization
