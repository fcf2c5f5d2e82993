// The whole loop's speed (not run in CI): `semloc run --detector soft` on the station at
// 2048 x 512 with its degradations and 10,000 particles, as steps/s and per-stage milliseconds,
// beside each stage run alone in the same process; and the dataset writer's frames/s. Each at 1 and
// 2 threads (OpenCV's and llvmpipe's pools, and the loop's frame prefetching off or on).
//
//   build/bench/closed_loop_bench [--scene=scenes/station.yaml] [--steps=20] [--frames=20]
//                                 [--threads=1|2]
//
// Without --threads it runs itself once per thread count: llvmpipe reads its thread count
// (LP_NUM_THREADS) once per process.
// Run it from the repository root on an otherwise idle machine: with 2 threads the loop's
// stages overlap, so a busy machine hides what the second core gives.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/core/utility.hpp>
#include <optional>
#include <random>
#include <string>

#include "harness/closed_loop.h"
#include "harness/dataset_job.h"
#include "harness/floor_plan_builder.h"
#include "harness/templates.h"
#include "localization/particle_filter.h"
#include "scenes/scene.h"
#include "sim/episode.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using semloc::harness::ClosedLoopOptions;
using semloc::harness::ClosedLoopResult;

std::string Flag(int argc, char** argv, const std::string& name, const std::string& fallback) {
  const std::string prefix = "--" + name + "=";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind(prefix, 0) == 0) return arg.substr(prefix.size());
  }
  return fallback;
}

void Loop(const semloc::scenes::SceneDescription& scene, int steps, int threads) {
  cv::setNumThreads(threads);
  ClosedLoopOptions options;
  options.detectors = {semloc::harness::DetectorKind::kSoft};
  options.particle_filter.num_particles = 10000;
  options.num_steps = steps;
  options.seed = 2;
  options.prefetch_frames = threads > 1;
  // Steady state: from the first step's end to the last's, so set-up (templates, settling, the
  // first frame) does not count.
  Clock::time_point first_step, last_step;
  options.progress = [&](const semloc::harness::StepProgress& p) {
    (p.step == 1 ? first_step : last_step) = Clock::now();
  };
  const ClosedLoopResult result = semloc::harness::RunClosedLoop(scene, options);
  const double seconds = std::chrono::duration<double>(last_step - first_step).count();
  // Per-stage means over the same steps.
  const auto& run = result.runs[0];
  double render_ms = 0.0, detect_ms = 0.0, localize_ms = 0.0;
  for (size_t i = 1; i < run.steps.size(); ++i) {
    render_ms += run.steps[i].render_ms;
    detect_ms += run.steps[i].detect_ms;
    localize_ms += run.steps[i].localize_ms;
  }
  const double n = static_cast<double>(std::max<size_t>(run.steps.size(), 2) - 1);
  render_ms /= n;
  detect_ms /= n;
  localize_ms /= n;
  const double sum_ms = render_ms + detect_ms + localize_ms;
  std::printf(
      "loop, %d thread%s: %.1f steps/s (steps 2-%d in %.1f s); per step render %.1f + detect "
      "%.1f + localize %.1f = %.1f ms, %.1f steps/s if run one after another\n",
      threads, threads > 1 ? "s" : "", (steps - 1) / seconds, steps, seconds, render_ms, detect_ms,
      localize_ms, sum_ms, 1000.0 / sum_ms);
}

