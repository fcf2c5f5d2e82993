#include "harness/closed_loop.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli.h"
#include "core/angles.h"
#include "scenes/scene.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kClosedLoopStation = std::string(SEMLOC_SOURCE_DIR) + "/scenes/station.yaml";

// The CI closed loop: station, oracle, 2,000 particles, 40 steps. Small panoramas are enough
// because the oracle reads the ground truth, not the pixels. The station's landmarks are
// near-symmetric but have no exact 180-degree twin (scenes/station.yaml header). The loop's
// default filter injects particles (augmented MCL with sensor resetting, ClosedLoopOptions::
// particle_filter). The start frame is on the north lane (the booth's doorway comes at step ~10).
// The seed is fixed and a run is deterministic for a seed, so the test guards the whole loop
// against regressions; the sweep over seeds that chose this setup: docs/experiments.md.
ClosedLoopOptions CiOptions() {
  ClosedLoopOptions options;
  options.detectors = {DetectorKind::kOracle};
  options.particle_filter.num_particles = 2000;
  options.num_steps = 40;
  options.seed = 4;
  options.first_frame = 55;
  options.width = 512;
  options.height = 128;
  return options;
}

TEST(ClosedLoop, OracleParticleFilterConvergesOnTheStationWithinOneMetre) {
  const ClosedLoopResult result = RunClosedLoop(scenes::LoadScene(kClosedLoopStation), CiOptions());
  ASSERT_EQ(result.runs.size(), 1u);
  const DetectorRun& run = result.runs[0];
  ASSERT_EQ(run.steps.size(), 40u);
  ASSERT_TRUE(run.converged_step.has_value());
  EXPECT_LE(*run.converged_step, 30);
  EXPECT_LT(run.final_error().position_m, 1.0);
  EXPECT_LT(run.final_error().heading, DegToRad(10.0));
  ASSERT_TRUE(run.mean_position_error_after_convergence_m.has_value());
  EXPECT_LT(*run.mean_position_error_after_convergence_m, 1.0);
}

TEST(ClosedLoop, SameSeedGivesTheSameEstimates) {
  ClosedLoopOptions options = CiOptions();
  options.num_steps = 5;
  const scenes::SceneDescription scene = scenes::LoadScene(kClosedLoopStation);
  const ClosedLoopResult a = RunClosedLoop(scene, options);
  const ClosedLoopResult b = RunClosedLoop(scene, options);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(a.runs[0].steps[i].estimate.x, b.runs[0].steps[i].estimate.x);
    EXPECT_EQ(a.runs[0].steps[i].estimate.yaw, b.runs[0].steps[i].estimate.yaw);
  }
}

// Frames made a step ahead on a second thread are the serial loop's frames: the soft
// detector's estimates (which read the degraded pixels) agree bit for bit.
TEST(ClosedLoop, PrefetchedFramesGiveTheSerialLoopsEstimates) {
  ClosedLoopOptions options = CiOptions();
  options.detectors = {DetectorKind::kSoft};
  options.num_steps = 4;
  options.width = 1024;  // the templates need at least 4 x 4 px.
  options.height = 256;
  const scenes::SceneDescription scene = scenes::LoadScene(kClosedLoopStation);
  options.prefetch_frames = false;
  const ClosedLoopResult serial = RunClosedLoop(scene, options);
  options.prefetch_frames = true;
  const ClosedLoopResult prefetched = RunClosedLoop(scene, options);
  ASSERT_EQ(prefetched.runs[0].steps.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const Pose2& a = serial.runs[0].steps[i].estimate;
    const Pose2& b = prefetched.runs[0].steps[i].estimate;
    EXPECT_EQ(a.x, b.x) << "step " << i + 1;
    EXPECT_EQ(a.y, b.y) << "step " << i + 1;
    EXPECT_EQ(a.yaw, b.yaw) << "step " << i + 1;
  }
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(SemlocRun, WritesMetricsWithEveryDesignFieldAndAllOutputs) {
  const fs::path dir = fs::temp_directory_path() / "semloc_loop_run";
  fs::remove_all(dir);
  const std::vector<std::string> args = {
      "semloc",  "run", "--detector", "oracle", "--particles",   "2000",
      "--steps", "40",  "--seed",     "4",      "--first-frame", "55",
      "--width", "512", "--height",   "128",    "--out",         dir.string()};
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  ASSERT_EQ(cli::Run(static_cast<int>(argv.size()), argv.data(), out, err), 0) << err.str();

  const std::string metrics = ReadText(dir / "metrics.json");
  for (const char* field :
       {"\"scene\": \"station-main-hall\"", "\"detector\": \"oracle\"", "\"localizer\": \"pf\"",
        "\"seed\": 4", "\"steps\": 40", "\"particles\": 2000", "\"converged\": true",
        "\"converged_step\": ", "\"final_position_error_m\": ", "\"final_heading_error_deg\": ",
        "\"mean_position_error_after_convergence_m\": ", "\"ms_per_step\": {\"render\": ",
        "\"detect\": ", "\"localize\": "}) {
    EXPECT_THAT(metrics, HasSubstr(field));
  }
  const std::string errors = ReadText(dir / "errors.csv");
  EXPECT_THAT(errors, HasSubstr("step,position_error_m,heading_error_deg,num_modes"));
  EXPECT_EQ(std::count(errors.begin(), errors.end(), '\n'), 41);
  for (const char* tum : {"trajectory_gt.txt", "trajectory_est.txt"}) {
    // TUM: '#' comment lines, then one pose per step.
    std::istringstream lines(ReadText(dir / tum));
    std::vector<std::string> poses;
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty() && line[0] != '#') poses.push_back(line);
    }
    ASSERT_EQ(poses.size(), 40u) << tum;
    std::istringstream first(poses.front());
    std::vector<double> values(8);
    for (double& v : values) first >> v;
    EXPECT_TRUE(first) << tum << ": expected 8 numbers (timestamp tx ty tz qx qy qz qw)";
    EXPECT_NEAR(values[3], 1.6, 1e-6) << "tz is the camera height";
  }
  for (const char* png : {"map_steps.png", "errors.png", "heatmaps.png"}) {
    EXPECT_GT(fs::file_size(dir / "report" / png), 1000u) << png;
  }
}

}  // namespace
}  // namespace semloc::harness
