// The closed loop on frames made up in the test (no rendering, no GL): a robot driving along a
// corridor past six landmarks, ground truth as the annotations, exact odometry.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "core/angles.h"
#include "core/error.h"
#include "detection/oracle_detector.h"
#include "harness/closed_loop.h"
#include "harness/loop_outputs.h"

namespace semloc::harness {
namespace {

ObjectMap Corridor() {
  ObjectMap map;
  map.class_names = {"clock", "bin"};
  const double xs[] = {3.0, 7.5, 12.0, 16.0, 21.0, 26.0};
  for (int i = 0; i < 6; ++i) {
    map.landmarks.push_back(
        {i + 1, 1 + i % 2, Eigen::Vector3d(xs[i], i % 3 == 0 ? 9.0 : 1.0, 1.6), 0.0});
  }
  return map;
}

// Frames every metre along y = 5 from x = 2, heading +x, at 1 m/s: the annotations list every
// landmark with its exact bearing and range, fully visible.
class CorridorFrames : public FrameSource {
 public:
  CorridorFrames(ObjectMap map, int num_frames) : map_(std::move(map)), num_frames_(num_frames) {
    camera_.width = 360;
    camera_.height = 90;
  }

  std::optional<Frame> Next() override {
    if (next_ == num_frames_) return std::nullopt;
    Frame frame;
    frame.index = next_;
    frame.timestamp = next_;
    frame.T_world_robot = {2.0 + next_, 5.0, 0.0};
    if (next_ > 0) {
      frame.odometry = {{next_ - 1.0, 1.0, 0.0}, {next_ - 0.5, 1.0, 0.0}, {next_ + 0.0, 1.0, 0.0}};
    }
    frame.annotations.pose = frame.T_world_robot;
    frame.annotations.camera = camera_;
    for (const Landmark& l : map_.landmarks) {
      const Eigen::Vector3d d =
          l.xyz_world - Eigen::Vector3d(frame.T_world_robot.x, frame.T_world_robot.y, 1.6);
      frame.annotations.landmarks.push_back(
          {.instance_id = l.instance_id,
           .class_name = map_.ClassName(l.class_id),
           .bearing = WrapAngle(std::atan2(d.y(), d.x()) - frame.T_world_robot.yaw),
           .range_m = d.norm(),
           .visible_fraction = 1.0});
    }
    ++next_;
    ++frames_given_;
    return frame;
  }
  int num_frames() const override { return num_frames_; }
  const PanoramaCamera& camera() const override { return camera_; }
  double camera_height_m() const override { return 1.6; }
  int frames_given() const { return frames_given_; }

