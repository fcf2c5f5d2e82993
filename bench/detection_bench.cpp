// Soft and hard detector speed (not run in CI).
//
// Heatmaps for 4 classes, 3 scales (1, 0.75, 0.5) and both flips on a 2048 x 512 panorama on one
// core, and the loop-by-loop reference of detection/reference (seed 000 eq. 1-4 as written) on the
// same input in the same run, for the speed-up; the same on two threads (pyramid levels side by
// side); the hard detector (threshold and NMS on the four 1D heatmaps) after it. The panorama is
// synthetic (random colour patches with noise), the templates are crops of it of the station
// templates' sizes, so the bench needs no GL context.
//
//   build/bench/detection_bench [--reference_rounds=1] [google-benchmark flags]
//
// --reference_rounds=0 skips the reference (about 35 s a round); the summary lines at the end give
// thread CPU time (this thread only, so other processes on the machine count less) and wall time.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "detection/hard_detector.h"
#include "detection/reference/random_images.h"
#include "detection/reference/reference_detector.h"
#include "detection/soft_detector.h"

namespace semloc::detection {
namespace {

PanoramaCamera Camera() { return PanoramaCamera{}; }  // 2048 x 512.

const ImageRgb8& Panorama() {
  static const ImageRgb8 image = reference::RandomImage(2048, 512, 6, 7);
  return image;
}

std::vector<SoftTemplate> Templates() {
  // Sizes of the station templates cut at 16 m (harness/templates.h), in pixels.
  const int sizes[4][2] = {{17, 22}, {14, 15}, {20, 36}, {18, 27}};
  std::vector<SoftTemplate> templates;
  for (int k = 0; k < 4; ++k) {
    ImageRgb8 t(sizes[k][0], sizes[k][1], 3);
    for (int v = 0; v < t.height; ++v)
      for (int u = 0; u < t.width; ++u)
        for (int c = 0; c < 3; ++c) t.at(u, v, c) = Panorama().at(300 * k + 100 + u, 200 + v, c);
    templates.push_back({"class" + std::to_string(k), k + 1, std::move(t)});
  }
  return templates;
}

std::vector<BearingHeatmap> BearingsOf(const SoftDetection& detection) {
  std::vector<BearingHeatmap> maps;
  for (const ClassHeatmaps& c : detection.classes) maps.push_back(c.bearing);
  return maps;
}
std::vector<std::string> NamesOf(const SoftDetection& detection) {
  std::vector<std::string> names;
  for (const ClassHeatmaps& c : detection.classes) names.push_back(c.class_name);
  return names;
}

void BM_SoftDetect4Classes3ScalesFlips(benchmark::State& state) {
  cv::setNumThreads(1);
  const SoftDetector detector({}, Templates(), Camera());
  SoftDetector::Workspace workspace;
  for (auto _ : state) benchmark::DoNotOptimize(detector.Detect(Panorama(), workspace));
  state.SetLabel("2048x512, 4 classes, scales 1/0.75/0.5, mirrored, one core");
}
BENCHMARK(BM_SoftDetect4Classes3ScalesFlips)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_SoftDetect4Classes3ScalesFlipsTwoThreads(benchmark::State& state) {
  cv::setNumThreads(2);
  const SoftDetector detector({}, Templates(), Camera());
  SoftDetector::Workspace workspace;
  for (auto _ : state) benchmark::DoNotOptimize(detector.Detect(Panorama(), workspace, 2));
  state.SetLabel("the same, levels on 2 threads (wall time)");
  cv::setNumThreads(1);
}
BENCHMARK(BM_SoftDetect4Classes3ScalesFlipsTwoThreads)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->UseRealTime();

void BM_SoftDetectorConstruction(benchmark::State& state) {
  cv::setNumThreads(1);
  for (auto _ : state) benchmark::DoNotOptimize(SoftDetector({}, Templates(), Camera()));
}
BENCHMARK(BM_SoftDetectorConstruction)->Unit(benchmark::kMillisecond);

void BM_HardDetect4Classes(benchmark::State& state) {
  cv::setNumThreads(1);
  const SoftDetection soft = SoftDetector({}, Templates(), Camera()).Detect(Panorama());
  const std::vector<BearingHeatmap> maps = BearingsOf(soft);
  const std::vector<std::string> names = NamesOf(soft);
  for (auto _ : state) benchmark::DoNotOptimize(DetectHard(maps, names, HardDetectorOptions{}));
  state.SetLabel("threshold + NMS on 4 x 360 bins");
}
BENCHMARK(BM_HardDetect4Classes)->Unit(benchmark::kMicrosecond);

struct Times {
  double thread_cpu_ms = 0.0;
  double wall_ms = 0.0;
};

double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

Times TimesOf(const auto& fn) {
  const double cpu = ThreadCpuMs();
  const auto start = std::chrono::steady_clock::now();
  fn();
  const double wall =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return {ThreadCpuMs() - cpu, wall};
}

// Medians of `runs` runs of fn, thread CPU and wall separately.
Times MedianTimes(int runs, const auto& fn) {
  std::vector<double> cpu, wall;
  for (int i = 0; i < runs; ++i) {
    const Times t = TimesOf(fn);
    cpu.push_back(t.thread_cpu_ms);
    wall.push_back(t.wall_ms);
  }
  std::sort(cpu.begin(), cpu.end());
  std::sort(wall.begin(), wall.end());
  return {cpu[runs / 2], wall[runs / 2]};
}

// Fast medians of 9 runs against the reference on the same input; prints the ratios.
void PrintSummary(int reference_rounds) {
  cv::setNumThreads(1);
  const SoftDetector detector({}, Templates(), Camera());
  SoftDetector::Workspace workspace;
  detector.Detect(Panorama(), workspace);  // sizes the workspace.
  const Times fast = MedianTimes(9, [&] { detector.Detect(Panorama(), workspace); });
  std::printf(
      "soft detector, 2048x512, 4 classes x 3 scales x 2 flips, one core: %.1f ms thread CPU, "
      "%.1f ms wall (medians of 9)\n",
      fast.thread_cpu_ms, fast.wall_ms);
  cv::setNumThreads(2);
  const Times two = MedianTimes(9, [&] { detector.Detect(Panorama(), workspace, 2); });
  cv::setNumThreads(1);
  std::printf("soft detector, the same on 2 threads: %.1f ms wall (median of 9)\n", two.wall_ms);
  const SoftDetection soft = detector.Detect(Panorama(), workspace);
  const std::vector<BearingHeatmap> maps = BearingsOf(soft);
  const std::vector<std::string> names = NamesOf(soft);
  const Times hard = MedianTimes(101, [&] { DetectHard(maps, names, HardDetectorOptions{}); });
  std::printf(
      "hard detector, 4 classes x 360 bins after the soft heatmaps: %.3f ms thread CPU, %.3f ms "
      "wall (medians of 101)\n",
      hard.thread_cpu_ms, hard.wall_ms);
  if (reference_rounds < 1) {
    std::printf("reference skipped (--reference_rounds=0)\n");
    return;
  }
  Times reference{1e300, 1e300};
  for (int i = 0; i < reference_rounds; ++i) {
    const Times t = TimesOf(
        [&] { reference::Detect(Panorama(), Camera(), Templates(), SoftDetectorOptions{}); });
    reference.thread_cpu_ms = std::min(reference.thread_cpu_ms, t.thread_cpu_ms);
    reference.wall_ms = std::min(reference.wall_ms, t.wall_ms);
  }
  std::printf(
      "reference (loops, double, no DFT): %.0f ms thread CPU, %.0f ms wall; speed-up %.0fx "
      "thread CPU, %.0fx wall (one core), %.0fx wall (2 threads)\n",
      reference.thread_cpu_ms, reference.wall_ms, reference.thread_cpu_ms / fast.thread_cpu_ms,
      reference.wall_ms / fast.wall_ms, reference.wall_ms / two.wall_ms);
}

}  // namespace
}  // namespace semloc::detection

int main(int argc, char** argv) {
  int reference_rounds = 1;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--reference_rounds=", 19) == 0) {
      reference_rounds = std::atoi(argv[i] + 19);
    } else {
      rest.push_back(argv[i]);
    }
  }
  int rest_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  semloc::detection::PrintSummary(reference_rounds);
  benchmark::Shutdown();
  return 0;
}
