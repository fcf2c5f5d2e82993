#include "localization/metrics.h"

#include <gtest/gtest.h>

namespace semloc::localization {
namespace {

TEST(ConvergedStep, IsTheFirstStepFromWhichEveryErrorStaysBelowOneMetreAndTenDegrees) {
  const std::vector<PoseError> errors = {{5.0, 0.1},         {0.5, 0.05}, {2.0, 0.0},
                                         {0.9, DegToRad(9)}, {0.2, 0.0},  {0.1, 0.01}};
  EXPECT_EQ(ConvergedStep(errors), 4);
  EXPECT_NEAR(*MeanPositionErrorFrom(errors, 4), (0.9 + 0.2 + 0.1) / 3.0, 1e-12);
}

TEST(ConvergedStep, IsNulloptWhenTheLastStepIsLostOrThereAreNoSteps) {
  EXPECT_FALSE(ConvergedStep({{0.1, 0.0}, {0.1, DegToRad(11)}}).has_value());
  EXPECT_FALSE(ConvergedStep({}).has_value());
  EXPECT_FALSE(MeanPositionErrorFrom({}, 1).has_value());
}

TEST(PoseError, WrapsTheHeadingDifferenceAcrossTheSeam) {
  const PoseError e = ComputePoseError({3.0, 4.0, DegToRad(179)}, {0.0, 0.0, DegToRad(-179)});
  EXPECT_NEAR(e.position_m, 5.0, 1e-12);
  EXPECT_NEAR(e.heading, DegToRad(2), 1e-12);
}

}  // namespace
}  // namespace semloc::localization
