// `semloc stress` when an expectation fails: exit 1, a junit failure carrying the measured
// numbers and the rerun command, and a failure folder whose scene reruns with `semloc run`
// to the same result.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "apps/cli.h"
#include "tests/support/run_cli.h"
#include "tests/support/scene_files.h"

namespace semloc {
namespace stress_cli {

using test_support::RunSemloc;
using ::testing::HasSubstr;

std::string Read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(StressCli, AFailedExpectationExitsOneWithTheRerunInJunit) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "semloc_stress_cli_test" / "out";
  std::filesystem::remove_all(out);
  // Five steps are too few to converge: the success expectation must fail.
  const auto suite = test_support::WriteTempFile(
      "semloc_stress_cli_test", "short.yaml",
      "format: semloc-suite/1\nname: short\ncases:\n  - name: five_steps\n    scene: " +
          std::string(SEMLOC_SOURCE_DIR) +
          "/scenes/station.yaml\n    run: {detectors: oracle, particles: 500, steps: 5}\n"
          "    expect: {min_success_rate: 1}\n");
  const auto r = RunSemloc({"stress", suite.string(), "--out", out.string()});
  EXPECT_EQ(r.status, cli::kExitFailure) << r.err;
  EXPECT_THAT(r.out, HasSubstr("FAIL  five_steps oracle: success 0.00 of 1"));
  const std::string junit = Read(out / "junit.xml");
  EXPECT_THAT(junit, HasSubstr("<testsuite name=\"short\" tests=\"1\" failures=\"1\""));
  EXPECT_THAT(junit, HasSubstr("min_success_rate 1.000: measured 0.000"));
  // Five steps into the shipped station the path has not yet ruled out its far aliases.
  EXPECT_THAT(junit, HasSubstr("1 world ambiguous"));
  EXPECT_THAT(junit, HasSubstr("rerun (world_ambiguous): semloc run"));
  // The failure folder's scene reruns to the row's final error.
  const std::filesystem::path failure = out / "failures" / "0_oracle";
  ASSERT_TRUE(std::filesystem::exists(failure / "scene.yaml"));
  EXPECT_TRUE(std::filesystem::exists(failure / "report" / "map_steps.png"));
  EXPECT_THAT(Read(failure / "ambiguity.csv"), HasSubstr("step,far_aliases,history_aliases"));
  const auto rerun =
      RunSemloc({"run", (failure / "scene.yaml").string(), "--detector", "oracle", "--localizer",
                 "pf", "--steps", "5", "--seed", "1", "--first-frame", "0", "--particles", "500"});
  EXPECT_EQ(rerun.status, cli::kExitOk) << rerun.err;
  const std::string results = Read(out / "results.csv");
  const std::string::size_type at = results.find("\n0,");
  ASSERT_NE(at, std::string::npos);
  std::istringstream row(results.substr(at + 1));
  std::string cell;
  for (int column = 0; column <= 16; ++column) std::getline(row, cell, ',');
  EXPECT_THAT(rerun.out, HasSubstr("\"final_position_error_m\": " + cell));
}

}  // namespace stress_cli
}  // namespace semloc
