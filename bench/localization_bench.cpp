// Localization timings (not run in CI), one thread.
//
// - pf_update: one ParticleFilter::Update (weights eq. 6-7, modes, low-variance resampling) of
//   10,000 particles against 4 soft heatmaps of 360 bins in the shipped station (27 landmarks,
//   4 classes); the cloud is restored before every iteration so each update sees the same
//   uniform cloud. Goal <= 2 ms.
// - pf_weights_fast / pf_weights_naive: the weights alone. Fast: per-update correlation tables;
//   per particle, its floor cell's list of landmarks in range and not occluded, their bearings
//   in float (vectorised), one table lookup per bump and, where two bumps of a class overlap,
//   the bins of each beyond their midpoint; particles visited cell by cell. Naive: each
//   particle's expected heatmaps rendered in full (eq. 7) and correlated.
// - grid_station / grid_office: GridLocalizer::Locate over the whole 88 m x 41 m station and
//   the 10 m x 10 m office at 10 cm x 1 deg from oracle bearings of one pose. Goals 1 s, 100 ms.
//
// A summary with interleaved medians and the naive/fast ratio is printed after the table.
//
//   build/bench/localization_bench [google-benchmark flags]
//
// Run it from the repository root (scene paths are relative to it).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <vector>

#include "core/angles.h"
#include "localization/grid_localizer.h"
#include "localization/particle_filter.h"
#include "scenes/scene.h"

namespace semloc::localization {
namespace {

scenes::SceneDescription Scene(const char* path) {
  scenes::LoadSceneOptions options;
  options.check_meshes = false;
  return scenes::LoadScene(path, options);
}

struct PfSetup {
  scenes::SceneDescription scene = Scene("scenes/station.yaml");
  ObjectMap map = scene.MakeObjectMap();
  ParticleFilter filter{ParticleFilterOptions{}, map, std::mt19937_64{1}};
  std::vector<Pose2> poses = filter.Poses();
  std::vector<double> weights = std::vector<double>(poses.size(), 1.0);
  std::vector<BearingHeatmap> heatmaps;

  PfSetup() {
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Pose2 truth{30.0, 12.0, 0.3};
    for (int c = 1; c <= static_cast<int>(map.class_names.size()); ++c) {
      BearingHeatmap h = filter.ExpectedHeatmap(truth, c, 360);
      // Soft-detector-like: the true bumps over a lukewarm background.
      for (double& v : h.values) v = std::min(1.0, 0.8 * v + 0.25 * unit(rng));
      heatmaps.push_back(std::move(h));
    }
  }
};

PfSetup& Pf() {
  static PfSetup setup;
  return setup;
}

LabelledBearings Oracle(const ObjectMap& map, const Pose2& pose, double range_m) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, DegToRad(1.0));
  LabelledBearings bearings;
  for (const Landmark& l : map.landmarks) {
    const Eigen::Vector2d xy = l.xyz_world.head<2>();
    if ((xy - Eigen::Vector2d(pose.x, pose.y)).norm() <= range_m) {
      bearings.push_back({l.class_id, WrapAngle(pose.BearingTo(xy) + noise(rng)), 1.0});
    }
  }
  return bearings;
}

struct GridSetup {
  scenes::SceneDescription scene;
  ObjectMap map;
  GridLocalizer localizer;
  LabelledBearings bearings;
  GridSetup(const char* path, const Pose2& pose, double range_m)
      : scene(Scene(path)),
        map(scene.MakeObjectMap()),
        localizer(GridLocalizerOptions{}, map, scene.floor_min, scene.floor_max),
        bearings(Oracle(map, pose, range_m)) {}
};

GridSetup& Station() {
  static GridSetup setup("scenes/station.yaml", {30.0, 12.0, 0.3}, 20.0);
  return setup;
}
GridSetup& Office() {
  static GridSetup setup("scenes/office.yaml", {3.0, 4.0, 1.0}, 15.0);
  return setup;
}

void BM_PfUpdate(benchmark::State& state) {
  PfSetup& pf = Pf();
  for (auto _ : state) {
    state.PauseTiming();
    pf.filter.SetParticles(pf.poses, pf.weights);
    state.ResumeTiming();
    benchmark::DoNotOptimize(pf.filter.Update(pf.heatmaps));
  }
}
BENCHMARK(BM_PfUpdate)->Name("pf_update")->Unit(benchmark::kMillisecond);

