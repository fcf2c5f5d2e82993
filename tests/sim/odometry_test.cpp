#include "sim/odometry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/angles.h"
#include "core/error.h"
#include "core/odometry.h"
#include "scenes/scene.h"
#include "sim/robot.h"

namespace semloc::sim {
namespace {

const char* const kStation = SEMLOC_SOURCE_DIR "/scenes/station.yaml";

// End-pose errors of `runs` noisy dead reckonings of `truth` (x, y, yaw; world frame).
std::vector<Eigen::Vector3d> EndErrors(const Pose2& start, const std::vector<OdometrySample>& truth,
                                       const Pose2& end, const OdometryModel& noise, int runs,
                                       std::uint64_t seed) {
  std::vector<Eigen::Vector3d> errors;
  for (int run = 0; run < runs; ++run) {
    std::mt19937_64 rng(seed + static_cast<std::uint64_t>(run));
    const Pose2 estimate = DeadReckon(start, MeasureOdometry(truth, noise, rng)).back();
    errors.emplace_back(estimate.x - end.x, estimate.y - end.y,
                        AngleDifference(estimate.yaw, end.yaw));
  }
  return errors;
}

Eigen::Vector3d Mean(const std::vector<Eigen::Vector3d>& values) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& value : values) sum += value;
  return sum / static_cast<double>(values.size());
}

Eigen::Matrix3d Covariance(const std::vector<Eigen::Vector3d>& values) {
  const Eigen::Vector3d mean = Mean(values);
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& value : values) sum += (value - mean) * (value - mean).transpose();
  return sum / static_cast<double>(values.size() - 1);
}

// A straight drive along +x: n readings dt apart at speed v.
std::vector<OdometrySample> StraightDrive(int n, double dt, double v) {
  std::vector<OdometrySample> samples = {{0.0, 0.0, 0.0}};
  for (int i = 1; i <= n; ++i) samples.push_back({i * dt, v, 0.0});
  return samples;
}

TEST(PredictMotion, IsExactForStraightDrivesAndTurnsOnTheSpot) {
  const Pose2 start{1.0, 2.0, 0.5};
  const Pose2 straight = PredictMotion(start, 2.0, 0.0, 0.5);
  EXPECT_NEAR(straight.x, 1.0 + std::cos(0.5), 1e-15);
  EXPECT_NEAR(straight.y, 2.0 + std::sin(0.5), 1e-15);
  EXPECT_EQ(straight.yaw, 0.5);
  const Pose2 turn = PredictMotion(start, 0.0, -1.0, 0.25);
  EXPECT_EQ(turn.x, 1.0);
  EXPECT_EQ(turn.y, 2.0);
  EXPECT_NEAR(turn.yaw, 0.25, 1e-15);
}

TEST(DeadReckon, RejectsTimestampsThatDoNotIncrease) {
  const std::vector<OdometrySample> samples = {{0.0, 0, 0}, {1.0, 1, 0}, {1.0, 1, 0}};
  EXPECT_THAT([&] { DeadReckon(Pose2{}, samples); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("odometry[2]")));
}

TEST(OdometryModel, ValidateNamesEveryBadValue) {
  const OdometryModel model{.rate_hz = 0.0, .sigma_v_mps = -1.0, .sigma_w_radps = -2.0};
  EXPECT_THAT(model.Validate(), ::testing::HasSubstr("OdometryModel.rate_hz = 0"));
  EXPECT_THAT(model.Validate(), ::testing::HasSubstr("OdometryModel.sigma_v_mps = -1"));
  EXPECT_THAT(model.Validate(), ::testing::HasSubstr("OdometryModel.sigma_w_radps = -2"));
  EXPECT_EQ(OdometryModel{}.Validate(), "");
}

