#include "harness/floor_plan_builder.h"

#include <gtest/gtest.h>

#include <string>

#include "scenes/scene.h"

namespace semloc::harness {
namespace {

const std::string kStationYaml = std::string(SEMLOC_SOURCE_DIR) + "/scenes/station.yaml";

TEST(FloorPlanBuilder, StationLanesAreFreeAndBoothWallsAndPillarsAreNot) {
  const localization::FloorPlan plan = BuildFloorPlan(scenes::LoadScene(kStationYaml));
  EXPECT_TRUE(plan.IsFree({8, 12}));     // start pose.
  EXPECT_TRUE(plan.IsFree({80, 29}));    // a trajectory corner.
  EXPECT_TRUE(plan.IsFree({49.3, 20}));  // beside the booth's doorway.
  EXPECT_FALSE(plan.IsFree({22, 0.3}));  // inside a pilaster on the south wall.
  EXPECT_FALSE(plan.IsFree({-1, 10}));   // off the floor.
  // The booth's walls block the view of the trashcan hidden in it from the west...
  EXPECT_FALSE(plan.LineOfSight({30, 21.6}, {42, 21.6}, 0.75));
  // ...but not through the doorway in its east wall (scenes/station.yaml header).
  EXPECT_TRUE(plan.LineOfSight({49.3, 18.7}, {42, 21.6}, 0.75));
}

// Sight in height (occluder layers): what the renderer sees from the lanes.
TEST(FloorPlanBuilder, StationClocksShowOverPilasterBasesAndTheBoothHidesItsTrashcan) {
  const localization::FloorPlan plan = BuildFloorPlan(scenes::LoadScene(kStationYaml));
  ASSERT_TRUE(plan.has_occluder_layers());
  // The clock 5.5 m up on the pilaster at x = 44, from the south lane at a grazing angle
  // (over the bases of the pilaster at 33 and its own).
  EXPECT_TRUE(plan.LineOfSight3d({30, 5, 1.6}, {44, 1.06, 5.95}, 0.75));
  // The booth (4.2 m) hides the trashcan inside from the north; a point 8 m up over the same
  // spot shows over the booth's walls.
  EXPECT_FALSE(plan.LineOfSight3d({42, 27, 1.6}, {42, 21.6, 0.45}, 0.75));
  EXPECT_TRUE(plan.LineOfSight3d({42, 27, 1.6}, {42, 21.6, 8.0}, 0.75));
  // The doorway still shows it.
  EXPECT_TRUE(plan.LineOfSight3d({49.3, 18.7, 1.6}, {42, 21.6, 0.45}, 0.75));
}

}  // namespace
}  // namespace semloc::harness