// Eq. 5 for one frame's odometry (20 readings of 50 ms) on 10,000 particles: composed at once
// (the default) or once per reading.
void BM_PfPredictFrame(benchmark::State& state, bool compose) {
  ParticleFilterOptions options;
  options.num_particles = 10000;
  options.motion.compose_readings = compose;
  ObjectMap map;
  map.class_names = {"c"};
  map.landmarks.push_back({1, 1, Eigen::Vector3d(0.0, 0.0, 1.0), 0.0});
  ParticleFilter filter(options, map, std::mt19937_64{1});
  std::vector<OdometrySample> readings;
  for (int k = 0; k <= 20; ++k) readings.push_back({0.05 * k, 1.2, 0.3});
  for (auto _ : state) filter.PredictOdometry(readings);
}
BENCHMARK_CAPTURE(BM_PfPredictFrame, composed, true)
    ->Name("pf_predict_frame_composed")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PfPredictFrame, per_reading, false)
    ->Name("pf_predict_frame_per_reading")
    ->Unit(benchmark::kMillisecond);

// One whole step of the filter on the station, as the loop runs it: eq. 5 for a frame's odometry
// (20 readings of 50 ms, composed) and the update with its resampling, for state.range(0)
// particles spread over the hall. The filter is single-threaded; the goal is >= 10 steps/s at
// 100,000 particles.
void BM_PfStep(benchmark::State& state) {
  PfSetup& pf = Pf();
  ParticleFilterOptions options;
  options.num_particles = static_cast<int>(state.range(0));
  ParticleFilter filter(options, pf.map, std::mt19937_64{4});
  std::vector<OdometrySample> readings;
  for (int k = 0; k <= 20; ++k) readings.push_back({0.05 * k, 1.2, 0.3});
  for (auto _ : state) {
    filter.PredictOdometry(readings);
    benchmark::DoNotOptimize(filter.Update(pf.heatmaps));
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PfStep)->Name("pf_step")->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_PfWeights(benchmark::State& state, LikelihoodImplementation implementation) {
  PfSetup& pf = Pf();
  pf.filter.SetParticles(pf.poses, pf.weights);
  for (auto _ : state) {
    benchmark::DoNotOptimize(pf.filter.LogLikelihoods(pf.heatmaps, implementation));
  }
}
BENCHMARK_CAPTURE(BM_PfWeights, fast, LikelihoodImplementation::kFast)
    ->Name("pf_weights_fast")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PfWeights, naive, LikelihoodImplementation::kNaive)
    ->Name("pf_weights_naive")
    ->Unit(benchmark::kMillisecond);

void BM_Grid(benchmark::State& state, GridSetup& (*setup)()) {
  GridSetup& grid = setup();
  for (auto _ : state) benchmark::DoNotOptimize(grid.localizer.Locate(grid.bearings));
  state.counters["bearings"] = static_cast<double>(grid.bearings.size());
}
BENCHMARK_CAPTURE(BM_Grid, station, &Station)->Name("grid_station")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Grid, office, &Office)->Name("grid_office")->Unit(benchmark::kMillisecond);

// Thread CPU time, so other processes on a shared machine do not inflate the figures.
double ThreadMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

template <typename F>
double Ms(F&& f) {
  const double start = ThreadMs();
  f();
  return ThreadMs() - start;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void PrintSummary() {
  PfSetup& pf = Pf();
  std::vector<double> update, fast, naive, station, office;
  for (int round = 0; round < 9; ++round) {
    pf.filter.SetParticles(pf.poses, pf.weights);
    update.push_back(Ms([&] { pf.filter.Update(pf.heatmaps); }));
    pf.filter.SetParticles(pf.poses, pf.weights);
    fast.push_back(
        Ms([&] { pf.filter.LogLikelihoods(pf.heatmaps, LikelihoodImplementation::kFast); }));
    naive.push_back(
        Ms([&] { pf.filter.LogLikelihoods(pf.heatmaps, LikelihoodImplementation::kNaive); }));
    if (round < 3) station.push_back(Ms([&] { Station().localizer.Locate(Station().bearings); }));
    office.push_back(Ms([&] { Office().localizer.Locate(Office().bearings); }));
  }
  double load[1] = {0.0};
  getloadavg(load, 1);
  std::printf("\nInterleaved medians of thread CPU time (one thread; load average %.1f):\n",
              load[0]);
  std::printf(
      "  PF update, 10,000 particles, 4 classes, 27 landmarks, 360 bins: %.2f ms (goal 2 ms)\n",
      Median(update));
  std::printf("  PF weights: fast %.2f ms, naive per-particle heatmaps %.2f ms (%.1fx)\n",
              Median(fast), Median(naive), Median(naive) / Median(fast));
  std::printf("  grid station 88 x 41 m at 10 cm x 1 deg, %zu bearings: %.0f ms (goal 1000 ms)\n",
              Station().bearings.size(), Median(station));
  std::printf("  grid office 10 x 10 m at 10 cm x 1 deg, %zu bearings: %.1f ms (goal 100 ms)\n",
              Office().bearings.size(), Median(office));
}

}  // namespace
}  // namespace semloc::localization

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  semloc::localization::PrintSummary();
  return 0;
}
