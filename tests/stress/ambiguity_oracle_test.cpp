#include "stress/ambiguity_oracle.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.h"
#include "core/error.h"

namespace semloc::stress {
namespace {

// N x M identical landmarks ("pillar") `spacing` apart, centred on (6, 6), plus optional extra
// landmarks of a second class ("kiosk").
ObjectMap Lattice(int n, int m, double spacing, const std::vector<Eigen::Vector2d>& kiosks = {}) {
  ObjectMap map;
  map.class_names = {"pillar", "kiosk"};
  int id = 1;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      Landmark l;
      l.instance_id = id++;
      l.class_id = 1;
      l.xyz_world = Eigen::Vector3d(6.0 + spacing * (i - (n - 1) / 2.0),
                                    6.0 + spacing * (j - (m - 1) / 2.0), 1.0);
      map.landmarks.push_back(l);
    }
  }
  for (const Eigen::Vector2d& k : kiosks) {
    Landmark l;
    l.instance_id = id++;
    l.class_id = 2;
    l.xyz_world = Eigen::Vector3d(k.x(), k.y(), 1.0);
    map.landmarks.push_back(l);
  }
  return map;
}

// The 12 x 12 m floor on a 0.2 m grid, away from the landmarks themselves.
std::vector<Eigen::Vector2d> Floor(const ObjectMap& map) {
  std::vector<Eigen::Vector2d> cells;
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 60; ++j) {
      const Eigen::Vector2d c(0.1 + 0.2 * i, 0.1 + 0.2 * j);
      bool clear = true;
      for (const Landmark& l : map.landmarks)
        clear = clear && (l.xyz_world.head<2>() - c).norm() > 0.3;
      if (clear) cells.push_back(c);
    }
  }
  return cells;
}

AmbiguityOracleOptions Coarse() {
  AmbiguityOracleOptions o;
  o.cell_m = 0.2;
  o.bearing_tolerance_deg = 3.0;
  return o;
}

VisibilityFn Everywhere() {
  return [](const Eigen::Vector2d&, const Landmark&) { return true; };
}

// `pose` rotated by `angle` about (6, 6).
Pose2 RotatedAboutCentre(const Pose2& pose, double angle) {
  const Eigen::Vector2d d(pose.x - 6.0, pose.y - 6.0);
  const Eigen::Vector2d r(std::cos(angle) * d.x() - std::sin(angle) * d.y(),
                          std::sin(angle) * d.x() + std::cos(angle) * d.y());
  return {6.0 + r.x(), 6.0 + r.y(), WrapAngle(pose.yaw + angle)};
}

// Each of the lattice's rotational symmetries maps the truth onto one cluster: the alias count
// is the symmetry count, found where the rotation puts the pose.
void ExpectSymmetryAliases(const ObjectMap& map, int symmetries) {
  const AmbiguityOracle oracle(map, Floor(map), Everywhere(), Coarse());
  const Pose2 truth{7.3, 4.9, DegToRad(20.0)};
  const AliasSet set = oracle.Aliases(truth);
  ASSERT_EQ(static_cast<int>(set.clusters.size()), symmetries);
  EXPECT_EQ(set.far_clusters, symmetries - 1);
  for (int k = 0; k < symmetries; ++k) {
    const Pose2 expected = RotatedAboutCentre(truth, kTwoPi * k / symmetries);
    double nearest = 1e9, yaw_error = 0.0;
    for (const Pose2& c : set.clusters) {
      const double d = std::hypot(c.x - expected.x, c.y - expected.y);
      if (d < nearest) nearest = d, yaw_error = std::abs(WrapAngle(c.yaw - expected.yaw));
    }
    EXPECT_LT(nearest, 0.02) << "symmetry " << k;
    EXPECT_LT(RadToDeg(yaw_error), 0.5) << "symmetry " << k;
  }
}

TEST(AmbiguityOracle, ASquareLatticeHasFourAliasesOneRectangularTwo) {
  ExpectSymmetryAliases(Lattice(3, 3, 4.0), 4);  // rotations by 0, 90, 180, 270 degrees.
  ExpectSymmetryAliases(Lattice(2, 3, 4.0), 2);  // 0 and 180.
}

TEST(AmbiguityOracle, AUniqueLandmarkOffTheCentreLeavesOnlyTheTruth) {
  const ObjectMap map = Lattice(3, 3, 4.0, {{9.0, 7.0}});
  const AmbiguityOracle oracle(map, Floor(map), Everywhere(), Coarse());
  const AliasSet set = oracle.Aliases({7.3, 4.9, DegToRad(20.0)});
  EXPECT_EQ(set.clusters.size(), 1u);
  EXPECT_FALSE(set.ambiguous());
  EXPECT_LT(set.spread_m, 0.5);
}

