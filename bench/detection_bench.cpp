// Soft detector speed (issue 4; not run in CI).
//
// Heatmaps for 4 classes, 3 scales (1, 0.75, 0.5) and both flips on a 2048 x 512 panorama on one
// core, and the loop-by-loop reference of tests/detection (seed 000 eq. 1-4 as written) on the
// same input in the same run, for the speed-up. The panorama is synthetic (random colour patches
// with noise), the templates are crops of it of the station templates' sizes, so the bench needs
// no GL context.
//
//   build/bench/detection_bench [--reference_rounds=1] [google-benchmark flags]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "detection/soft_detector.h"
#include "tests/detection/reference_detector.h"
#include "tests/detection/test_images.h"

namespace semloc::detection {
namespace {

PanoramaCamera Camera() { return PanoramaCamera{}; }  // 2048 x 512.

const ImageRgb8& Panorama() {
  static const ImageRgb8 image = testing::RandomImage(2048, 512, 6, 7);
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

void BM_SoftDetect4Classes3ScalesFlips(benchmark::State& state) {
  cv::setNumThreads(1);
  const SoftDetector detector({}, Templates(), Camera());
  for (auto _ : state) benchmark::DoNotOptimize(detector.Detect(Panorama()));
  state.SetLabel("2048x512, 4 classes, scales 1/0.75/0.5, mirrored");
}
BENCHMARK(BM_SoftDetect4Classes3ScalesFlips)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_SoftDetectorConstruction(benchmark::State& state) {
  cv::setNumThreads(1);
  for (auto _ : state) benchmark::DoNotOptimize(SoftDetector({}, Templates(), Camera()));
}
BENCHMARK(BM_SoftDetectorConstruction)->Unit(benchmark::kMillisecond);

double MsOf(const auto& fn) {
  const auto start = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// Fast median of 9 runs against one reference run on the same input; prints the ratio.
void PrintSpeedUp(int reference_rounds) {
  cv::setNumThreads(1);
  const SoftDetector detector({}, Templates(), Camera());
  std::vector<double> fast;
  for (int i = 0; i < 9; ++i) fast.push_back(MsOf([&] { detector.Detect(Panorama()); }));
  std::sort(fast.begin(), fast.end());
  if (reference_rounds < 1) {
    std::printf("soft detector: fast %.1f ms (median of 9), reference skipped\n", fast[4]);
    return;
  }
  double reference = 1e300;
  for (int i = 0; i < reference_rounds; ++i) {
    reference = std::min(
        reference,
        MsOf([&] { reference::Detect(Panorama(), Camera(), Templates(), SoftDetectorOptions{}); }));
  }
  std::printf(
      "soft detector, 2048x512, 4 classes x 3 scales x 2 flips, one core: fast %.1f ms (median "
      "of 9), reference %.0f ms, speed-up %.0fx\n",
      fast[4], reference, reference / fast[4]);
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
  semloc::detection::PrintSpeedUp(reference_rounds);
  benchmark::Shutdown();
  return 0;
}
