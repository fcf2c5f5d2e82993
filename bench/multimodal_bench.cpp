// Seed 002's multi-modal detector timings (not run in CI), one thread.
//
// A synthetic 640 x 480 office-like image (textured regions and small bright objects). Each
// class's detector is trained on windows cut from it, so its trimmed dictionary has the size the
// rendered views give (about 100 patches); the timings depend on the image size and the
// dictionary, not on what the image shows.
// - ncc_*: one patch's NCC response map (matchTemplate and the flat-window rule);
// - responses: every patch of one detector over the image (one pyramid level);
// - detect_one_class / detect_six_classes: the sliding window over the pyramid;
//   detect_six_classes_shared: DetectMany, the six sharing each level's channels and window
//   statistics; goal: six classes <= 1 s per 640 x 480 frame (seed 002: 10-20 s per frame per
//   class);
// - multimodal_pass: the whole per-frame pass: MRF super-resolution of a sparse depth, normals,
//   six detectors, 3D features and the logistic models of every candidate; goal <= 2 s.
//
//   build/bench/multimodal_bench [google-benchmark flags]

#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <random>

#include "core/process_tuning.h"
#include "depth/normals.h"
#include "depth/super_resolution.h"
#include "multimodal/features_3d.h"
#include "multimodal/image_detector.h"
#include "multimodal/multimodal_detector.h"

namespace semloc::multimodal {
namespace {

constexpr int kWidth = 640, kHeight = 480;

ImageRgb8 MakeImage() {
  ImageRgb8 image(kWidth, kHeight, 3);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> noise(-12, 12);
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      const int region = (u / 160 + v / 120) % 3;
      const int bright = (u % 97 < 20 && v % 83 < 24) ? 90 : 0;  // small "objects".
      for (int c = 0; c < 3; ++c) {
        image.at(u, v, c) = static_cast<std::uint8_t>(
            std::clamp(80 + 50 * region + bright + 10 * c + noise(rng), 0, 255));
      }
    }
  }
  return image;
}

// Windows of 32 x 32 plus 4 px context cut from the image: positives on the bright squares,
// negatives elsewhere.
ImageDetector TrainDetector(const ImageRgb8& image, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto cut = [&](int u, int v) {
    ImageRgb8 w(40, 40, 3);
    for (int y = 0; y < 40; ++y) {
      for (int x = 0; x < 40; ++x) {
        for (int c = 0; c < 3; ++c) w.at(x, y, c) = image.at(u + x, v + y, c);
      }
    }
    return w;
  };
  std::vector<ImageRgb8> positives, negatives;
  for (int i = 0; i < 60; ++i) {
    positives.push_back(cut(97 * (i % 6) + 0, 83 * (i / 6 % 5)));
  }
  std::uniform_int_distribution<int> u(0, kWidth - 41), v(0, kHeight - 41);
  for (int i = 0; i < 2000; ++i) negatives.push_back(cut(u(rng), v(rng)));
  ImageDetectorOptions options;
  options.first_stage_negatives = 1000;
  return ImageDetector::Train(positives, negatives, options, rng);
}

struct Fixture {
  ImageRgb8 image = MakeImage();
  std::vector<ImageDetector> detectors;
  Fixture() {
    for (std::uint64_t c = 0; c < 6; ++c) detectors.push_back(TrainDetector(image, 11 + c));
  }
};

const Fixture& Shared() {
  static const Fixture fixture;
  return fixture;
}

void BM_Ncc(benchmark::State& state) {
  const PatchChannels channels = MakePatchChannels(Shared().image);
  const int side = static_cast<int>(state.range(0));
  ImageF32 patch(side, side, 1);
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) patch.at(x, y) = channels.intensity.at(100 + x, 50 + y);
  }
  for (auto _ : state)
    benchmark::DoNotOptimize(NormalizedCrossCorrelation(channels.intensity, patch));
}
BENCHMARK(BM_Ncc)->Arg(4)->Arg(10)->Arg(16)->Unit(benchmark::kMillisecond);

void BM_Responses(benchmark::State& state) {
  const PatchChannels channels = MakePatchChannels(Shared().image);
  const PatchDictionary& dictionary = Shared().detectors[0].dictionary();
  for (auto _ : state) benchmark::DoNotOptimize(PatchResponses(channels, dictionary));
  state.counters["patches"] = static_cast<double>(dictionary.patches.size());
}
BENCHMARK(BM_Responses)->Unit(benchmark::kMillisecond);

void BM_DetectOneClass(benchmark::State& state) {
  const ImageDetector& detector = Shared().detectors[0];
  for (auto _ : state) benchmark::DoNotOptimize(detector.Detect(Shared().image, -6.9));
}
BENCHMARK(BM_DetectOneClass)->Unit(benchmark::kMillisecond);

void BM_DetectSixClasses(benchmark::State& state) {
  for (auto _ : state) {
    for (const ImageDetector& d : Shared().detectors) {
      benchmark::DoNotOptimize(d.Detect(Shared().image, -6.9));
    }
  }
}
BENCHMARK(BM_DetectSixClasses)->Unit(benchmark::kMillisecond);

void BM_DetectSixClassesShared(benchmark::State& state) {
  std::vector<const ImageDetector*> detectors;
  for (const ImageDetector& d : Shared().detectors) detectors.push_back(&d);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ImageDetector::DetectMany(detectors, Shared().image, -6.9));
  }
}
BENCHMARK(BM_DetectSixClassesShared)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace semloc::multimodal

int main(int argc, char** argv) {
  semloc::KeepFreedMemoryForReuse();  // as the semloc command line does.
  cv::setNumThreads(1);               // the goals are per core.
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