// Each stage alone, one after another on this thread, on the loop's own frames: making a frame
// (sim::Episode set up as the loop sets it up for the soft detector), the soft detector, and the
// particle filter's step (eq. 5 for the frame's odometry, then the update), built as the loop
// builds them. Means over steps 2..steps, as for the loop.
void Stages(const semloc::scenes::SceneDescription& scene, int steps, int threads) {
  cv::setNumThreads(threads);
  semloc::sim::Episode episode(scene, {.num_steps = steps, .seed = 2});
  episode.SetOutputs(/*degrade=*/true, /*cast_lasers=*/false, /*visible_fraction=*/false);
  ClosedLoopOptions options;
  options.detectors = {semloc::harness::DetectorKind::kSoft};
  options.seed = 2;
  options.templates =
      semloc::harness::CutTemplates(scene, episode.camera(), options.detector_settings.cut);
  std::vector<semloc::harness::LoopDetector> detectors = semloc::harness::MakeLoopDetectors(
      options, episode.object_map(), episode.camera(), episode.camera_height_m());
  semloc::localization::ParticleFilterOptions filter_options = options.particle_filter;
  filter_options.num_particles = 10000;
  filter_options.visibility.camera_height_m = episode.camera_height_m();
  if (detectors[0].likelihood_gain) filter_options.likelihood.gain = *detectors[0].likelihood_gain;
  semloc::localization::ParticleFilter filter(filter_options, episode.object_map(),
                                              std::mt19937_64(2),
                                              semloc::harness::BuildFloorPlan(scene));
  double make_ms = 0.0, detect_ms = 0.0, localize_ms = 0.0;
  for (int step = 1; step <= steps; ++step) {
    const Clock::time_point t0 = Clock::now();
    const std::optional<semloc::Frame> frame = episode.Next();
    const Clock::time_point t1 = Clock::now();
    const semloc::detection::Observation observation = detectors[0].detector->Detect(*frame);
    const Clock::time_point t2 = Clock::now();
    if (frame->odometry.size() > 1) filter.PredictOdometry(frame->odometry);
    filter.Update(observation.heatmaps);
    const Clock::time_point t3 = Clock::now();
    if (step == 1) continue;
    make_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
    detect_ms += std::chrono::duration<double, std::milli>(t2 - t1).count();
    localize_ms += std::chrono::duration<double, std::milli>(t3 - t2).count();
  }
  const double n = steps - 1;
  const double sum_ms = (make_ms + detect_ms + localize_ms) / n;
  std::printf(
      "stages alone, %d thread%s: make a frame %.1f + detect %.1f + localize %.1f = %.1f ms, "
      "%.1f steps/s one after another\n",
      threads, threads > 1 ? "s" : "", make_ms / n, detect_ms / n, localize_ms / n, sum_ms,
      1000.0 / sum_ms);
}

void Dataset(const semloc::scenes::SceneDescription& scene, int frames, int threads) {
  cv::setNumThreads(threads);
  semloc::harness::DatasetJobOptions options;
  options.num_frames = frames;
  options.force = true;
  // Steady state as for the loop: from the first frame written to the last.
  Clock::time_point first_written, last_written;
  options.progress = [&](int written, int) {
    (written == 1 ? first_written : last_written) = Clock::now();
  };
  const fs::path out = fs::temp_directory_path() / "semloc_closed_loop_bench_dataset";
  const semloc::harness::DatasetJobSummary summary =
      semloc::harness::RunDatasetJob(scene, out, options);
  const double steady_s = std::chrono::duration<double>(last_written - first_written).count();
  std::printf(
      "dataset, %d thread%s: %.2f frames/s steady (frames 2-%d in %.2f s); the whole command "
      "%.2f frames/s (%d frames in %.1f s, %.1f MB a frame)\n",
      threads, threads > 1 ? "s" : "", (summary.frames_written - 1) / steady_s,
      summary.frames_written, steady_s, summary.frames_written / summary.seconds,
      summary.frames_written, summary.seconds,
      summary.bytes / 1e6 / std::max(1, summary.frames_written));
  fs::remove_all(out);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string scene_file = Flag(argc, argv, "scene", "scenes/station.yaml");
  const int steps = std::atoi(Flag(argc, argv, "steps", "20").c_str());
  const int frames = std::atoi(Flag(argc, argv, "frames", "20").c_str());
  if (steps < 2 || frames < 2) {
    std::fprintf(stderr, "closed_loop_bench: --steps = %d, --frames = %d: need >= 2 and >= 2\n",
                 steps, frames);
    return 2;
  }
  const std::string threads_flag = Flag(argc, argv, "threads", "");
  if (threads_flag.empty()) {
    int status = 0;
    for (const char* threads : {"1", "2"}) {
      const std::string command = std::string("LP_NUM_THREADS=") + threads + " '" + argv[0] +
                                  "' --scene='" + scene_file +
                                  "' --steps=" + std::to_string(steps) +
                                  " --frames=" + std::to_string(frames) + " --threads=" + threads;
      status = std::max(status, std::system(command.c_str()));
    }
    return status == 0 ? 0 : 1;
  }
  const int threads = std::atoi(threads_flag.c_str());
  try {
    const semloc::scenes::SceneDescription scene = semloc::scenes::LoadScene(scene_file);
    Loop(scene, steps, threads);
    Stages(scene, steps, threads);
    Dataset(scene, frames, threads);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "closed_loop_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
