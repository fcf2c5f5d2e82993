#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "core/angles.h"
#include "core/error.h"
#include "sim/laser.h"
#include "tests/support/box_room.h"

namespace semloc::sim {
namespace {

using testing::AnalyticRange;
using testing::BoxRoomScene;
using testing::DistanceToSurfaces;
using ::testing::HasSubstr;

constexpr double kMillimetre = 1e-3;
const Pose2 kRoomPose{.x = 2.0, .y = 1.5, .yaw = 0.3};

// The box room's World and a scanner over it, built once for the suite.
class BoxRoom : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new World(BoxRoomScene());
    scanner_ = new LaserScanner(*world_);
  }
  static void TearDownTestSuite() {
    delete scanner_;
    delete world_;
  }
  static World* world_;
  static LaserScanner* scanner_;
};
World* BoxRoom::world_ = nullptr;
LaserScanner* BoxRoom::scanner_ = nullptr;

// A full-circle planar laser with 10,000 beams, the sample for the noise statistics.
PlanarLaserModel DenseRing() {
  PlanarLaserModel model;
  model.fov = kTwoPi;
  model.angular_resolution = kTwoPi / 10000;
  model.mount_height_m = 0.5;
  return model;
}

// Analytic range of a scan point, from its origin and direction in the scan frame.
double Analytic(const LaserPoint& point, const Pose2& T_world_scan) {
  const Eigen::Vector2d o = T_world_scan.TransformPoint(point.origin.cast<double>().head<2>());
  const double c = std::cos(T_world_scan.yaw);
  const double s = std::sin(T_world_scan.yaw);
  const Eigen::Vector3d d = point.direction.cast<double>();
  return AnalyticRange(
      Eigen::Vector3d(o.x(), o.y(), point.origin.z()),
      Eigen::Vector3d(c * d.x() - s * d.y(), s * d.x() + c * d.y(), d.z()).normalized());
}

// The largest |range - analytic range| over a scan; infinite if a ray missed (every ray of a
// closed room hits).
double WorstAnalyticError(const LaserScan& scan, const Pose2& T_world_scan) {
  double worst = 0.0;
  for (const LaserPoint& point : scan.points) {
    if (point.status != LaserReturn::kHit) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, std::abs(point.range - Analytic(point, T_world_scan)));
  }
  return worst;
}

void ExpectSameScan(const LaserScan& a, const LaserScan& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  ASSERT_EQ(a.points.size(), b.points.size());
  EXPECT_EQ(testing::CountDifferingPoints(a, b), 0);
}

TEST_F(BoxRoom, PlanarRangesEqualTheAnalyticValuesWithinAMillimetre) {
  std::mt19937_64 rng(1);
  const LaserScan scan = scanner_->Scan(DenseRing(), kRoomPose, rng);
  ASSERT_EQ(scan.width, 10000);
  ASSERT_EQ(scan.height, 1);
  EXPECT_EQ(scan.Validate(), "");
  EXPECT_LT(WorstAnalyticError(scan, kRoomPose), kMillimetre);
}

TEST_F(BoxRoom, PlanarBeamsRunRightToLeftFromMinusHalfTheFieldOfView) {
  PlanarLaserModel model;  // 270 deg at 0.25 deg.
  ASSERT_EQ(model.NumBeams(), 1081);
  std::mt19937_64 rng(1);
  const LaserScan scan = scanner_->Scan(model, kRoomPose, rng);
  const auto bearing = [&](int i) {
    return std::atan2(scan.points[i].direction.y(), scan.points[i].direction.x());
  };
  EXPECT_NEAR(bearing(0), DegToRad(-135.0), 1e-6);
  EXPECT_NEAR(bearing(540), 0.0, 1e-6);
  EXPECT_NEAR(bearing(1080), DegToRad(135.0), 1e-6);
  for (const LaserPoint& point : scan.points) EXPECT_FLOAT_EQ(point.origin.z(), 0.3f);
}

TEST_F(BoxRoom, RangeNoiseHasTheConfiguredStandardDeviation) {
  PlanarLaserModel model = DenseRing();
  model.noise.range_sigma_m = 0.02;
  std::mt19937_64 rng(7);
  const LaserScan scan = scanner_->Scan(model, kRoomPose, rng);
  double sum = 0.0;
  double sum_sq = 0.0;
  int n = 0;
  for (const LaserPoint& point : scan.points) {
    ASSERT_EQ(point.status, LaserReturn::kHit);
    const double error = point.range - Analytic(point, kRoomPose);
    sum += error;
    sum_sq += error * error;
    ++n;
  }
  ASSERT_EQ(n, 10000);
  const double mean = sum / n;
  const double std = std::sqrt((sum_sq - n * mean * mean) / (n - 1));
  EXPECT_NEAR(std, 0.02, 0.002);   // within 10 % of sigma.
  EXPECT_NEAR(mean, 0.0, 0.0008);  // four standard errors of the mean.
}

