// Seed 002's depth super-resolution timings (not run in CI), one thread.
//
// A synthetic room corner: three slanted planes and a box, coloured per surface, measured on
// every third row and column (about the density of seed 002's tilting laser projected into a
// 60-degree camera). Each method upsamples the same input:
// - mrf_cold: SolveMrf with its default start (linear interpolation, coarse to fine) to
//   convergence (default tolerance);
//   goal <= 200 ms at 320 x 240 (seed 002: "less than 10 seconds").
// - mrf_warm: SolveMrf started from the previous frame's result (here the converged depth of a
//   frame 2 cm closer); goal <= 50 ms at 320 x 240.
// - diebel_thrun, nearest, linear, joint_bilateral, guided: the baselines, same input.
// Sizes 320 x 240 and 640 x 480. The RMSE against the exact depth is reported per row.
//
//   build/bench/depth_bench [google-benchmark flags]

#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "core/process_tuning.h"
#include "depth/baselines.h"
#include "depth/super_resolution.h"

namespace semloc::depth {
namespace {

struct Frame {
  ImageRgb8 rgb;
  Image<float> truth;
  SparseDepth depth;
};

// Depth of the synthetic corner at pixel (u, v) of a w x h image, `offset_m` closer.
Frame MakeFrame(int w, int h, double offset_m) {
  Frame f{ImageRgb8(w, h, 3), Image<float>(w, h, 1), {}};
  f.depth.width = w;
  f.depth.height = h;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const double x = u / static_cast<double>(w), y = v / static_cast<double>(h);
      int surface = x < 0.45 ? 0 : 1;
      double z = surface == 0 ? 3.0 + 2.0 * x : 4.8 - 1.5 * (x - 0.45);
      if (y > 0.75) surface = 2, z = 1.5 + 2.0 * (1.0 - y) * 4.0;  // the floor.
      if (x > 0.3 && x < 0.55 && y > 0.45 && y < 0.8) surface = 3, z = 2.2 + 0.3 * (x - 0.3);
      z -= offset_m;
      f.truth.at(u, v) = static_cast<float>(z);
      const int base[4][3] = {{180, 170, 150}, {150, 160, 190}, {90, 90, 100}, {200, 60, 40}};
      for (int c = 0; c < 3; ++c) {
        // A little texture, as on real walls, so the edge weights are not all one.
        const int texture = static_cast<int>(8.0 * std::sin(0.7 * u + 1.3 * c) * std::sin(0.5 * v));
        f.rgb.at(u, v, c) =
            static_cast<std::uint8_t>(std::clamp(base[surface][c] + texture, 0, 255));
      }
      if (u % 3 == 1 && v % 3 == 1) {
        f.depth.pixels.push_back(v * w + u);
        f.depth.depth_m.push_back(static_cast<float>(z));
      }
    }
  }
  return f;
}

double Rmse(const Image<float>& a, const Image<float>& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.data.size(); ++i) sum += std::pow(a.data[i] - b.data[i], 2);
  return std::sqrt(sum / a.data.size());
}

template <typename Method>
void Run(benchmark::State& state, Method method) {
  cv::setNumThreads(1);
  const Frame frame =
      MakeFrame(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 0.0);
  Image<float> out;
  for (auto _ : state) {
    out = method(frame);
    benchmark::DoNotOptimize(out.data.data());
  }
  state.counters["rmse_mm"] = 1000.0 * Rmse(out, frame.truth);
}

void BM_MrfCold(benchmark::State& state) {
  Run(state, [](const Frame& f) { return SolveMrf(f.rgb, f.depth, MrfOptions{}).depth_m; });
}
void BM_MrfWarm(benchmark::State& state) {
  const Frame previous =
      MakeFrame(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), -0.02);
  const Image<float> start = SolveMrf(previous.rgb, previous.depth, MrfOptions{}).depth_m;
  Run(state,
      [&start](const Frame& f) { return SolveMrf(f.rgb, f.depth, MrfOptions{}, &start).depth_m; });
}
void BM_DiebelThrun(benchmark::State& state) {
  Run(state, [](const Frame& f) { return SolveDiebelThrun(f.rgb, f.depth, MrfOptions{}).depth_m; });
}
void BM_Nearest(benchmark::State& state) {
  Run(state, [](const Frame& f) { return InterpolateNearest(f.depth); });
}
void BM_Linear(benchmark::State& state) {
  Run(state, [](const Frame& f) { return InterpolateLinear(f.depth); });
}
void BM_JointBilateral(benchmark::State& state) {
  Run(state,
      [](const Frame& f) { return JointBilateralUpsample(f.rgb, f.depth, FilterOptions{}); });
}
void BM_Guided(benchmark::State& state) {
  Run(state, [](const Frame& f) { return GuidedUpsample(f.rgb, f.depth, FilterOptions{}); });
}

#define SEMLOC_SIZES ->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMillisecond)
BENCHMARK(BM_MrfCold) SEMLOC_SIZES;
BENCHMARK(BM_MrfWarm) SEMLOC_SIZES;
BENCHMARK(BM_DiebelThrun) SEMLOC_SIZES;
BENCHMARK(BM_Nearest) SEMLOC_SIZES;
BENCHMARK(BM_Linear) SEMLOC_SIZES;
BENCHMARK(BM_JointBilateral) SEMLOC_SIZES;
BENCHMARK(BM_Guided) SEMLOC_SIZES;

}  // namespace
}  // namespace semloc::depth

int main(int argc, char** argv) {
  semloc::KeepFreedMemoryForReuse();  // as the semloc command line does.
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
