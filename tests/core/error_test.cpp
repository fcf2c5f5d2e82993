#include "core/error.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace semloc {
namespace {

using ::testing::HasSubstr;

TEST(Problem, FormatsFileLineKeyValueAndExpectation) {
  const Problem p{.file = "scenes/station_variant.yaml",
                  .line = 14,
                  .key = "objects[3].xyz",
                  .value = "[.nan, 2, 0.5]",
                  .expected = "expected three finite numbers (metres)"};
  EXPECT_EQ(p.ToString(),
            "scenes/station_variant.yaml:14: objects[3].xyz = [.nan, 2, 0.5]: expected three "
            "finite numbers (metres)");
}

TEST(InputError, JoinsAllProblemsOnePerLine) {
  const InputError e({Problem{.file = "a.yaml", .line = 1, .key = "x", .expected = "bad"},
                      Problem{.file = "a.yaml", .line = 2, .key = "y", .expected = "worse"}});
  EXPECT_STREQ(e.what(), "a.yaml:1: x: bad\na.yaml:2: y: worse");
  EXPECT_EQ(e.problems().size(), 2u);
}

TEST(ThrowIfInvalid, ThrowsOneProblemPerViolationLine) {
  EXPECT_NO_THROW(ThrowIfInvalid(""));
  try {
    ThrowIfInvalid("A.b = 0: must be > 0\nA.c = -1: must be >= 0\n");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 2u);
    EXPECT_THAT(e.what(), HasSubstr("A.b = 0: must be > 0"));
  }
}

}  // namespace
}  // namespace semloc