// Must show: odometry with zero noise reproduces the ground truth exactly.
TEST(Odometry, WithZeroNoiseDeadReckoningReproducesTheStationGroundTruth) {
  const scenes::SceneDescription scene = scenes::LoadScene(kStation);
  // robot_test.cpp checks the footprint.
  const RobotPath path = DriveTrajectory(scene, DriveOptions{.check_collisions = false});
  std::mt19937_64 rng(7);
  const std::vector<OdometrySample> measured =
      MeasureOdometry(path.odometry, OdometryModel{.sigma_v_mps = 0.0, .sigma_w_radps = 0.0}, rng);
  const std::vector<Pose2> poses = DeadReckon(scene.StartPose(), measured);
  ASSERT_EQ(poses.size(), path.odometry_poses.size());
  double worst_position = 0.0, worst_yaw = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    worst_position = std::max(worst_position, std::hypot(poses[i].x - path.odometry_poses[i].x,
                                                         poses[i].y - path.odometry_poses[i].y));
    worst_yaw =
        std::max(worst_yaw, std::abs(AngleDifference(poses[i].yaw, path.odometry_poses[i].yaw)));
  }
  EXPECT_LT(worst_position, 1e-9);
  EXPECT_LT(worst_yaw, 1e-9);
  // 178 m at 2 m spacing: frames at 0, 2, ..., 178 m.
  ASSERT_EQ(path.frames.size(), 90u);
  for (const RobotFrame& frame : path.frames) {
    const Pose2& reckoned = poses[frame.odometry_index];
    EXPECT_NEAR(reckoned.x, frame.T_world_robot.x, 1e-9);
    EXPECT_NEAR(reckoned.y, frame.T_world_robot.y, 1e-9);
    EXPECT_NEAR(AngleDifference(reckoned.yaw, frame.T_world_robot.yaw), 0.0, 1e-9);
  }
}

// The linearised covariance of a straight drive has a closed form: with n readings dt apart,
// the heading error is a sum of n independent dt * dOmega, the along-track error a sum of
// dt * dV, and the cross-track error sum_j v dt^2 (n - j + 1/2) dOmega_j.
TEST(PredictDeadReckoningCovariance, MatchesTheClosedFormOfAStraightDrive) {
  const int n = 200;
  const double dt = 0.1, v = 1.0;
  const OdometryModel noise{.sigma_v_mps = 0.05, .sigma_w_radps = 0.02};
  const Eigen::Matrix3d P =
      PredictDeadReckoningCovariance(Pose2{}, StraightDrive(n, dt, v), noise).back();
  const double sv2 = noise.sigma_v_mps * noise.sigma_v_mps,
               sw2 = noise.sigma_w_radps * noise.sigma_w_radps;
  EXPECT_NEAR(P(0, 0), n * dt * dt * sv2, 1e-12);
  EXPECT_NEAR(P(1, 1), v * v * std::pow(dt, 4) * sw2 * n * (4.0 * n * n - 1.0) / 12.0, 1e-12);
  EXPECT_NEAR(P(2, 2), n * dt * dt * sw2, 1e-12);
  EXPECT_NEAR(P(1, 2), v * std::pow(dt, 3) * sw2 * n * n / 2.0, 1e-12);
  EXPECT_NEAR(P(0, 1), 0.0, 1e-15);
}

// Must show: drift statistics against the model, on a straight 20 m drive where the mean is
// known exactly: E[along-track error] = sum_k v dt (exp(-s_k^2 / 2) - 1) with s_k^2 the
// variance of the k-th step's mid-heading ((k - 3/4) dt^2 sigma_w^2), E[cross-track] = 0.
// 4000 runs: means within 4 standard errors, standard deviations within 6 % of the linearised
// model (the sampling error of a standard deviation over 4000 runs is 1.1 %).
TEST(Odometry, StraightDriveDriftMatchesTheModelInMeanAndSpread) {
  const int n = 200, runs = 4000;
  const double dt = 0.1, v = 1.0;
  const OdometryModel noise{.sigma_v_mps = 0.05, .sigma_w_radps = 0.02};
  const std::vector<OdometrySample> truth = StraightDrive(n, dt, v);
  const Pose2 end{n * dt * v, 0.0, 0.0};
  const std::vector<Eigen::Vector3d> errors = EndErrors(Pose2{}, truth, end, noise, runs, 1000);
  const Eigen::Vector3d mean = Mean(errors);
  const Eigen::Matrix3d sample = Covariance(errors);
  const Eigen::Matrix3d model = PredictDeadReckoningCovariance(Pose2{}, truth, noise).back();

  double expected_along = 0.0;
  for (int k = 1; k <= n; ++k) {
    const double heading_variance =
        (k - 0.75) * dt * dt * noise.sigma_w_radps * noise.sigma_w_radps;
    expected_along += v * dt * (std::exp(-0.5 * heading_variance) - 1.0);
  }
  const Eigen::Vector3d expected_mean(expected_along, 0.0, 0.0);
  for (int i = 0; i < 3; ++i) {
    const double standard_error = std::sqrt(model(i, i) / runs);
    EXPECT_NEAR(mean[i], expected_mean[i], 4.0 * standard_error) << "component " << i;
    EXPECT_NEAR(std::sqrt(sample(i, i)) / std::sqrt(model(i, i)), 1.0, 0.06) << "component " << i;
  }
  // The cross-track error follows the heading error: their correlation is the model's.
  const double model_correlation = model(1, 2) / std::sqrt(model(1, 1) * model(2, 2));
  const double sample_correlation = sample(1, 2) / std::sqrt(sample(1, 1) * sample(2, 2));
  EXPECT_NEAR(sample_correlation, model_correlation, 0.03);
}

