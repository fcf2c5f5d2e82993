// The ambiguity oracle on the shipped station: its free floor and the renderer's lines of sight.
#include "stress/scene_oracle.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "scenes/scene.h"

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

}  // namespace
}  // namespace semloc::stress
