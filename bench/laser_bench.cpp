// Laser ray-casting throughput (not run in CI).
//
// Casts a 1080-beam planar scan (360 deg at 1/3 deg, 30 m) and a 64 x 1024 spinning scan
// (HDL-64E elevations, 100 m) of the shipped station from poses along its trajectory, on one
// thread and on two, with Embree (sim::RayCaster, what the laser uses) and with Bullet
// (sim::CollisionWorld::Cast, one world per thread), and reports rays/s as items_per_second.
// "scanner" rows are the complete sim::LaserScanner::Scan (ray set-up, noise, points);
// "embree"/"bullet" rows cast the same precomputed world rays alone.
//
//   build/bench/laser_bench [--scene=scenes/station.yaml] [google-benchmark flags]
//
// Run it from the repository root (the default scene path is relative to it).

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/angles.h"
#include "core/laser_model.h"
#include "scenes/scene.h"
#include "sim/collision_world.h"
#include "sim/laser.h"
#include "sim/ray_caster.h"
#include "sim/world.h"

namespace semloc::sim {
namespace {

PlanarLaserModel Planar1080() {
  PlanarLaserModel model;
  model.fov = kTwoPi;
  model.angular_resolution = kTwoPi / 1080;
  return model;
}

SpinningLaserModel Spinning64x1024() { return SpinningLaserModel{}; }

// World rays of every beam of `model` at `pose` (robot still): the same rays the scanner casts.
template <typename Model>
std::vector<Ray> WorldRays(const LaserScanner& scanner, const Model& model, const Pose2& pose) {
  std::mt19937_64 rng(1);
  const LaserScan scan = scanner.Scan(model, pose, rng);
  std::vector<Ray> rays(scan.points.size());
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const LaserPoint& p = scan.points[i];
    rays[i].origin =
        Eigen::Vector3f(static_cast<float>(pose.x), static_cast<float>(pose.y), p.origin.z());
    const Eigen::Vector3d d = p.direction.cast<double>();
    rays[i].direction =
        Eigen::Vector3d(c * d.x() - s * d.y(), s * d.x() + c * d.y(), d.z()).cast<float>();
    rays[i].max_distance = static_cast<float>(model.range.max_range_m);
  }
  return rays;
}

struct Context {
  std::unique_ptr<World> world;
  std::shared_ptr<const RayCaster> caster;
  std::vector<CollisionWorld> bullet;  // one per thread.
  std::vector<Pose2> poses;
};

// Splits [0, n) over `threads` threads, the caller being one of them.
template <typename F>
void Parallel(int threads, std::size_t n, const F& work) {
  std::vector<std::jthread> others;
  const std::size_t chunk = (n + threads - 1) / threads;
  for (int t = 1; t < threads; ++t) {
    const std::size_t begin = std::min(n, t * chunk);
    others.emplace_back([&, t, begin] { work(t, begin, std::min(n, begin + chunk)); });
  }
  work(0, 0, std::min(n, chunk));
}

template <typename Model>
void RegisterModel(Context& context, const std::string& name, const Model& model) {
  for (int threads : {1, 2}) {
    const std::string suffix = "/threads:" + std::to_string(threads);
    auto scanner = std::make_shared<LaserScanner>(context.caster, *context.world,
                                                  LaserScannerOptions{.num_threads = threads});
    auto ray_sets = std::make_shared<std::vector<std::vector<Ray>>>();
    for (const Pose2& pose : context.poses) ray_sets->push_back(WorldRays(*scanner, model, pose));

    benchmark::RegisterBenchmark((name + "/scanner" + suffix).c_str(),
                                 [&context, scanner, model](benchmark::State& state) {
                                   std::mt19937_64 rng(1);
                                   std::size_t k = 0;
                                   long rays = 0;
                                   for (auto _ : state) {
                                     const LaserScan scan = scanner->Scan(
                                         model, context.poses[k++ % context.poses.size()], rng);
                                     benchmark::DoNotOptimize(scan.points.data());
                                     rays += static_cast<long>(scan.points.size());
                                   }
                                   state.SetItemsProcessed(rays);
                                 })
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);

    benchmark::RegisterBenchmark(
        (name + "/embree" + suffix).c_str(),
        [&context, ray_sets, threads](benchmark::State& state) {
          std::vector<RayHit> hits;
          std::size_t k = 0;
          long rays = 0;
          for (auto _ : state) {
            const std::vector<Ray>& set = (*ray_sets)[k++ % ray_sets->size()];
            hits.resize(set.size());
            Parallel(threads, set.size(), [&](int, std::size_t begin, std::size_t end) {
              context.caster->Cast(std::span(set).subspan(begin, end - begin),
                                   std::span(hits).subspan(begin, end - begin));
            });
            benchmark::DoNotOptimize(hits.data());
            rays += static_cast<long>(set.size());
          }
          state.SetItemsProcessed(rays);
        })
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);

    benchmark::RegisterBenchmark(
        (name + "/bullet" + suffix).c_str(),
        [&context, ray_sets, threads](benchmark::State& state) {
          std::vector<RayHit> hits;
          std::size_t k = 0;
          long rays = 0;
          for (auto _ : state) {
            const std::vector<Ray>& set = (*ray_sets)[k++ % ray_sets->size()];
            hits.resize(set.size());
            Parallel(threads, set.size(), [&](int t, std::size_t begin, std::size_t end) {
              context.bullet[t].Cast(std::span(set).subspan(begin, end - begin),
                                     std::span(hits).subspan(begin, end - begin));
            });
            benchmark::DoNotOptimize(hits.data());
            rays += static_cast<long>(set.size());
          }
          state.SetItemsProcessed(rays);
        })
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace
}  // namespace semloc::sim

int main(int argc, char** argv) {
  using namespace semloc;
  std::string scene_path = "scenes/station.yaml";
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--scene=", 8) == 0) {
      scene_path = argv[i] + 8;
    } else {
      rest.push_back(argv[i]);
    }
  }
  int rest_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());

  const scenes::SceneDescription scene = scenes::LoadScene(scene_path);
  sim::Context context;
  context.world = std::make_unique<sim::World>(scene);
  context.caster = std::make_shared<sim::RayCaster>(*context.world);
  context.bullet.reserve(2);
  context.bullet.emplace_back(*context.world);
  context.bullet.emplace_back(context.bullet.front());
  context.poses = scene.TrajectoryFramePoses();
  if (context.poses.empty()) context.poses.push_back(scene.StartPose());
  std::printf("%s: %zu instances, %zu triangles, %zu poses\n", scene.name.c_str(),
              context.world->instances().size(), context.caster->num_triangles(),
              context.poses.size());

  sim::RegisterModel(context, "planar_1080", sim::Planar1080());
  sim::RegisterModel(context, "spinning_64x1024", sim::Spinning64x1024());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
