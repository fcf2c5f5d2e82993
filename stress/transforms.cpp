#include "stress/transforms.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <random>

#include "core/angles.h"
#include "core/error.h"
#include "core/validation.h"
#include "harness/floor_plan_builder.h"

namespace semloc::stress {
namespace {

namespace fs = std::filesystem;

void RenumberObjects(scenes::SceneDescription& scene) {
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    scene.objects[i].instance_id = static_cast<int>(i) + 1;
  }
}

// The landmarks a mismatch transform touches: the first `count` of a seeded permutation.
std::vector<int> Chosen(const scenes::SceneDescription& scene, int count, int per_count,
                        std::mt19937_64& rng, const std::string& what) {
  const int n = static_cast<int>(scene.objects.size());
  if (count < 0 || count * per_count > n) {
    throw InputError(Problem{.key = what + ".count",
                             .value = std::to_string(count),
                             .expected = "expected a count in [0, " +
                                         std::to_string(n / per_count) + "]: the scene has " +
                                         std::to_string(n) + " landmarks"});
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  // Hand-rolled Fisher-Yates: std::shuffle's draws are implementation-defined, and the same
  // seed must pick the same landmarks on every standard library.
  for (int i = n - 1; i > 0; --i) {
    std::swap(order[i], order[static_cast<int>(rng() % static_cast<std::uint64_t>(i + 1))]);
  }
  return order;
}

double Uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

// A free floor point within near_path_m of one of the trajectory's frames and at least
// kClearance_m off the whole driven path (its waypoint polyline): the robot's radius and the
// object's half width with room to spare, so the robot never drives into it.
class NearPathSampler {
 public:
  static constexpr double kClearance_m = 1.5;

  NearPathSampler(const scenes::SceneDescription& scene, double near_path_m,
                  const std::string& what)
      : path_(scene.TrajectoryFramePoses()),
        waypoints_(scene.trajectory ? scene.trajectory->waypoints : std::vector<Eigen::Vector2d>{}),
        plan_(harness::BuildFloorPlan(scene, harness::FloorPlanBuildOptions{})),
        near_m_(near_path_m),
        what_(what) {
    if (path_.empty() || !(near_path_m > kClearance_m) || !std::isfinite(near_path_m)) {
      throw InputError(Problem{.key = what + ".near_path_m",
                               .value = std::to_string(near_path_m),
                               .expected = path_.empty()
                                               ? "a scene with a trajectory"
                                               : "a distance > 1.5 (metres) from the path"});
    }
  }

  Eigen::Vector2d Next(std::mt19937_64& rng) const {
    for (int attempt = 0; attempt < 2000; ++attempt) {
      const Pose2& at = path_[rng() % path_.size()];
      const double r = kClearance_m + (near_m_ - kClearance_m) * Uniform(rng);
      const double a = 2.0 * kPi * Uniform(rng);
      const Eigen::Vector2d p(at.x + r * std::cos(a), at.y + r * std::sin(a));
      if (!plan_.IsFree(p)) continue;
      bool clear = true;
      for (size_t k = 1; k < waypoints_.size() && clear; ++k) {
        clear = SegmentDistance(p, waypoints_[k - 1], waypoints_[k]) >= kClearance_m;
      }
      if (clear) return p;
    }
    throw InputError(Problem{.key = what_ + ".near_path_m",
                             .value = std::to_string(near_m_),
                             .expected =
                                 "expected room for more objects: no free floor within that of "
                                 "the path and 1 m off it was found in 2000 tries"});
  }

 private:
  static double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double t =
        ab.squaredNorm() > 0.0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
  }

  std::vector<Pose2> path_;
  std::vector<Eigen::Vector2d> waypoints_;
  localization::FloorPlan plan_;
  double near_m_;
  std::string what_;
};

// A distractor of `mesh` at a point of `sampler`, `z_m` up, turned at random (position drawn
// first, then the yaw).
scenes::Distractor PlacedNearPath(const scenes::MeshRef& mesh, const NearPathSampler& sampler,
                                  double z_m, std::mt19937_64& rng) {
  scenes::Distractor d;
  d.mesh = mesh;
  const Eigen::Vector2d p = sampler.Next(rng);
  d.placement.xyz = Eigen::Vector3d(p.x(), p.y(), z_m);
  d.placement.yaw = WrapAngle(2.0 * kPi * Uniform(rng));
  return d;
}

void RequireCount(int count, const std::string& key) {
  if (count < 0) {
    throw InputError(
        Problem{.key = key, .value = std::to_string(count), .expected = "expected a count >= 0"});
  }
}

}  // namespace

