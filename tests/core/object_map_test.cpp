#include "core/object_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace semloc {
namespace {

using ::testing::HasSubstr;

ObjectMap TwoClassMap() {
  ObjectMap map;
  map.class_names = {"clock", "trashcan"};
  map.landmarks = {
      {1, 1, {44.0, 40.6, 6.0}, 0.0}, {2, 2, {12.0, 3.0, 0.0}, 0.0}, {3, 2, {20.0, 3.0, 0.0}, 0.0}};
  return map;
}

TEST(ObjectMap, LooksUpClassesAndInstances) {
  const ObjectMap map = TwoClassMap();
  EXPECT_EQ(map.Validate(), "");
  EXPECT_EQ(map.ClassId("trashcan"), 2);
  EXPECT_FALSE(map.ClassId("payphone").has_value());
  EXPECT_EQ(map.ClassName(1), "clock");
  ASSERT_NE(map.FindInstance(3), nullptr);
  EXPECT_DOUBLE_EQ(map.FindInstance(3)->xyz_world.x(), 20.0);
  EXPECT_EQ(map.FindInstance(9), nullptr);
  EXPECT_EQ(map.OfClass(2).size(), 2u);
}

TEST(ObjectMap, ValidateReportsBadIdsAndDuplicates) {
  ObjectMap map = TwoClassMap();
  map.landmarks[1].instance_id = 1;
  map.landmarks[2].class_id = 5;
  const std::string errors = map.Validate();
  EXPECT_THAT(errors, HasSubstr("landmarks[1].instance_id = 1: duplicate"));
  EXPECT_THAT(errors, HasSubstr("landmarks[2].class_id = 5: must be in [1, 2]"));
}

TEST(ObjectMap, ValidateReportsClassExtentsOfTheWrongCountOrOrder) {
  ObjectMap map = TwoClassMap();
  map.class_extents = {{0.0, 1.0}};
  EXPECT_THAT(map.Validate(),
              HasSubstr("class_extents: 1 entries: must be empty or one per class"));
  map.class_extents = {{0.0, 1.0}, {0.5, 0.2}};
  EXPECT_THAT(map.Validate(), HasSubstr("class_extents[1] = [0.5, 0.2]: must be finite"));
}

TEST(ClassHeights, CentreOfEachClassesExtentAboveItsInstances) {
  ObjectMap map;
  map.class_names = {"clock", "bin", "unused"};
  map.landmarks = {{1, 1, {0, 0, 5.0}, 0}, {2, 1, {3, 0, 5.5}, 0}, {3, 2, {1, 1, 0.0}, 0}};
  map.class_extents = {{-0.3, 0.3}, {0.0, 0.8}, {0.0, 1.0}};
  const auto heights = map.ClassHeights();
  ASSERT_EQ(heights.size(), 2u);  // "unused" has no instance.
  EXPECT_DOUBLE_EQ(heights.at("clock").min_centre_m, 5.0);
  EXPECT_DOUBLE_EQ(heights.at("clock").max_centre_m, 5.5);
  EXPECT_DOUBLE_EQ(heights.at("bin").min_centre_m, 0.4);
  EXPECT_DOUBLE_EQ(heights.at("bin").max_centre_m, 0.4);
  map.class_extents.clear();
  EXPECT_THROW(map.ClassHeights(), InputError);
}

}  // namespace
}  // namespace semloc
