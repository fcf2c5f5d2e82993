// `semloc sr-eval`'s job on rendered office views at 320 x 240: the MRF against the baselines.
#include "harness/sr_eval.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace semloc::harness {
namespace {

// One folder per test process: ctest runs the tests of this file in parallel processes.
std::filesystem::path SmallEvalOut() {
  return std::filesystem::temp_directory_path() /
         ("semloc_sr_eval_test_" + std::to_string(::getpid()));
}

const SrEvalSummary& SmallEval() {
  static const SrEvalSummary summary = [] {
    SrEvalOptions options;
    options.scene = std::filesystem::path(SEMLOC_SOURCE_DIR) / "scenes/office_cluttered.yaml";
    options.overrides = {"sensors.camera.width=320", "sensors.camera.height=240"};
    options.views = 2;
    options.pictures = 1;
    options.out = SmallEvalOut();
    std::filesystem::remove_all(options.out);
    return RunSrEval(options);
  }();
  return summary;
}

const SrMethodSummary& Method(const std::string& name) {
  for (const SrMethodSummary& m : SmallEval().methods) {
    if (m.method == name) return m;
  }
  throw std::logic_error("no method " + name);
}

TEST(SrEval, MrfBeatsTheInterpolationsAndFiltersInRmse) {
  const double mrf = Method("mrf").rmse_m;
  ASSERT_TRUE(std::isfinite(mrf));
  for (const char* baseline : {"nearest", "linear", "joint_bilateral", "guided"}) {
    EXPECT_LT(mrf, Method(baseline).rmse_m) << baseline;
  }
}

TEST(SrEval, MrfNormalsOnPlanesAreWithinFiveDegrees) {
  EXPECT_LT(Method("mrf").planar_normal_median_deg, 5.0);
  EXPECT_GT(SmallEval().planar_pixels, 20000);
}

TEST(SrEval, WritesOneRowPerMethodAndViewWithTheContractColumns) {
  const std::filesystem::path out = SmallEvalOut();
  ASSERT_EQ(SmallEval().views, 2);
  std::ifstream csv(out / "sr_eval.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("method,view,rmse_m,mae_m,", 0), 0u);
  EXPECT_NE(header.find(",ms,"), std::string::npos);
  int rows = 0, warm = 0;
  while (std::getline(csv, line)) {
    ++rows;
    if (line.rfind("mrf_warm,", 0) == 0) ++warm;
  }
  // Six methods per view, and the warm-started MRF on the frame after it.
  EXPECT_EQ(rows, 14);
  EXPECT_EQ(warm, 2);
  EXPECT_TRUE(std::filesystem::exists(out / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "view_000_mrf.png"));
  EXPECT_FALSE(std::filesystem::exists(out / "view_001_mrf.png"));
}

}  // namespace
}  // namespace semloc::harness
