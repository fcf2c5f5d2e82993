// Image degradations' cost per 2048 x 512 panorama (not run in CI).
//
// Degrades a textured panorama with a range image by the shipped station's model (a 10 ms
// exposure while driving and turning, read and shot noise, a lighting field) and by each of its
// stages alone, at the thread counts given (OpenCV's pool; 1 = this thread only).
//
//   build/bench/degradation_bench [google-benchmark flags]

#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>
#include <random>

#include "core/degradation_model.h"
#include "core/panorama.h"
#include "sim/degradation.h"

namespace semloc::sim {
namespace {

Panorama Textured(int width, int height) {
  Panorama panorama;
  panorama.camera.width = width;
  panorama.camera.height = height;
  panorama.rgb = ImageRgb8(width, height, 3, 0);
  panorama.range = ImageF32(width, height, 1, 0.0f);
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<int> level(0, 255);
  std::uniform_real_distribution<float> range(1.0f, 20.0f);
  for (std::uint8_t& value : panorama.rgb.data) value = static_cast<std::uint8_t>(level(rng));
  for (float& value : panorama.range.data) value = range(rng);
  return panorama;
}

DegradationModel Station() {
  DegradationModel model;
  model.exposure_time_s = 0.01;
  model.gaussian_sigma = 2.0;
  model.shot_noise_scale = 0.2;
  model.lighting_variation = 0.06;
  model.lighting_cycles = 2;
  return model;
}

DegradationModel Only(const char* stage) {
  const DegradationModel station = Station();
  DegradationModel model;
  const std::string s = stage;
  if (s == "blur") model.exposure_time_s = station.exposure_time_s;
  if (s == "noise") {
    model.gaussian_sigma = station.gaussian_sigma;
    model.shot_noise_scale = station.shot_noise_scale;
  }
  if (s == "lighting") model.lighting_variation = station.lighting_variation;
  if (s == "downsample") model.downsample_factor = 2.0;
  if (s == "gamma") model.gamma = 1.2;
  return model;
}

void Run(benchmark::State& state, const DegradationModel& model) {
  cv::setNumThreads(static_cast<int>(state.range(0)));
  const Panorama input = Textured(2048, 512);
  const CameraMotion motion{.linear_speed = 1.2, .motion_bearing = 0.0, .angular_speed = 0.3};
  std::mt19937_64 rng(7);
  Panorama panorama = input;
  for (auto _ : state) {
    state.PauseTiming();
    panorama.rgb = input.rgb;
    state.ResumeTiming();
    ApplyDegradations(model, motion, rng, panorama);
    benchmark::DoNotOptimize(panorama.rgb.data.data());
  }
  cv::setNumThreads(-1);
}

void BM_Station(benchmark::State& state) { Run(state, Station()); }
void BM_Stage(benchmark::State& state, const char* stage) { Run(state, Only(stage)); }

BENCHMARK(BM_Station)->Name("station")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Stage, blur, "blur")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Stage, noise, "noise")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Stage, lighting, "lighting")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Stage, downsample, "downsample")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Stage, gamma, "gamma")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace semloc::sim

BENCHMARK_MAIN();
