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

// A pilaster on a wall at x = 10 (shaft x 9.0..10, floor to 24 m), its base reaching 0.3 m
// further into the room up to 1.5 m, and in front of it a booth wall (x 5.0..5.1, y -1..1,
// 3.2 m high) with a trashcan behind it, like the station's.
FloorPlan RoomWithPilasterAndBooth() {
  const std::vector<Occluder> occluders = {
      {BoxPolygon({9.5, 5}, {1.0, 1.6}, 0.0), 0.0, 24.0},
      {BoxPolygon({8.85, 5}, {0.3, 2.0}, 0.0), 0.0, 1.5},
      {BoxPolygon({5.05, 2}, {0.1, 2.0}, 0.0), 0.0, 3.2},
  };
  return FloorPlan({0, 0}, {10, 10}, 0.1, {}, 0.25, occluders);
}

TEST(FloorPlan, ClockHighOnAPilasterShowsOverItsBaseThatHidesWhatStandsBehindIt) {
  const FloorPlan plan = RoomWithPilasterAndBooth();
  ASSERT_TRUE(plan.has_occluder_layers());
  // Camera 1.6 m up, 8 m along the wall-parallel direction and 3 m out: the ray to the clock
  // (mounted on the shaft's face at x = 9.0, 5.5 m up) crosses the base's cells at ~5 m.
  const Eigen::Vector3d eye(2.0, 3.0, 1.6);
  EXPECT_TRUE(plan.LineOfSight3d(eye, {9.0, 5.0, 5.5}, 0.3));
  // The same line 1 m up (a poster low on the pilaster) is blocked by the base.
  EXPECT_FALSE(plan.LineOfSight3d(eye, {9.0, 5.0, 1.0}, 0.3));
}

TEST(FloorPlan, BoothWallHidesATrashcanBehindItButNotAClockAboveIt) {
  const FloorPlan plan = RoomWithPilasterAndBooth();
  const Eigen::Vector3d eye(1.0, 2.0, 1.6);
  EXPECT_FALSE(plan.LineOfSight3d(eye, {7.0, 2.0, 0.45}, 0.3));  // trashcan behind the wall.
  EXPECT_FALSE(plan.LineOfSight3d(eye, {7.0, 2.0, 0.81}, 0.3));  // its top too.
  // 5.5 m up, 6 m away: the ray is 4.5 m up over the 3.2 m wall.
  EXPECT_TRUE(plan.LineOfSight3d(eye, {7.0, 2.0, 5.5}, 0.3));
  // Without layers the 3D test is the 2D one: nothing on this floor plan blocks.
  const FloorPlan flat({0, 0}, {10, 10}, 0.1);
  EXPECT_FALSE(flat.has_occluder_layers());
  EXPECT_TRUE(flat.LineOfSight3d(eye, {7.0, 2.0, 0.45}, 0.3));
}

TEST(FloorPlan, RejectsBadOccluderLayers) {
  try {
    FloorPlan({0, 0}, {10, 10}, 0.1, {}, 0.0, {{BoxPolygon({5, 5}, {1, 1}, 0.0), 2.0, 1.0}});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("FloorPlan.layer_height_m = 0: must be > 0"));
    EXPECT_THAT(e.what(), HasSubstr("FloorPlan.occluders[0]"));
  }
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
