// Panorama rendering throughput (not run in CI).
//
// Renders the shipped station scene (or, without it, a synthetic hall of boxes) at 2048 x 512
// with RGB, range, class and instance ids together, with the pose changing every frame, and
// prints panoramas/s beside the cost of the read-back alone: the same glReadPixels calls on an
// empty scene, measured in the same run.
//
//   build/bench/render_bench [--scene=scenes/station.yaml] [google-benchmark flags]
//
// Run it from the repository root (the default scene path is relative to it).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/angles.h"
#include "scenes/scene.h"
#include "sim/renderer.h"
#include "sim/simulator.h"
#include "sim/world.h"

namespace semloc::sim {
namespace {

namespace fs = std::filesystem;

// 500 boxes of assorted sizes in an 88 x 41 m hall with walls, floor and ceiling: the shape
// of PROBES.md's scene, with far fewer triangles (boxes have 12).
scenes::SceneDescription SyntheticHall() {
  scenes::SceneDescription scene;
  scene.name = "synthetic-hall";
  scene.floor_max = Eigen::Vector2d(88, 41);
  scene.ceiling_height = 12;
  auto box = [&](Eigen::Vector3d size, Eigen::Vector3d centre, const char* material) {
    scenes::StructureElement element;
    element.box_size = size;
    element.placement.xyz = centre;
    element.material = material;
    scene.structure.push_back(element);
  };
  box({88, 41, 0.2}, {44, 20.5, -0.1}, "stone");
  box({88, 41, 0.2}, {44, 20.5, 12.1}, "plaster");
  box({88, 0.2, 12}, {44, -0.1, 6}, "brick");
  box({88, 0.2, 12}, {44, 41.1, 6}, "brick");
  box({0.2, 41, 12}, {-0.1, 20.5, 6}, "brick");
  box({0.2, 41, 12}, {88.1, 20.5, 6}, "brick");
  for (int i = 0; i < 500; ++i) {
    const double x = 2 + std::fmod(i * 17.31, 84.0), y = 2 + std::fmod(i * 7.77, 37.0);
    const double s = 0.3 + std::fmod(i * 0.137, 1.2);
    box({s, s, 2 * s}, {x, y, s}, i % 2 ? "wood" : "metal");
  }
  scene.robot.camera_height = 1.6;
  scene.trajectory = scenes::TrajectorySpec{.waypoints = {{10, 20}, {78, 20}, {78, 30}}};
  return scene;
}

struct Setup {
  scenes::SceneDescription scene;
  std::vector<Pose2> poses;
  PanoramaCamera camera;
};

Setup LoadSetup(const fs::path& scene_path) {
  Setup setup;
  setup.scene = fs::exists(scene_path) ? scenes::LoadScene(scene_path) : SyntheticHall();
  setup.poses = setup.scene.TrajectoryFramePoses();
  if (setup.poses.empty()) setup.poses.push_back(setup.scene.StartPose());
  setup.camera.width = 2048;
  setup.camera.height = 512;
  return setup;
}

// Running means of the renderer's own timings, reported as counters.
struct StatsSum {
  double draw_ms = 0, read_back_ms = 0, resample_ms = 0, triangles = 0;
  int n = 0;
  void Add(const RenderStats& stats) {
    draw_ms += stats.draw_ms;
    read_back_ms += stats.read_back_ms;
    resample_ms += stats.resample_ms;
    triangles += static_cast<double>(stats.triangles);
    ++n;
  }
  void Report(benchmark::State& state) const {
    if (n == 0) return;
    state.counters["draw_ms"] = draw_ms / n;
    state.counters["read_back_ms"] = read_back_ms / n;
    state.counters["resample_ms"] = resample_ms / n;
    state.counters["triangles"] = triangles / n;
  }
};

void Register(const std::shared_ptr<Setup>& setup, const RendererOptions& options,
              const std::string& suffix) {
  auto world = std::make_shared<World>(setup->scene);
  auto renderer = std::make_shared<PanoramaRenderer>(*world, options);
  // The first frame builds the view layout and resampling tables for the camera; time the
  // steady state.
  renderer->Render(setup->poses[0], setup->scene.robot.camera_height, setup->camera);
  benchmark::RegisterBenchmark(("panorama/" + setup->scene.name + suffix).c_str(),
                               [setup, world, renderer](benchmark::State& state) {
                                 StatsSum sum;
                                 size_t k = 0;
                                 for (auto _ : state) {
                                   const Pose2& pose = setup->poses[k++ % setup->poses.size()];
                                   benchmark::DoNotOptimize(renderer->Render(
                                       pose, setup->scene.robot.camera_height, setup->camera));
                                   sum.Add(renderer->last_stats());
                                 }
                                 sum.Report(state);
                                 state.counters["panoramas_per_s"] =
                                     benchmark::Counter(static_cast<double>(state.iterations()),
                                                        benchmark::Counter::kIsRate);
                               })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->ComputeStatistics("min", [](const std::vector<double>& v) {
        return *std::min_element(v.begin(), v.end());
      });
}

void RegisterAll(const fs::path& scene_path) {
  auto setup = std::make_shared<Setup>(LoadSetup(scene_path));

  Register(setup, RendererOptions{}, "");
  for (int views : {6, 8}) {
    RendererOptions options;
    options.side_views = views;
    Register(setup, options, "/side_views:" + std::to_string(views));
  }
  for (int views : {4, 8}) {
    RendererOptions options;
    options.side_views = views;
    options.resolution_scale = 0.5;
    Register(setup, options, "/side_views:" + std::to_string(views) + "/resolution_scale:0.5");
    options.resolution_scale = 0.8;
    Register(setup, options, "/side_views:" + std::to_string(views) + "/resolution_scale:0.8");
  }
  RendererOptions no_culling;
  no_culling.cull_back_faces = false;
  Register(setup, no_culling, "/no_back_face_culling");

  // The whole frame the CLI asks for: panorama plus annotations with visible fractions.
  auto simulator = std::make_shared<Simulator>(setup->scene);
  simulator->Render(setup->poses[0], setup->camera);
  benchmark::RegisterBenchmark(("frame_with_annotations/" + setup->scene.name).c_str(),
                               [setup, simulator](benchmark::State& state) {
                                 size_t k = 0;
                                 for (auto _ : state) {
                                   benchmark::DoNotOptimize(simulator->Render(
                                       setup->poses[k++ % setup->poses.size()], setup->camera));
                                 }
                                 state.counters["frames_per_s"] =
                                     benchmark::Counter(static_cast<double>(state.iterations()),
                                                        benchmark::Counter::kIsRate);
                               })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();

  // An empty scene: clears, the same glReadPixels of the same atlas, and the resampling; its
  // read_back_ms counter is the read-back alone.
  auto empty = std::make_shared<Setup>(*setup);
  empty->scene = scenes::SceneDescription{};
  empty->scene.name = "empty";
  empty->scene.robot.camera_height = setup->scene.robot.camera_height;
  Register(empty, RendererOptions{}, "");
}

}  // namespace
}  // namespace semloc::sim

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::filesystem::path scene_path = "scenes/station.yaml";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--scene=", 0) == 0) scene_path = arg.substr(8);
  }
  semloc::sim::RegisterAll(scene_path);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
