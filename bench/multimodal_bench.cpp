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
//   class); detect_six_classes_cascade: the same with DetectSearch::kCascade;
// - multimodal_pass: the whole per-frame pass: MRF super-resolution of a sparse depth, normals,
//   six detectors, 3D features and the logistic models of every candidate; goal <= 2 s;
//   /0 with the exact search, /1 with the cascade at a slack of 8 (log-odds).
//
//   build/bench/multimodal_bench [--detectors=DIR] [--views=N] [google-benchmark flags]
//
// With --views, the detect_* timings are per view (items_per_second is views per second).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <opencv2/core.hpp>
#include <random>
#include <string>

#include "core/camera_image.h"
#include "core/process_tuning.h"
#include "depth/normals.h"
#include "depth/super_resolution.h"
#include "harness/multimodal_views.h"
#include "harness/scene_file.h"
#include "multimodal/evaluation.h"
#include "multimodal/features_3d.h"
#include "multimodal/image_detector.h"
#include "multimodal/logistic.h"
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

// --detectors=DIR loads the six detectors `semloc multimodal train` wrote into DIR, and
// --views=N searches N office clutter views (scenes 500 onwards of seed 1, never trained on)
// instead of the synthetic image: the detectors and pictures of the evaluation.
struct Config {
  std::string detectors;
  int views = 0;
};
Config& Flags() {
  static Config config;
  return config;
}

struct Fixture {
  std::vector<ImageRgb8> images;
  std::vector<ImageDetector> detectors;
  Fixture() {
    const Config& config = Flags();
    if (config.views > 0) {
      const harness::SceneFile file = harness::LoadSceneFile("scenes/office.yaml", {});
      harness::MultimodalViewOptions options;
      options.first_scene = 500;
      options.views_per_scene = 5;
      options.scenes = (config.views + 4) / 5;
      harness::GenerateMultimodalViews(file.scene, options, [&](const harness::MultimodalView& v) {
        if (static_cast<int>(images.size()) < config.views) images.push_back(v.image.rgb);
      });
    } else {
      images.push_back(MakeImage());
    }
    if (!config.detectors.empty()) {
      for (const char* name : {"mug", "cup", "monitor", "clock", "door_handle", "ski_boot"}) {
        detectors.push_back(
            ImageDetector::Load(config.detectors + "/detector_" + name + ".yml.gz"));
      }
    } else {
      const ImageRgb8 synthetic = MakeImage();
      for (std::uint64_t c = 0; c < 6; ++c) detectors.push_back(TrainDetector(synthetic, 11 + c));
    }
  }
};

const Fixture& Shared() {
  static const Fixture fixture;
  return fixture;
}

void BM_Ncc(benchmark::State& state) {
  const PatchChannels channels = MakePatchChannels(Shared().images[0]);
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
  const PatchChannels channels = MakePatchChannels(Shared().images[0]);
  const PatchDictionary& dictionary = Shared().detectors[0].dictionary();
  for (auto _ : state) benchmark::DoNotOptimize(PatchResponses(channels, dictionary));
  state.counters["patches"] = static_cast<double>(dictionary.patches.size());
}
BENCHMARK(BM_Responses)->Unit(benchmark::kMillisecond);

// Per image, when there are several.
void BM_DetectOneClass(benchmark::State& state) {
  const ImageDetector& detector = Shared().detectors[0];
  for (auto _ : state) {
    for (const ImageRgb8& image : Shared().images) {
      benchmark::DoNotOptimize(detector.Detect(image, -6.9));
    }
  }
  state.SetItemsProcessed(state.iterations() * Shared().images.size());
}
BENCHMARK(BM_DetectOneClass)->Unit(benchmark::kMillisecond);

void BM_DetectSixClasses(benchmark::State& state) {
  for (auto _ : state) {
    for (const ImageRgb8& image : Shared().images) {
      for (const ImageDetector& d : Shared().detectors) {
        benchmark::DoNotOptimize(d.Detect(image, -6.9));
      }
    }
  }
  state.SetItemsProcessed(state.iterations() * Shared().images.size());
}
BENCHMARK(BM_DetectSixClasses)->Unit(benchmark::kMillisecond);

void BM_DetectSixClassesShared(benchmark::State& state) {
  std::vector<const ImageDetector*> detectors;
  for (const ImageDetector& d : Shared().detectors) detectors.push_back(&d);
  for (auto _ : state) {
    for (const ImageRgb8& image : Shared().images) {
      benchmark::DoNotOptimize(ImageDetector::DetectMany(detectors, image, -6.9));
    }
  }
  state.SetItemsProcessed(state.iterations() * Shared().images.size());
}
BENCHMARK(BM_DetectSixClassesShared)->Unit(benchmark::kMillisecond);

