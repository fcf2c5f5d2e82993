#include "localization/floor_plan.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace semloc::localization {
namespace {

using ::testing::HasSubstr;

FloorPlan RoomWithPillar() {
  return FloorPlan({0, 0}, {10, 10}, 0.1, {BoxPolygon({5, 5}, {2, 2}, 0.0)});
}

TEST(FloorPlan, MarksCellsInsideTheBoxOccupiedAndTheRestFree) {
  const FloorPlan plan = RoomWithPillar();
  EXPECT_FALSE(plan.IsFree({5.0, 5.0}));
  EXPECT_FALSE(plan.IsFree({4.05, 5.95}));
  EXPECT_TRUE(plan.IsFree({3.95, 5.0}));
  EXPECT_FALSE(plan.IsFree({-0.1, 5.0}));
  EXPECT_EQ(plan.num_free_cells(), 100 * 100 - 20 * 20);
}

TEST(FloorPlan, PillarBlocksTheLineOfSightButNotAroundIt) {
  const FloorPlan plan = RoomWithPillar();
  EXPECT_FALSE(plan.LineOfSight({1, 5}, {9, 5}, 0.0));
  EXPECT_TRUE(plan.LineOfSight({1, 1}, {9, 1}, 0.0));
  // A landmark on the pillar's face is visible from its side.
  EXPECT_TRUE(plan.LineOfSight({1, 5}, {4.1, 5}, 0.3));
}

TEST(FloorPlan, SamplesOnlyFreeCells) {
  const FloorPlan plan = RoomWithPillar();
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20000; ++i) ASSERT_TRUE(plan.IsFree(plan.SampleFree(rng)));
}

TEST(FloorPlan, RejectsBadInputListingEveryProblem) {
  try {
    FloorPlan({0, 0}, {0, 10}, 0.0, {{{0, 0}, {1, 1}}});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 3u);
    EXPECT_THAT(e.what(), HasSubstr("FloorPlan.resolution_m = 0: must be > 0 (metres)"));
    EXPECT_THAT(e.what(), HasSubstr("FloorPlan.obstacles[0] = 2 vertices"));
  }
}

}  // namespace
}  // namespace semloc::localization
