// Panorama rendering throughput (not run in CI).
//
// Renders the shipped station scene (or, without it, a synthetic hall of boxes) at 2048 x 512
// with RGB, range, class and instance ids together, with the pose changing every frame, and
// prints panoramas/s beside the cost of the read-back alone: the same glReadPixels calls on an
// empty scene, measured in the same run.
//
//   build/bench/render_bench [--scene=scenes/station.yaml] [--summary_rounds=40]
//                            [google-benchmark flags]
//
// Run it from the repository root (the default scene path is relative to it).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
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
// of the probe scene of docs/renderer.md, with far fewer triangles (boxes have 12).
scenes::SceneDescription SyntheticHall() {
  scenes::SceneDescription scene;
  scene.name = "synthetic-hall";
  scene.floor_max = Eigen::Vector2d(88, 41);
  scene.ceiling_height_m = 12;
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
  scene.robot.camera_height_m = 1.6;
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
  // The scene's own panorama camera (elevation range and model) at 2048 x 512.
  setup.camera = setup.scene.sensors.panorama;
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

long SceneTriangles(const World& world) {
  long triangles = 0;
  for (const WorldInstance& instance : world.instances()) {
    triangles += static_cast<long>(instance.asset->NumTriangles());
  }
  return triangles;
}

double Min(const std::vector<double>& values) {
  return *std::min_element(values.begin(), values.end());
}

// A frame loop as a dataset writer runs it: RenderInto one Panorama (`reuse`), or Render a new
// one per frame.
void Register(const std::shared_ptr<Setup>& setup, const RendererOptions& options,
              const std::string& suffix, bool reuse = true) {
  auto world = std::make_shared<World>(setup->scene);
  auto renderer = std::make_shared<PanoramaRenderer>(*world, options);
  // The first frame builds the view layout and resampling tables for the camera; time the
  // steady state.
  renderer->Render(setup->poses[0], setup->scene.robot.camera_height_m, setup->camera);
  const long scene_triangles = SceneTriangles(*world);
  auto run = [setup, world, renderer, scene_triangles, reuse](benchmark::State& state) {
    StatsSum sum;
    size_t k = 0;
    Panorama panorama;
    for (auto _ : state) {
      const Pose2& pose = setup->poses[k++ % setup->poses.size()];
      if (reuse) {
        renderer->RenderInto(pose, setup->scene.robot.camera_height_m, setup->camera, panorama);
        benchmark::DoNotOptimize(panorama.rgb.data.data());
      } else {
        benchmark::DoNotOptimize(
            renderer->Render(pose, setup->scene.robot.camera_height_m, setup->camera));
      }
      sum.Add(renderer->last_stats());
    }
    sum.Report(state);
    state.counters["scene_triangles"] = static_cast<double>(scene_triangles);
    state.counters["panoramas_per_s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  };
  benchmark::RegisterBenchmark(("panorama/" + setup->scene.name + suffix).c_str(), run)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->ComputeStatistics("min", Min);
}

// One renderer configuration of the summary and its timings per round.
struct SummaryConfig {
  std::string name;
  RendererOptions options;
  std::unique_ptr<World> world;
  std::unique_ptr<PanoramaRenderer> renderer;
  std::vector<double> frame_ms, cpu_ms, draw_ms, read_back_ms, resample_ms;
  bool reuse = true;  // RenderInto one Panorama rather than Render a new one per frame.
  Panorama panorama;
};

// CPU time of all threads of the process (ours, llvmpipe's and OpenCV's): unlike wall time it
// barely changes when other processes load the machine.
double ProcessCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double Median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

std::vector<SummaryConfig> SummaryConfigs() {
  std::vector<SummaryConfig> configs;
  auto add = [&](std::string name, RendererOptions options) {
    configs.push_back(SummaryConfig{std::move(name), options});
  };
  add("default (RenderInto: reused images)", RendererOptions{});
  add("default, Render (new images each frame)", RendererOptions{});
  configs.back().reuse = false;
  RendererOptions trilinear;
  trilinear.trilinear_filtering = true;
  add("trilinear_filtering", trilinear);
  RendererOptions coarse;
  coarse.resolution_scale = 0.8;
  add("resolution_scale 0.8", coarse);
  RendererOptions full;
  full.resolution_scale = 1.0;
  add("resolution_scale 1", full);
  RendererOptions cube_like;
  cube_like.side_views = 4;
  cube_like.resolution_scale = 1.0;
  add("4 side views, resolution_scale 1", cube_like);
  RendererOptions no_culling;
  no_culling.cull_back_faces = false;
  add("no back-face culling", no_culling);
  RendererOptions up_view;
  up_view.max_side_elevation = DegToRad(45.0);
  add("up/down views beyond 45 deg", up_view);
  return configs;
}

// One frame of `config` at `pose`, its timings appended.
void TimeFrame(SummaryConfig& config, const Pose2& pose, double height,
               const PanoramaCamera& camera) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = ProcessCpuMs();
  if (config.reuse) {
    config.renderer->RenderInto(pose, height, camera, config.panorama);
    benchmark::DoNotOptimize(config.panorama.rgb.data.data());
  } else {
    benchmark::DoNotOptimize(config.renderer->Render(pose, height, camera));
  }
  config.cpu_ms.push_back(ProcessCpuMs() - cpu_start);
  config.frame_ms.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  const RenderStats& stats = config.renderer->last_stats();
  config.draw_ms.push_back(stats.draw_ms);
  config.read_back_ms.push_back(stats.read_back_ms);
  config.resample_ms.push_back(stats.resample_ms);
}

// The summary figures, measured robustly on a shared machine: rounds alternate between every
// configuration and the empty scene, and medians are taken, so load from other processes hits
// all of them alike.
void PrintSummary(const Setup& setup, int rounds) {
  std::vector<SummaryConfig> configs = SummaryConfigs();
  const double height = setup.scene.robot.camera_height_m;
  for (SummaryConfig& config : configs) {
    config.world = std::make_unique<World>(setup.scene);
    config.renderer = std::make_unique<PanoramaRenderer>(*config.world, config.options);
    config.renderer->Render(setup.poses[0], height, setup.camera);
  }
  scenes::SceneDescription empty_scene;
  empty_scene.robot.camera_height_m = height;
  World empty_world(empty_scene);
  PanoramaRenderer empty(empty_world);
  empty.Render(setup.poses[0], height, setup.camera);
  std::vector<double> empty_read_back_ms;

  for (int round = 0; round < rounds; ++round) {
    const Pose2& pose = setup.poses[round % setup.poses.size()];
    for (SummaryConfig& config : configs) TimeFrame(config, pose, height, setup.camera);
    benchmark::DoNotOptimize(empty.Render(pose, height, setup.camera));
    empty_read_back_ms.push_back(empty.last_stats().read_back_ms);
  }
  std::printf(
      "\nsummary: %s, %ld scene triangles, %d x %d %s, RGB + range + class + instance, "
      "%d interleaved rounds, medians\n",
      setup.scene.name.c_str(), SceneTriangles(*configs[0].world), setup.camera.width,
      setup.camera.height, ToString(setup.camera.model).c_str(), rounds);
  for (const SummaryConfig& config : configs) {
    const RenderStats& stats = config.renderer->last_stats();
    std::printf(
        "  %-34s %5.1f panoramas/s  (%5.1f ms: draw %5.1f, read-back %4.2f, resample %4.1f; "
        "cpu %5.1f ms; "
        "atlas %d x %d, %ld triangles drawn, %d draws)\n",
        config.name.c_str(), 1000.0 / Median(config.frame_ms), Median(config.frame_ms),
        Median(config.draw_ms), Median(config.read_back_ms), Median(config.resample_ms),
        Median(config.cpu_ms), stats.atlas_width, stats.atlas_height, stats.triangles,
        stats.draw_calls);
  }
  std::printf(
      "  read-back alone (the same glReadPixels on an empty scene): %.2f ms = %.1f%% of "
      "a default frame\n",
      Median(empty_read_back_ms), 100.0 * Median(empty_read_back_ms) / Median(configs[0].frame_ms));
}

std::shared_ptr<Setup> RegisterAll(const fs::path& scene_path) {
  auto setup = std::make_shared<Setup>(LoadSetup(scene_path));
  Register(setup, RendererOptions{}, "");
  Register(setup, RendererOptions{}, "/new_images_per_frame", /*reuse=*/false);
  for (int views : {4, 8}) {
    RendererOptions options;
    options.side_views = views;
    options.resolution_scale = 1.0;
    Register(setup, options, "/side_views:" + std::to_string(views) + "/resolution_scale:1");
  }
  RendererOptions no_culling;
  no_culling.cull_back_faces = false;
  Register(setup, no_culling, "/no_back_face_culling");

  // The whole frame the CLI asks for: panorama plus annotations with visible fractions.
  auto simulator = std::make_shared<Simulator>(setup->scene);
  simulator->Render(setup->poses[0], setup->camera);
  benchmark::RegisterBenchmark(
      ("frame_with_annotations/" + setup->scene.name).c_str(),
      [setup, simulator](benchmark::State& state) {
        size_t k = 0;
        RenderedFrame frame;
        for (auto _ : state) {
          simulator->RenderInto(setup->poses[k++ % setup->poses.size()], setup->camera, frame);
          benchmark::DoNotOptimize(frame.panorama.rgb.data.data());
        }
        state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                            benchmark::Counter::kIsRate);
      })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->ComputeStatistics("min", Min);

  // An empty scene: clears, the same glReadPixels of the same atlas, and the resampling; its
  // read_back_ms counter is the read-back alone.
  auto empty = std::make_shared<Setup>(*setup);
  empty->scene = scenes::SceneDescription{};
  empty->scene.name = "empty";
  empty->scene.robot.camera_height_m = setup->scene.robot.camera_height_m;
  Register(empty, RendererOptions{}, "");
  return setup;
}

}  // namespace
}  // namespace semloc::sim

int main(int argc, char** argv) {
  std::filesystem::path scene_path = "scenes/station.yaml";
  int rounds = 40;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--scene=", 0) == 0) {
      scene_path = arg.substr(8);
    } else if (arg.rfind("--summary_rounds=", 0) == 0) {
      rounds = std::max(1, std::stoi(arg.substr(17)));
    } else {
      rest.push_back(argv[i]);
    }
  }
  int rest_count = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_count, rest.data());
  const auto setup = semloc::sim::RegisterAll(scene_path);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  semloc::sim::PrintSummary(*setup, rounds);
  return 0;
}