TEST_F(BoxRoom, DropoutAndMaxRangeRatesMatchTheConfiguredProbabilities) {
  PlanarLaserModel model = DenseRing();
  model.noise.dropout_probability = 0.1;
  model.noise.max_range_probability = 0.05;
  std::mt19937_64 rng(11);
  const LaserScan scan = scanner_->Scan(model, kRoomPose, rng);
  int dropouts = 0;
  int max_range = 0;
  for (const LaserPoint& point : scan.points) {
    if (point.status == LaserReturn::kDropout) {
      ++dropouts;
      EXPECT_TRUE(std::isinf(point.range));
      EXPECT_TRUE(point.xyz.array().isNaN().all());
    }
    if (point.status == LaserReturn::kMaxRange) {
      ++max_range;
      EXPECT_EQ(point.range, static_cast<float>(model.range.max_range_m));
    }
  }
  EXPECT_NEAR(dropouts / 10000.0, 0.1, 0.01);
  EXPECT_NEAR(max_range / 10000.0, 0.05, 0.01);
}

TEST_F(BoxRoom, MissingReturnsReportMaxRangeWhenAsked) {
  PlanarLaserModel model = DenseRing();
  model.range.max_range_m = 2.0;  // the far walls are out of range.
  model.noise.no_return_as_max_range = true;
  std::mt19937_64 rng(3);
  const LaserScan scan = scanner_->Scan(model, kRoomPose, rng);
  int no_hit = 0;
  for (const LaserPoint& point : scan.points) {
    if (point.status != LaserReturn::kNoHit) continue;
    ++no_hit;
    EXPECT_EQ(point.range, 2.0f);
    EXPECT_TRUE(point.xyz.allFinite());
    EXPECT_TRUE(std::isinf(point.true_range));
  }
  EXPECT_GT(no_hit, 1000);
  EXPECT_EQ(scan.Validate(), "");
}

TEST_F(BoxRoom, AngularJitterMovesTheCastBeamButNotTheReportedDirection) {
  PlanarLaserModel model = DenseRing();
  model.noise.angular_jitter_sigma = DegToRad(1.0);
  std::mt19937_64 rng(5);
  const LaserScan jittered = scanner_->Scan(model, kRoomPose, rng);
  const LaserScan exact = scanner_->Scan(DenseRing(), kRoomPose, rng);
  int moved = 0;
  for (std::size_t i = 0; i < exact.points.size(); ++i) {
    EXPECT_TRUE(jittered.points[i].direction.isApprox(exact.points[i].direction, 1e-6f));
    if (std::abs(jittered.points[i].true_range - exact.points[i].true_range) > kMillimetre) {
      ++moved;
    }
  }
  EXPECT_GT(moved, 8000);  // grazing walls; 1 deg barely changes ranges near the normal.
}

TEST_F(BoxRoom, TheSameSeedGivesTheSameScanOnAnyNumberOfThreads) {
  // 65,536 beams: enough for the scanner to use both threads.
  SpinningLaserModel model;
  model.mount_height_m = 1.5;
  model.noise = LaserNoise{.range_sigma_m = 0.01,
                           .dropout_probability = 0.05,
                           .max_range_probability = 0.01,
                           .angular_jitter_sigma = 0.002};
  const LaserScanner one_thread(*world_, LaserScannerOptions{.num_threads = 1});
  const LaserScanner two_threads(*world_, LaserScannerOptions{.num_threads = 2});
  std::mt19937_64 rng_a(42);
  std::mt19937_64 rng_b(42);
  const LaserScan a = one_thread.Scan(model, kRoomPose, rng_a);
  const LaserScan b = two_threads.Scan(model, kRoomPose, rng_b);
  ExpectSameScan(a, b);
  EXPECT_EQ(rng_a(), rng_b());  // both advanced by one draw.
  std::mt19937_64 rng_c(43);
  const LaserScan c = two_threads.Scan(model, kRoomPose, rng_c);
  int different = 0;
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    if (!testing::SameBits(a.points[i].range, c.points[i].range)) ++different;
  }
  EXPECT_GT(different, 0.9 * a.points.size());
}

TEST_F(BoxRoom, SpinningRangesEqualTheAnalyticValuesWithinAMillimetre) {
  SpinningLaserModel model;
  model.beams = 16;
  model.columns = 360;
  model.min_elevation = DegToRad(-60.0);
  model.max_elevation = DegToRad(60.0);
  model.mount_height_m = 1.5;
  std::mt19937_64 rng(1);
  const LaserScan scan = scanner_->Scan(model, kRoomPose, rng);
  ASSERT_EQ(scan.width, 360);
  ASSERT_EQ(scan.height, 16);
  EXPECT_EQ(scan.Validate(), "");
  EXPECT_LT(WorstAnalyticError(scan, kRoomPose), kMillimetre);
  // Row 0 is the top laser; column 0 looks just left of straight back, like panorama column 0.
  EXPECT_NEAR(std::asin(scan.at(0, 0).direction.z()), DegToRad(60.0), 1e-6);
  EXPECT_NEAR(std::asin(scan.at(15, 0).direction.z()), DegToRad(-60.0), 1e-6);
  EXPECT_NEAR(std::atan2(scan.at(0, 0).direction.y(), scan.at(0, 0).direction.x()),
              kPi - kTwoPi * 0.5 / 360, 1e-6);
  EXPECT_NEAR(scan.at(0, 180).time, 0.05, 1e-6);  // half a revolution at 10 Hz.
}