 private:
  ObjectMap map_;
  PanoramaCamera camera_;
  int num_frames_ = 0;
  int next_ = 0;
  int frames_given_ = 0;
};

LoopWorld CorridorWorld() {
  return LoopWorld{.scene_name = "corridor",
                   .map = Corridor(),
                   .floor_plan = localization::FloorPlan({0, 0}, {30, 10}, 0.1, {}),
                   .floor_min = {0, 0},
                   .floor_max = {30, 10}};
}

ClosedLoopOptions CorridorOptions() {
  ClosedLoopOptions options;
  options.particle_filter.num_particles = 3000;
  options.seed = 7;
  options.snapshot_steps = {1, 10};
  return options;
}

std::vector<LoopDetector> Oracle(const ObjectMap& map, std::uint64_t seed) {
  std::vector<LoopDetector> detectors;
  detectors.push_back(
      {std::make_unique<detection::OracleDetector>(detection::OracleDetectorOptions{},
                                                   map.class_names, std::mt19937_64(seed)),
       std::nullopt});
  return detectors;
}

TEST(LoopOnFakeFrames, OracleParticleFilterConvergesAlongTheCorridor) {
  CorridorFrames frames(Corridor(), 20);
  const ClosedLoopResult result =
      RunLoop(frames, CorridorWorld(), Oracle(Corridor(), 1), CorridorOptions());
  EXPECT_EQ(frames.frames_given(), 20);
  ASSERT_EQ(result.runs.size(), 1u);
  const DetectorRun& run = result.runs[0];
  EXPECT_EQ(run.detector, "oracle");
  ASSERT_EQ(run.steps.size(), 20u);
  ASSERT_TRUE(run.converged_step.has_value());
  EXPECT_LE(*run.converged_step, 10);
  EXPECT_LT(run.final_error().position_m, 0.5);
  EXPECT_LT(run.final_error().heading, DegToRad(5.0));
  EXPECT_EQ(run.steps[19].frame, 19);
  EXPECT_DOUBLE_EQ(run.steps[19].timestamp, 19.0);
  ASSERT_EQ(run.snapshots.size(), 2u);
  EXPECT_EQ(run.snapshots[1].poses.size(), 3000u);
  EXPECT_EQ(run.expected_heatmaps.size(), 2u);
}

// Frames that each take 30 ms to make.
class SlowCorridorFrames : public CorridorFrames {
 public:
  using CorridorFrames::CorridorFrames;
  std::optional<Frame> Next() override {
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    return CorridorFrames::Next();
  }
};

TEST(LoopOnFakeFrames, EachStepRecordsTheTimeItsFrameTookToMake) {
  for (const bool prefetch : {false, true}) {
    SlowCorridorFrames frames(Corridor(), 4);
    ClosedLoopOptions options = CorridorOptions();
    options.prefetch_frames = prefetch;
    const ClosedLoopResult result =
        RunLoop(frames, CorridorWorld(), Oracle(Corridor(), 1), options);
    const DetectorRun& run = result.runs[0];
    ASSERT_EQ(run.steps.size(), 4u);
    for (const StepRecord& step : run.steps) {
      EXPECT_GE(step.render_ms, 29.0) << "step " << step.step << ", prefetch " << prefetch;
      EXPECT_LT(step.render_ms, 1000.0) << "step " << step.step << ", prefetch " << prefetch;
    }
    EXPECT_GE(run.render_ms, 29.0);
  }
}

TEST(LoopOnFakeFrames, SameSeedSameEstimatesOtherSeedOtherParticles) {
  auto run = [](std::uint64_t seed) {
    CorridorFrames frames(Corridor(), 5);
    ClosedLoopOptions options = CorridorOptions();
    options.seed = seed;
    return RunLoop(frames, CorridorWorld(), Oracle(Corridor(), seed), options);
  };
  const ClosedLoopResult a = run(3), b = run(3), c = run(4);
  EXPECT_EQ(ErrorsCsv(a.runs[0]), ErrorsCsv(b.runs[0]));
  EXPECT_NE(ErrorsCsv(a.runs[0]), ErrorsCsv(c.runs[0]));
}

TEST(LoopOnFakeFrames, GridLocalizerFindsEachFrameFromItsBearingsAlone) {
  CorridorFrames frames(Corridor(), 4);
  ClosedLoopOptions options = CorridorOptions();
  options.localizer = LocalizerKind::kGrid;
  detection::OracleDetectorOptions exact;
  exact.bearing_sigma = 0.0;
  exact.miss_base = 0.0;
  exact.miss_per_m = 0.0;
  std::vector<LoopDetector> detectors;
  detectors.push_back(
      {std::make_unique<detection::OracleDetector>(exact, Corridor().class_names), std::nullopt});
  const ClosedLoopResult result = RunLoop(frames, CorridorWorld(), std::move(detectors), options);
  for (const StepRecord& r : result.runs[0].steps) {
    // The grid's 10 cm x 1 deg resolution with five to six bearings up to 20 m away.
    EXPECT_LT(r.error.position_m, 0.35) << "step " << r.step;
    EXPECT_LE(r.error.heading, DegToRad(1.0) + 1e-9) << "step " << r.step;
  }
  EXPECT_EQ(result.num_particles, 0);
}

TEST(LoopOnFakeFrames, RejectsAMapWithoutLandmarks) {
  CorridorFrames frames(Corridor(), 3);
  LoopWorld world = CorridorWorld();
  world.map.landmarks.clear();
  EXPECT_THROW(RunLoop(frames, world, Oracle(Corridor(), 1), CorridorOptions()), InputError);
}

}  // namespace
}  // namespace semloc::harness