// Must show: drift grows with the configured noise as the model says, along the whole
// station path (178 m, five turns). At noise scale 1, 2 and 3 the spread of the end error in
// x, y and yaw over 2000 runs stays within 7 % of the propagated covariance (4.4 sampling
// standard errors), and the RMS end position error grows in proportion to the noise.
TEST(Odometry, StationDriftGrowsWithTheNoiseAsTheModelPredicts) {
  const scenes::SceneDescription scene = scenes::LoadScene(kStation);
  const RobotPath path = DriveTrajectory(scene, DriveOptions{.check_collisions = false});
  const int runs = 2000;
  std::vector<double> rms;
  for (double scale : {1.0, 2.0, 3.0}) {
    const OdometryModel noise{.sigma_v_mps = 0.02 * scale, .sigma_w_radps = 0.004 * scale};
    const Eigen::Matrix3d model =
        PredictDeadReckoningCovariance(scene.StartPose(), path.odometry, noise).back();
    const std::vector<Eigen::Vector3d> errors =
        EndErrors(scene.StartPose(), path.odometry, path.odometry_poses.back(), noise, runs, 5000);
    const Eigen::Matrix3d sample = Covariance(errors);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(std::sqrt(sample(i, i) / model(i, i)), 1.0, 0.07)
          << "scale " << scale << " component " << i;
    }
    double squared = 0.0;
    for (const Eigen::Vector3d& error : errors) squared += error.head<2>().squaredNorm();
    rms.push_back(std::sqrt(squared / runs));
    EXPECT_NEAR(rms.back() / std::sqrt(model(0, 0) + model(1, 1)), 1.0, 0.07) << "scale " << scale;
  }
  // Same seeds draw the same standard normals at every scale, so the ratios are tight.
  EXPECT_NEAR(rms[1] / rms[0], 2.0, 0.1);
  EXPECT_NEAR(rms[2] / rms[0], 3.0, 0.2);
}

}  // namespace
// The faults: slip scales every speed, the bias adds to every turn rate, dropout zeroes that
// share of the readings, and turning them on leaves the noise of the readings as it was.
TEST(Odometry, FaultsScaleBiasAndDropReadings) {
  std::vector<OdometrySample> truth;
  for (int i = 0; i < 2001; ++i) truth.push_back({.timestamp = 0.1 * i, .v = 1.0, .w = 0.1});
  std::mt19937_64 clean_rng(3), faulty_rng(3);
  const OdometryModel clean{.sigma_v_mps = 0.0, .sigma_w_radps = 0.0};
  OdometryModel faulty = clean;
  faulty.slip = 0.1;
  faulty.bias_w_radps = DegToRad(2.0);
  const std::vector<OdometrySample> scaled = MeasureOdometry(truth, faulty, faulty_rng);
  for (std::size_t i = 1; i < scaled.size(); ++i) {
    EXPECT_DOUBLE_EQ(scaled[i].v, 1.1);
    EXPECT_DOUBLE_EQ(scaled[i].w, 0.1 + DegToRad(2.0));
  }
  faulty.dropout = 0.2;
  std::mt19937_64 drop_rng(3);
  const std::vector<OdometrySample> dropped = MeasureOdometry(truth, faulty, drop_rng);
  int lost = 0;
  for (std::size_t i = 1; i < dropped.size(); ++i) lost += dropped[i].v == 0.0;
  EXPECT_NEAR(lost / 2000.0, 0.2, 0.03);
  EXPECT_EQ(MeasureOdometry(truth, clean, clean_rng)[5].v, 1.0);
  OdometryModel bad;
  bad.slip = 1.0;
  bad.dropout = -0.1;
  EXPECT_THAT(bad.Validate(),
              ::testing::HasSubstr("OdometryModel.slip = 1: must be a number in [0, 1)"));
  EXPECT_THAT(bad.Validate(), ::testing::HasSubstr("OdometryModel.dropout = -0.1"));
}

}  // namespace semloc::sim