namespace {

// West of the centre (x < centre.x, or on its meridian and south of it): the half Symmetrize
// keeps.
bool Kept(const Eigen::Vector3d& xyz, const Eigen::Vector2d& centre) {
  const Eigen::Vector2d d = xyz.head<2>() - centre;
  return d.x() < 0.0 || (d.x() == 0.0 && d.y() < 0.0);
}

// The kept half of `items`, then each of them turned half round about `centre`.
template <typename T>
std::vector<T> HalfTurned(const std::vector<T>& items, const Eigen::Vector2d& centre) {
  std::vector<T> out;
  for (const T& item : items) {
    if (Kept(item.placement.xyz, centre)) out.push_back(item);
  }
  const size_t kept = out.size();
  for (size_t i = 0; i < kept; ++i) {
    T turned = out[i];
    turned.placement.xyz.x() = 2.0 * centre.x() - out[i].placement.xyz.x();
    turned.placement.xyz.y() = 2.0 * centre.y() - out[i].placement.xyz.y();
    turned.placement.yaw = WrapAngle(out[i].placement.yaw + kPi);
    out.push_back(turned);
  }
  return out;
}

}  // namespace

scenes::SceneDescription Symmetrize(const scenes::SceneDescription& scene,
                                    const Eigen::Vector2d& centre, SymmetrizeWhat what) {
  if (!centre.allFinite()) {
    throw InputError("Symmetrize: centre (" + std::to_string(centre.x()) + ", " +
                     std::to_string(centre.y()) + "): expected finite metres");
  }
  scenes::SceneDescription out = scene;
  out.objects = HalfTurned(scene.objects, centre);
  RenumberObjects(out);
  if (what == SymmetrizeWhat::kLandmarksAndDistractors) {
    out.distractors = HalfTurned(scene.distractors, centre);
  }
  return out;
}

scenes::SceneDescription Lattice(const scenes::SceneDescription& scene, const LatticeSpec& spec) {
  std::string problems;
  int class_id = 0;
  for (size_t c = 0; c < scene.classes.size(); ++c) {
    if (scene.classes[c].name == spec.class_name) class_id = static_cast<int>(c) + 1;
  }
  if (class_id == 0) {
    problems += "LatticeSpec.class_name = " + spec.class_name + ": expected a class of the scene\n";
  }
  RequireFinite(problems, spec.rows >= 1, "LatticeSpec", "rows", spec.rows, ">= 1");
  RequireFinite(problems, spec.cols >= 1, "LatticeSpec", "cols", spec.cols, ">= 1");
  RequireFinite(problems, spec.spacing_m.minCoeff() > 0.0 && spec.spacing_m.allFinite(),
                "LatticeSpec", "spacing_m", spec.spacing_m.minCoeff(), "> 0 (metres)");
  RequireFinite(problems, spec.centre.allFinite() && std::isfinite(spec.z_m), "LatticeSpec",
                "centre", spec.centre.x() + spec.centre.y() + spec.z_m, "finite (metres)");
  ThrowIfInvalid(problems);
  scenes::SceneDescription out = scene;
  out.objects.clear();
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      scenes::ObjectInstance o;
      o.class_name = spec.class_name;
      o.class_id = class_id;
      o.instance_id = static_cast<int>(out.objects.size()) + 1;
      o.placement.xyz = Eigen::Vector3d(
          spec.centre.x() + spec.spacing_m.x() * (c - (spec.cols - 1) / 2.0),
          spec.centre.y() + spec.spacing_m.y() * (r - (spec.rows - 1) / 2.0), spec.z_m);
      out.objects.push_back(o);
    }
  }
  return out;
}

scenes::SceneDescription MoveLandmarks(const scenes::SceneDescription& scene, int count,
                                       double distance_m, std::uint64_t seed) {
  if (!std::isfinite(distance_m) || distance_m < 0.0) {
    throw InputError(Problem{.key = "move_landmarks.distance_m",
                             .value = std::to_string(distance_m),
                             .expected = "expected a distance >= 0 (metres)"});
  }
  std::mt19937_64 rng(seed);
  const std::vector<int> order = Chosen(scene, count, 1, rng, "move_landmarks");
  scenes::SceneDescription out = scene;
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * kPi * Uniform(rng);
    out.objects[order[i]].placement.xyz.x() += distance_m * std::cos(a);
    out.objects[order[i]].placement.xyz.y() += distance_m * std::sin(a);
  }
  return out;
}

scenes::SceneDescription RemoveLandmarks(const scenes::SceneDescription& scene, int count,
                                         std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<int> order = Chosen(scene, count, 1, rng, "remove_landmarks");
  order.resize(count);
  std::sort(order.begin(), order.end());
  scenes::SceneDescription out = scene;
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    out.objects.erase(out.objects.begin() + *it);
  }
  RenumberObjects(out);
  return out;
}