TEST(AmbiguityOracle, AnObservationMatchesItselfRotatedOnlyWithinTheTolerance) {
  const ObjectMap map = Lattice(2, 2, 4.0);
  const AmbiguityOracle oracle(map, Floor(map), Everywhere(), Coarse());
  const PerfectObservation a = oracle.Observe({5.0, 5.5, 0.3});
  EXPECT_TRUE(oracle.Matches(a, oracle.Observe({5.0, 5.5, 0.3 + DegToRad(2.0)})));
  EXPECT_FALSE(oracle.Matches(a, oracle.Observe({5.0, 5.5, 0.3 + DegToRad(4.0)})));
  EXPECT_EQ(a.sightings.size(), 4u);
}

TEST(AmbiguityOracle, APathPastAUniqueLandmarkIsDisambiguatedFromThenOn) {
  // The 2 x 3 lattice is symmetric under a half turn; a kiosk seen only within 2.5 m breaks it
  // for good once the robot has passed it.
  const ObjectMap map = Lattice(2, 3, 4.0, {{3.0, 2.0}});
  const VisibilityFn visible = [](const Eigen::Vector2d& at, const Landmark& l) {
    return l.class_id == 1 || (l.xyz_world.head<2>() - at).norm() < 2.5;
  };
  const AmbiguityOracle oracle(map, Floor(map), visible, Coarse());
  std::vector<Pose2> path;
  for (int k = 0; k < 12; ++k) path.push_back({0.5 + 0.5 * k, 3.5, 0.0});  // past the kiosk.
  const PathAmbiguitySummary s = oracle.AlongPath(path);
  ASSERT_EQ(s.steps.size(), 12u);
  EXPECT_GT(s.steps[0].single_frame_far_clusters, 0);   // kiosk out of reach: a half-turn alias.
  EXPECT_EQ(s.steps[3].single_frame_far_clusters, 0);   // (3.0, 3.5): kiosk 1.5 m away.
  EXPECT_GT(s.steps[11].single_frame_far_clusters, 0);  // out of reach again, ...
  EXPECT_EQ(s.steps[11].history_far_clusters, 0);       // ... but the path remembers.
  EXPECT_GT(s.ambiguous_fraction, 0.2);
  EXPECT_GT(s.disambiguated_at, 0);
  EXPECT_LE(s.disambiguated_at, 5);
}

TEST(AmbiguityOracle, AFullySymmetricWorldStaysAmbiguousAlongAnyPath) {
  const ObjectMap map = Lattice(2, 3, 4.0);
  const AmbiguityOracle oracle(map, Floor(map), Everywhere(), Coarse());
  std::vector<Pose2> path;
  for (int k = 0; k < 6; ++k) path.push_back({2.0 + 0.6 * k, 3.0 + 0.2 * k, 0.4});
  const PathAmbiguitySummary s = oracle.AlongPath(path);
  for (const PathAmbiguity& step : s.steps) EXPECT_EQ(step.history_far_clusters, 1);
  EXPECT_EQ(s.ambiguous_fraction, 1.0);
  EXPECT_EQ(s.disambiguated_at, 6);
}

TEST(AmbiguityOracle, RefusesBadOptionsAnEmptyMapAndNoFloor) {
  AmbiguityOracleOptions bad;
  bad.cell_m = 0.0;
  bad.bearing_tolerance_deg = -1.0;
  const ObjectMap map = Lattice(2, 2, 4.0);
  EXPECT_THAT([&] { AmbiguityOracle(map, Floor(map), Everywhere(), bad); },
              ::testing::ThrowsMessage<InputError>(::testing::AllOf(
                  ::testing::HasSubstr("AmbiguityOracleOptions.cell_m = 0: must be > 0"),
                  ::testing::HasSubstr("AmbiguityOracleOptions.bearing_tolerance_deg = -1"))));
  ObjectMap empty;
  empty.class_names = {"pillar"};
  EXPECT_THAT([&] { AmbiguityOracle(empty, Floor(map), Everywhere()); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("no landmark")));
  EXPECT_THAT([&] { AmbiguityOracle(map, {}, Everywhere()); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("no free floor cell")));
}

}  // namespace
}  // namespace semloc::stress