TEST_F(BoxRoom, TiltingLaserSweepsSeed002ScanlinesWithPerBeamTimes) {
  const TiltingLaserModel model;  // 0.5 deg, 75 lines/s, 37.5 deg/s, pan -30..30 deg.
  std::mt19937_64 rng(1);
  const LaserScan scan = scanner_->Scan(model, kRoomPose, rng);
  ASSERT_EQ(scan.width, 121);   // one scanline per 0.5 deg of pan.
  ASSERT_EQ(scan.height, 121);  // -40..20 deg at 0.5 deg.
  EXPECT_NEAR(model.ScanDuration(), 121.0 / 75.0, 1e-12);
  for (int line = 0; line < scan.width; ++line) {
    const LaserPoint& top = scan.at(0, line);
    EXPECT_NEAR(top.time, line / 75.0, 1e-6);
    EXPECT_NEAR(std::atan2(top.direction.y(), top.direction.x()), DegToRad(-30.0 + 0.5 * line),
                1e-5);
    for (int row = 1; row < scan.height; ++row) {
      EXPECT_GT(scan.at(row, line).time, scan.at(row - 1, line).time);
    }
  }
  EXPECT_NEAR(std::asin(scan.at(0, 0).direction.z()), DegToRad(20.0), 1e-6);
  EXPECT_NEAR(std::asin(scan.at(120, 0).direction.z()), DegToRad(-40.0), 1e-6);
}

TEST_F(BoxRoom, PointsOfAScanTakenWhileMovingLieOnTheSurfaces) {
  const TiltingLaserModel model;
  // 1.6 s sweep while driving 0.8 m forward and turning 20 deg.
  const Pose2 start{.x = 1.0, .y = 1.0, .yaw = 0.4};
  const Pose2 end{.x = 1.0 + 0.8 * std::cos(0.4), .y = 1.0 + 0.8 * std::sin(0.4), .yaw = 0.75};
  std::mt19937_64 rng(1);
  const LaserScan moving = scanner_->Scan(model, start, end, rng);
  const LaserScan still = scanner_->Scan(model, start, rng);
  EXPECT_EQ(moving.Validate(), "");
  double worst = 0.0;
  int hits = 0;
  for (const LaserPoint& point : moving.points) {
    if (point.status != LaserReturn::kHit) continue;
    ++hits;
    const Eigen::Vector2d xy = start.TransformPoint(point.xyz.cast<double>().head<2>());
    worst = std::max(worst, DistanceToSurfaces(Eigen::Vector3d(xy.x(), xy.y(), point.xyz.z())));
  }
  EXPECT_EQ(hits, moving.width * moving.height);
  EXPECT_LT(worst, kMillimetre);
  // The last scanline was fired from the end pose, 0.8 m ahead of the start.
  const LaserPoint& last = moving.at(0, moving.width - 1);
  EXPECT_NEAR(last.origin.x(), 0.8 * (1.0 - 1.0 / 121), 0.01);
  EXPECT_GT((last.xyz - still.at(0, still.width - 1).xyz).norm(), 0.05);
}

TEST_F(BoxRoom, InvalidModelsAreRejectedWithEveryViolation) {
  PlanarLaserModel model;
  model.angular_resolution = 0.0;
  model.range.max_range_m = -1.0;
  model.noise.dropout_probability = 2.0;
  std::mt19937_64 rng(1);
  try {
    scanner_->Scan(model, kRoomPose, rng);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.problems().size(), 4u) << error.what();
    EXPECT_THAT(error.what(), HasSubstr("PlanarLaserModel.resolution_deg = 0: must be > 0"));
    EXPECT_THAT(error.what(), HasSubstr("PlanarLaserModel.max_range_m = -1"));
    EXPECT_THAT(error.what(), HasSubstr("PlanarLaserModel.noise.dropout_probability = 2"));
  }
  EXPECT_THROW(LaserScanner(*world_, LaserScannerOptions{.num_threads = 0}), InputError);
}

TEST(InterpolatePose, TurnsTheShortWayAcrossThePiSeam) {
  const Pose2 start{.x = 0.0, .y = 0.0, .yaw = DegToRad(170.0)};
  const Pose2 end{.x = 2.0, .y = -2.0, .yaw = DegToRad(-170.0)};
  const Pose2 mid = InterpolatePose(start, end, 0.5);
  EXPECT_DOUBLE_EQ(mid.x, 1.0);
  EXPECT_DOUBLE_EQ(mid.y, -1.0);
  EXPECT_NEAR(std::abs(mid.yaw), kPi, 1e-12);
}

}  // namespace
}  // namespace semloc::sim