scenes::SceneDescription SwapLandmarks(const scenes::SceneDescription& scene, int count,
                                       std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::vector<int> order = Chosen(scene, count, 2, rng, "swap_landmarks");
  scenes::SceneDescription out = scene;
  std::vector<bool> used(order.size(), false);
  int swapped = 0;
  for (size_t i = 0; i < order.size() && swapped < count; ++i) {
    if (used[i]) continue;
    for (size_t j = i + 1; j < order.size(); ++j) {
      if (used[j] || scene.objects[order[i]].class_id == scene.objects[order[j]].class_id) continue;
      std::swap(out.objects[order[i]].placement.xyz, out.objects[order[j]].placement.xyz);
      std::swap(out.objects[order[i]].placement.yaw, out.objects[order[j]].placement.yaw);
      used[i] = used[j] = true;
      ++swapped;
      break;
    }
  }
  if (swapped < count) {
    throw InputError(Problem{.key = "swap_landmarks.count",
                             .value = std::to_string(count),
                             .expected = "expected at most " + std::to_string(swapped) +
                                         " pairs: too few landmarks of different classes"});
  }
  return out;
}

scenes::SceneDescription AddObjects(const scenes::SceneDescription& scene, int count,
                                    double near_path_m, std::uint64_t seed) {
  RequireCount(count, "add_objects.count");
  if (count > 0 && scene.objects.empty()) {
    throw InputError(Problem{.key = "add_objects.count",
                             .value = std::to_string(count),
                             .expected = "expected a scene with landmarks to copy"});
  }
  std::mt19937_64 rng(seed);
  scenes::SceneDescription out = scene;
  if (count == 0) return out;
  const NearPathSampler sampler(scene, near_path_m, "add_objects");
  for (int i = 0; i < count; ++i) {
    scenes::ObjectInstance copy = scene.objects[rng() % scene.objects.size()];
    const Eigen::Vector2d p = sampler.Next(rng);
    copy.placement.xyz.head<2>() = p;
    copy.placement.yaw = WrapAngle(2.0 * kPi * Uniform(rng));
    out.objects.push_back(copy);
  }
  RenumberObjects(out);
  return out;
}

scenes::SceneDescription LookAlikes(const scenes::SceneDescription& scene,
                                    const std::string& class_name, int count, double near_path_m,
                                    double color_jitter, std::uint64_t seed) {
  RequireCount(count, "look_alikes.count");
  const auto found = std::find_if(scene.classes.begin(), scene.classes.end(),
                                  [&](const auto& c) { return c.name == class_name; });
  if (found == scene.classes.end()) {
    throw InputError(Problem{.key = "look_alikes.class",
                             .value = class_name,
                             .expected = "expected a class of the scene"});
  }
  if (!(color_jitter >= 0.0 && color_jitter <= 1.0)) {
    throw InputError(Problem{.key = "look_alikes.color_jitter",
                             .value = std::to_string(color_jitter),
                             .expected = "expected a number in [0, 1]"});
  }
  double z = 0.0;
  for (const scenes::ObjectInstance& o : scene.objects) {
    if (o.class_name == class_name) {
      z = o.placement.xyz.z();
      break;
    }
  }
  std::mt19937_64 rng(seed);
  scenes::SceneDescription out = scene;
  if (count == 0) return out;
  const NearPathSampler sampler(scene, near_path_m, "look_alikes");
  for (int i = 0; i < count; ++i) {
    scenes::Distractor d = PlacedNearPath(found->mesh, sampler, z, rng);
    d.variation.color_jitter = color_jitter;
    d.variation.seed = rng();
    out.distractors.push_back(d);
  }
  return out;
}

scenes::SceneDescription Crowd(const scenes::SceneDescription& scene, int count, double near_path_m,
                               std::uint64_t seed) {
  RequireCount(count, "crowd.count");
  std::optional<scenes::MeshRef> person;
  for (const scenes::Distractor& d : scene.distractors) {
    if (d.mesh.path.filename() == "person.obj") person = d.mesh;
  }
  if (!person) {
    const fs::path path = scene.source_file.parent_path() / "assets" / "person.obj";
    std::error_code error;
    if (!fs::exists(path, error)) {
      throw InputError(Problem{.key = "crowd",
                               .value = path.string(),
                               .expected =
                                   "expected a person mesh: the scene has no person distractor "
                                   "and its folder no assets/person.obj"});
    }
    person = scenes::MeshRef{.path = path};
  }
  std::mt19937_64 rng(seed);
  scenes::SceneDescription out = scene;
  if (count == 0) return out;
  const NearPathSampler sampler(scene, near_path_m, "crowd");
  for (int i = 0; i < count; ++i) {
    scenes::Distractor d = PlacedNearPath(*person, sampler, 0.0, rng);
    d.variation.texture_variant = static_cast<int>(rng() % 6);
    out.distractors.push_back(d);
  }
  return out;
}

}  // namespace semloc::stress
