// meta.json records the odometer's faults only when the scene sets them, so datasets recorded
// without faults keep their bytes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/angles.h"
#include "core/dataset.h"

namespace semloc {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(DatasetMeta, OdometerFaultsAppearOnlyWhenSet) {
  DatasetMeta meta;
  EXPECT_THAT(DatasetMetaToJson(meta), Not(HasSubstr("slip")));
  EXPECT_THAT(DatasetMetaToJson(meta), Not(HasSubstr("dropout")));
  meta.odometry.slip = 0.1;
  meta.odometry.bias_w_radps = DegToRad(2.0);
  meta.odometry.dropout = 0.2;
  const std::string json = DatasetMetaToJson(meta);
  EXPECT_THAT(json, HasSubstr("\"slip\": 0.1"));
  EXPECT_THAT(json, HasSubstr("\"bias_w_deg\": 2.0"));
  EXPECT_THAT(json, HasSubstr("\"dropout\": 0.2"));
}

}  // namespace
}  // namespace semloc
