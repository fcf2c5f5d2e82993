// The ambiguity oracle on the shipped station: its free floor and the renderer's lines of sight.
#include "stress/scene_oracle.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "core/angles.h"
#include "scenes/scene.h"
#include "stress/transforms.h"

namespace semloc::stress {
namespace {

TEST(SceneOracle, TheShippedStationIsNotAmbiguousAlongItsPath) {
  const scenes::SceneDescription station =
      scenes::LoadScene(std::filesystem::path(SEMLOC_SOURCE_DIR) / "scenes/station.yaml");
  SceneOracleOptions options;
  options.oracle.cell_m = 0.25;
  const AmbiguityOracle oracle = MakeSceneOracle(station, options);
  EXPECT_GT(oracle.free_cells().size(), 5000u);
  const std::vector<Pose2> path = station.TrajectoryFramePoses();
  ASSERT_GT(path.size(), 10u);
  std::vector<Pose2> first(path.begin(), path.begin() + 10);
  const PathAmbiguitySummary s = oracle.AlongPath(first);
  for (size_t k = 0; k < s.steps.size(); ++k) {
    EXPECT_EQ(s.steps[k].history_far_clusters, 0) << "step " << k;
  }
  EXPECT_EQ(s.disambiguated_at, 0);
  // The truth itself is found: its own observation matches.
  const AliasSet at_start = oracle.Aliases(path[0]);
  ASSERT_FALSE(at_start.clusters.empty());
  EXPECT_LT(at_start.spread_m, 1.5);
}

TEST(SceneOracle, TheSymmetrizedStationHasTheHalfTurnAlias) {
  const scenes::SceneDescription station =
      scenes::LoadScene(std::filesystem::path(SEMLOC_SOURCE_DIR) / "scenes/station.yaml");
  const Eigen::Vector2d centre(44.0, 20.5);
  const scenes::SceneDescription symmetric = Symmetrize(station, centre);
  // Every landmark has a twin of its class half a turn round.
  for (const scenes::ObjectInstance& o : symmetric.objects) {
    const Eigen::Vector2d twin = 2.0 * centre - o.placement.xyz.head<2>();
    bool found = false;
    for (const scenes::ObjectInstance& p : symmetric.objects) {
      found = found ||
              (p.class_name == o.class_name && (p.placement.xyz.head<2>() - twin).norm() < 1e-9);
    }
    EXPECT_TRUE(found) << o.class_name << " " << o.instance_id;
  }
  SceneOracleOptions options;
  options.oracle.cell_m = 0.25;
  const AmbiguityOracle oracle = MakeSceneOracle(symmetric, options);
  const Pose2 truth = symmetric.TrajectoryFramePoses()[2];
  const AliasSet set = oracle.Aliases(truth);
  EXPECT_TRUE(set.ambiguous());
  const Pose2 twin{2 * centre.x() - truth.x, 2 * centre.y() - truth.y, WrapAngle(truth.yaw + kPi)};
  double nearest = 1e9;
  for (const Pose2& c : set.clusters)
    nearest = std::min(nearest, std::hypot(c.x - twin.x, c.y - twin.y));
  EXPECT_LT(nearest, 0.3);
}

}  // namespace
}  // namespace semloc::stress
