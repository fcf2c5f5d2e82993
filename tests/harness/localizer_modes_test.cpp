#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli.h"
#include "core/angles.h"
#include "core/dataset.h"
#include "harness/closed_loop.h"
#include "harness/loop_outputs.h"
#include "scenes/scene.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;

const std::string kModesStation = std::string(SEMLOC_SOURCE_DIR) + "/scenes/station.yaml";

int RunCli(const std::vector<std::string>& args, std::string* err_text = nullptr) {
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = cli::Run(static_cast<int>(argv.size()), argv.data(), out, err);
  if (err_text) *err_text = err.str();
  return code;
}

ClosedLoopOptions OracleOptions(int steps) {
  ClosedLoopOptions options;
  options.detectors = {DetectorKind::kOracle};
  options.num_steps = steps;
  options.seed = 3;
  options.width = 512;
  options.height = 128;
  return options;
}

// Seed 001's grid localizer inside the loop: every frame is localized from its own panorama.
// The station is a hard case for it: 2-6 landmarks in view, four classes, and look-alike
// stretches of the hall. With the default oracle (1 deg noise, misses) the best pose over the
// whole 88 m x 41 m grid is often elsewhere (docs/experiments.md): most frames show only 2-3
// bearings, which zero-cost poses anywhere in the hall explain. So this test gives the oracle
// exact bearings (no noise, no misses) on frames 31-34 (the south lane at x ~ 70, five landmarks
// in view), where the grid must find the true pose to its resolution (10 cm, 1 deg): the loop,
// the association and the grid together, not the grid's robustness.
constexpr int kGridFirstFrame = 31;

TEST(ClosedLoopGrid, ExactOracleBearingsLocalizeStationFramesToTheGridResolution) {
  ClosedLoopOptions options = OracleOptions(4);
  options.localizer = LocalizerKind::kGrid;
  options.first_frame = kGridFirstFrame;
  options.seed = 1;
  options.oracle.bearing_sigma = 0.0;
  options.oracle.miss_base = 0.0;
  options.oracle.miss_per_m = 0.0;
  const ClosedLoopResult result = RunClosedLoop(scenes::LoadScene(kModesStation), options);
  ASSERT_EQ(result.runs.size(), 1u);
  EXPECT_EQ(result.num_particles, 0);
  for (const StepRecord& step : result.runs[0].steps) {
    EXPECT_LT(step.error.position_m, 0.1) << "frame " << step.frame;
    EXPECT_LT(step.error.heading, DegToRad(1.0)) << "frame " << step.frame;
    EXPECT_GE(step.num_modes, 1);
  }
  EXPECT_TRUE(result.runs[0].converged_step.has_value());
}

// `semloc run --dataset` replays a recorded dataset through the same loop: on the same frames
// with the same seed, the ground truth, the oracle's heatmaps (from the recorded annotations)
// and the metrics fields are those of live simulation; only the odometry differs (the dataset
// recorded its own noisy readings), so the estimates agree loosely.
TEST(ClosedLoopDataset, ReplayOfAFiveFrameDatasetMatchesLiveSimulation) {
  const fs::path root = fs::temp_directory_path() / "semloc_loop_dataset_test";
  fs::remove_all(root);
  std::string err;
  ASSERT_EQ(RunCli({"semloc", "dataset", kModesStation, "--out", (root / "ds").string(), "--frames",
                    "5", "--width", "512", "--height", "128", "--seed", "3", "--no-degrade"},
                   &err),
            0)
      << err;
  ASSERT_EQ(RunCli({"semloc", "run", "--dataset", (root / "ds").string(), "--detector", "oracle",
                    "--particles", "2000", "--steps", "5", "--seed", "3", "--out",
                    (root / "run").string()},
                   &err),
            0)
      << err;
  EXPECT_TRUE(fs::exists(root / "run" / "metrics.json"));

  const DatasetReader dataset(root / "ds");
  ClosedLoopOptions options = OracleOptions(5);
  options.particle_filter.num_particles = 2000;
  const ClosedLoopResult replay = RunClosedLoopOnDataset(
      dataset, scenes::LoadScene((root / "ds" / "scene.yaml").string()), options);
  const ClosedLoopResult live = RunClosedLoop(scenes::LoadScene(kModesStation), options);
  ASSERT_EQ(replay.runs[0].steps.size(), 5u);
  ASSERT_EQ(live.runs[0].steps.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    const StepRecord& a = replay.runs[0].steps[i];
    const StepRecord& b = live.runs[0].steps[i];
    EXPECT_EQ(a.frame, b.frame);
    EXPECT_NEAR(a.truth.x, b.truth.x, 1e-3);
    EXPECT_NEAR(a.truth.y, b.truth.y, 1e-3);
    EXPECT_NEAR(a.truth.yaw, b.truth.yaw, DegToRad(0.01));
  }
  const auto& replay_maps = replay.runs[0].observed_heatmaps;
  const auto& live_maps = live.runs[0].observed_heatmaps;
  ASSERT_EQ(replay_maps.size(), live_maps.size());
  for (size_t c = 0; c < replay_maps.size(); ++c) {
    ASSERT_EQ(replay_maps[c].values.size(), live_maps[c].values.size());
    for (size_t b = 0; b < replay_maps[c].values.size(); ++b) {
      EXPECT_NEAR(replay_maps[c].values[b], live_maps[c].values[b], 1e-6) << "class " << c;
    }
  }
  // The same metrics.json fields, in the same order.
  auto keys = [](const std::string& json) {
    std::vector<std::string> out;
    for (size_t p = json.find('"'); p != std::string::npos; p = json.find('"', p + 1)) {
      const size_t q = json.find('"', p + 1);
      if (q + 1 < json.size() && json[q + 1] == ':') out.push_back(json.substr(p + 1, q - p - 1));
      p = q;
    }
    return out;
  };
  EXPECT_EQ(keys(MetricsJson(replay, 0)), keys(MetricsJson(live, 0)));
  fs::remove_all(root);
}

}  // namespace
}  // namespace semloc::harness