// DetectMany with the cascade search (the rejection trace); the counters give both searches'
// detections per view (the cascade's are some of the exact search's).
void BM_DetectSixClassesCascade(benchmark::State& state) {
  const double slack = static_cast<double>(state.range(0));  // log-odds.
  std::vector<const ImageDetector*> detectors;
  for (const ImageDetector& d : Shared().detectors) detectors.push_back(&d);
  for (auto _ : state) {
    for (const ImageRgb8& image : Shared().images) {
      benchmark::DoNotOptimize(
          ImageDetector::DetectMany(detectors, image, -6.9, DetectSearch::kCascade, slack));
    }
  }
  size_t exact = 0, cascade = 0;
  for (const ImageRgb8& image : Shared().images) {
    for (const auto& found : ImageDetector::DetectMany(detectors, image, -6.9)) {
      exact += found.size();
    }
    for (const auto& found :
         ImageDetector::DetectMany(detectors, image, -6.9, DetectSearch::kCascade, slack)) {
      cascade += found.size();
    }
  }
  state.SetItemsProcessed(state.iterations() * Shared().images.size());
  state.counters["exact_detections"] = static_cast<double>(exact) / Shared().images.size();
  state.counters["cascade_detections"] = static_cast<double>(cascade) / Shared().images.size();
}
BENCHMARK(BM_DetectSixClassesCascade)
    ->Arg(0)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond);

// The whole per-frame pass on a synthetic frame: a slanted wall and a floor measured on every
// third row and column (about the tilting laser's density in the camera image), super-resolved
// by the MRF (default options, cold start) into the scene representation with normals; the
// six detectors over the image; the 17 3D features and a logistic model for every candidate
// with P > 0.001 after suppression at IoU 0.5.
void BM_MultimodalPass(benchmark::State& state) {
  const DetectSearch search = state.range(0) == 0 ? DetectSearch::kExact : DetectSearch::kCascade;
  const Fixture& f = Shared();
  const PinholeCamera camera = PinholeCamera::FromFieldOfView(kWidth, kHeight, 60.0 * M_PI / 180);
  depth::SparseDepth sparse;
  sparse.width = kWidth;
  sparse.height = kHeight;
  for (int v = 1; v < kHeight; v += 3) {
    for (int u = 1; u < kWidth; u += 3) {
      sparse.pixels.push_back(v * kWidth + u);
      sparse.depth_m.push_back(v > 300 ? static_cast<float>(1.25 / std::tan((v - 240) / 554.0))
                                       : static_cast<float>(3.0 + 2.0 * u / kWidth));
    }
  }
  CameraSensor sensor;
  const Eigen::Isometry3d T_floor_camera = FloorFromCamera(sensor);
  std::vector<const ImageDetector*> detectors;
  for (const ImageDetector& d : f.detectors) detectors.push_back(&d);
  LogisticModel model;
  model.theta = Eigen::VectorXd::Constant(1 + kNumFeatures3d, 0.1);
  const double min_log_odds = std::log(0.001 / 0.999);
  size_t candidates = 0;
  double sr_ms = 0.0, normals_ms = 0.0, detect_ms = 0.0, features_ms = 0.0;
  const auto ms_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
  };
  for (auto _ : state) {
    auto t = std::chrono::steady_clock::now();
    const depth::SuperResolutionResult dense = depth::SolveMrf(f.images[0], sparse, {});
    sr_ms += ms_since(t);
    t = std::chrono::steady_clock::now();
    const SceneRepresentation scene =
        depth::MakeSceneRepresentation(f.images[0], dense.depth_m, camera);
    normals_ms += ms_since(t);
    t = std::chrono::steady_clock::now();
    std::vector<std::vector<Detection>> found =
        ImageDetector::DetectMany(detectors, f.images[0], min_log_odds, search, 8.0);
    detect_ms += ms_since(t);
    t = std::chrono::steady_clock::now();
    candidates = 0;
    for (std::vector<Detection>& one : found) {
      for (const Detection& d : NonMaximumSuppression(std::move(one), 0.5)) {
        const Features3d f3d = ComputeFeatures3d(scene, d.box, T_floor_camera);
        benchmark::DoNotOptimize(
            model.Probability(FeatureVector(FeatureSet::kMultimodal, d.score, f3d)));
        ++candidates;
      }
    }
    features_ms += ms_since(t);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["sr_ms"] = sr_ms / n;
  state.counters["normals_ms"] = normals_ms / n;
  state.counters["detect_ms"] = detect_ms / n;
  state.counters["features_ms"] = features_ms / n;
  state.counters["candidates"] = static_cast<double>(candidates);
}
BENCHMARK(BM_MultimodalPass)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace semloc::multimodal

int main(int argc, char** argv) {
  // Our own flags first, then Google Benchmark's.
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--detectors=", 0) == 0) {
      semloc::multimodal::Flags().detectors = arg.substr(12);
    } else if (arg.rfind("--views=", 0) == 0) {
      semloc::multimodal::Flags().views = std::stoi(arg.substr(8));
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  semloc::KeepFreedMemoryForReuse();
  semloc::multimodal::Shared();  // trained, loaded or rendered before any timing.  // as the semloc
                                 // command line does.
  cv::setNumThreads(1);          // the goals are per core.
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
