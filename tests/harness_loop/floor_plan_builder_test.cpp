#include "harness/floor_plan_builder.h"

#include <gtest/gtest.h>

#include <string>

#include "scenes/scene.h"

namespace semloc::harness {
namespace {

const std::string kStation = std::string(SEMLOC_SOURCE_DIR) + "/scenes/station.yaml";

TEST(FloorPlanBuilder, StationLanesAreFreeAndBoothWallsAndPillarsAreNot) {
  const localization::FloorPlan plan = BuildFloorPlan(scenes::LoadScene(kStation));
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

}  // namespace
}  // namespace semloc::harness
