// A live run and the replay of a dataset recorded with the same scene and seed are one code path:
// the same frames (sim::Episode writes what DatasetFrameSource reads back), so the same estimates.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/dataset.h"
#include "harness/closed_loop.h"
#include "harness/dataset_job.h"
#include "harness/loop_outputs.h"
#include "harness/scene_file.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;

const fs::path kReplayStation = fs::path(SEMLOC_SOURCE_DIR) / "scenes" / "station.yaml";

TEST(LiveAndReplay, ADatasetReplaysAsTheLiveRunWithTheSameSeed) {
  const SceneFile station = LoadSceneFile(kReplayStation);
  const fs::path dir = fs::temp_directory_path() / "semloc_live_replay";
  fs::remove_all(dir);
  RunDatasetJob(station.scene, dir,
                DatasetJobOptions{.num_frames = 4, .seed = 3, .width = 1024, .height = 256});

  ClosedLoopOptions options;
  options.detectors = {DetectorKind::kSoft, DetectorKind::kHard};
  options.num_steps = 4;
  options.seed = 3;
  options.width = 1024;
  options.height = 256;
  options.particle_filter.num_particles = 300;
  options.detector_settings = station.detector_settings;
  const ClosedLoopResult live = RunClosedLoop(station.scene, options);

  const DatasetReader dataset(dir);
  const SceneFile recorded = LoadSceneFile(dataset.scene_file());
  options.width.reset();
  options.height.reset();
  options.detector_settings = recorded.detector_settings;
  const ClosedLoopResult replay = RunClosedLoopOnDataset(dataset, recorded.scene, options);

  ASSERT_EQ(live.runs.size(), 2u);
  ASSERT_EQ(replay.runs.size(), 2u);
  for (size_t d = 0; d < 2; ++d) {
    SCOPED_TRACE(live.runs[d].detector);
    // The same images give the same detections, bit for bit.
    ASSERT_EQ(live.runs[d].observed_heatmaps.size(), replay.runs[d].observed_heatmaps.size());
    for (size_t c = 0; c < live.runs[d].observed_heatmaps.size(); ++c) {
      EXPECT_EQ(live.runs[d].observed_heatmaps[c].values,
                replay.runs[d].observed_heatmaps[c].values);
    }
    // The odometry is the same readings as recorded in odometry.txt (9 decimals) and
    // groundtruth.txt (6 for the time), so the estimates agree to that precision.
    EXPECT_EQ(ErrorsCsv(live.runs[d]), ErrorsCsv(replay.runs[d]));
    for (size_t k = 0; k < live.runs[d].steps.size(); ++k) {
      EXPECT_NEAR(live.runs[d].steps[k].estimate.x, replay.runs[d].steps[k].estimate.x, 1e-6);
      EXPECT_NEAR(live.runs[d].steps[k].estimate.y, replay.runs[d].steps[k].estimate.y, 1e-6);
      EXPECT_NEAR(live.runs[d].steps[k].timestamp, replay.runs[d].steps[k].timestamp, 1e-6);
    }
  }
}

}  // namespace
}  // namespace semloc::harness
