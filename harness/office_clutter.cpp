#include "harness/office_clutter.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/angles.h"
#include "core/error.h"
#include "core/random.h"
#include "core/validation.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;

// Random draws of one scene: its own stream, so scene k does not depend on the others.
constexpr std::uint64_t kOfficeClutterStream = 0x0ff1ce5ce0e00000ull;

// Desk tops: the office's desk.obj distractors (0.7 x 1.4 m, top at 0.74 m, yaw 0 or 180).
struct Desk {
  Eigen::Vector2d centre;
  double yaw = 0.0;
};

int ClassId(const scenes::SceneDescription& scene, const std::string& name) {
  for (size_t c = 0; c < scene.classes.size(); ++c) {
    if (scene.classes[c].name == name) return static_cast<int>(c) + 1;
  }
  throw InputError(Problem{.file = scene.source_file.string(),
                           .key = "classes",
                           .value = name,
                           .expected = "expected the office's class '" + name + "'"});
}

const scenes::MeshRef& ClassMesh(const scenes::SceneDescription& scene, const std::string& name) {
  return scene.classes[ClassId(scene, name) - 1].mesh;
}

scenes::ObjectInstance Object(const scenes::SceneDescription& scene, const std::string& name,
                              const Eigen::Vector3d& xyz, double yaw, double scale) {
  scenes::ObjectInstance o;
  o.class_name = name;
  o.class_id = ClassId(scene, name);
  o.placement.xyz = xyz;
  o.placement.yaw = WrapAngle(yaw);
  o.placement.scale = scale;
  return o;
}

scenes::ClutterItem Drop(const scenes::SceneDescription& scene, const std::string& name,
                         const Eigen::Vector2d& min, const Eigen::Vector2d& max, double drop_z,
                         double scale, int texture_variant) {
  scenes::ClutterItem item;
  item.class_name = name;
  item.class_id = ClassId(scene, name);
  item.scale = scale;
  item.count = 1;
  item.region_min = min;
  item.region_max = max;
  item.drop_z_m = drop_z;
  item.upright = true;
  item.variation.texture_variant = texture_variant;
  return item;
}

}  // namespace

std::string OfficeClutterOptions::Validate() const {
  std::string v;
  const std::string p = "OfficeClutterOptions";
  RequireFinite(v, max_mugs_per_desk >= 0, p, "max_mugs_per_desk", max_mugs_per_desk, ">= 0");
  RequireFinite(v, max_cups_per_desk >= 0, p, "max_cups_per_desk", max_cups_per_desk, ">= 0");
  RequireFinite(v, monitor_probability >= 0.0 && monitor_probability <= 1.0, p,
                "monitor_probability", monitor_probability, "in [0, 1]");
  RequireFinite(v, max_clocks >= 1, p, "max_clocks", max_clocks, ">= 1");
  RequireFinite(v, max_ski_boots >= 0, p, "max_ski_boots", max_ski_boots, ">= 0");
  RequireFinite(v, max_look_alikes >= 0, p, "max_look_alikes", max_look_alikes, ">= 0");
  RequireFinite(v, max_desk_distractors >= 0, p, "max_desk_distractors", max_desk_distractors,
                ">= 0");
  RequireFinite(v, max_floor_distractors >= 0, p, "max_floor_distractors", max_floor_distractors,
                ">= 0");
  RequireFinite(v, scale_jitter >= 0.0 && scale_jitter < 0.5, p, "scale_jitter", scale_jitter,
                "in [0, 0.5)");
  return v;
}

scenes::SceneDescription MakeOfficeClutterScene(const scenes::SceneDescription& office, int index,
                                                const OfficeClutterOptions& options) {
  ThrowIfInvalid(options.Validate());
  if (index < 0) throw InputError("MakeOfficeClutterScene: index " + std::to_string(index));
  scenes::SceneDescription scene = office;
  scene.name = office.name + "-clutter-" + std::to_string(index);
  // Everything but the six classes keeps its place; instance ids are renumbered.
  scene.objects.clear();
  for (const scenes::ObjectInstance& o : office.objects) {
    if (!IsSeed002Class(o.class_name)) scene.objects.push_back(o);
  }
  std::vector<Desk> desks;
  for (const scenes::Distractor& d : office.distractors) {
    if (d.mesh.path.filename() == "desk.obj") {
      desks.push_back({d.placement.xyz.head<2>(), d.placement.yaw});
    }
  }
  if (desks.empty()) {
    throw InputError(Problem{.file = office.source_file.string(),
                             .key = "distractors",
                             .expected = "expected desk.obj desks to put mugs, cups and "
                                         "monitors on"});
  }
  std::mt19937_64 rng(
      DeriveSeed(options.seed, kOfficeClutterStream, static_cast<std::uint64_t>(index)));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double a, double b) { return a + (b - a) * unit(rng); };
  const auto count = [&](int max) { return std::uniform_int_distribution<int>(0, max)(rng); };
  const auto scale = [&] { return 1.0 + uniform(-options.scale_jitter, options.scale_jitter); };

  for (const Desk& desk : desks) {
    // The desk top (0.7 m across, 1.4 m long, axis-aligned at yaw 0 or 180) less a margin.
    const Eigen::Vector2d half(0.27, 0.62);
    if (unit(rng) < options.monitor_probability) {
      // Near the far edge (away from the chair side), facing the chair.
      const double side = std::cos(desk.yaw) >= 0 ? 1.0 : -1.0;
      const Eigen::Vector2d at = desk.centre + Eigen::Vector2d(side * 0.2, uniform(-0.35, 0.35));
      scene.objects.push_back(Object(scene, "monitor", Eigen::Vector3d(at.x(), at.y(), 0.74),
                                     desk.yaw + kPi + DegToRad(uniform(-25.0, 25.0)), scale()));
    }
    for (const char* name : {"mug", "cup"}) {
      const int n =
          count(std::string(name) == "mug" ? options.max_mugs_per_desk : options.max_cups_per_desk);
      for (int k = 0; k < n; ++k) {
        scene.clutter.push_back(Drop(scene, name, desk.centre - half, desk.centre + half, 0.9,
                                     scale(), std::string(name) == "mug" ? count(2) : 0));
      }
    }
  }
  // Walls: (start, end) of each wall's free stretch, its inward yaw.
  struct WallStretch {
    Eigen::Vector2d a, b;
    double yaw;
  };
  const std::vector<WallStretch> walls = {
      {{1.0, 0.0}, {5.5, 0.0}, kPi / 2},     // south, west of the bookshelf.
      {{1.0, 10.0}, {7.0, 10.0}, -kPi / 2},  // north, west of the PC table.
      {{0.0, 2.6}, {0.0, 3.8}, 0.0},         // west, between door and shelves.
      {{0.0, 6.5}, {0.0, 8.5}, 0.0},         // west, north of the shelves.
      {{10.0, 1.5}, {10.0, 4.3}, kPi},       // east, between air cleaner and wash stand.
  };
  const int clocks = 1 + count(options.max_clocks - 1);
  for (int k = 0; k < clocks; ++k) {
    const WallStretch& w = walls[std::uniform_int_distribution<size_t>(0, walls.size() - 1)(rng)];
    const Eigen::Vector2d at = w.a + unit(rng) * (w.b - w.a);
    scene.objects.push_back(Object(
        scene, "clock", Eigen::Vector3d(at.x(), at.y(), uniform(1.55, 1.95)), w.yaw, scale()));
  }
  // The door leaf in the west wall (y 1.05..1.95): the handle on its latch side.
  scene.objects.push_back(
      Object(scene, "door_handle", Eigen::Vector3d(0.04, 1.85, uniform(0.95, 1.10)), 0.0, 1.0));
  // Boots by the walls, on floor the office leaves free.
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> floor = {{{4.6, 0.3}, {5.6, 0.8}},
                                                                          {{7.1, 0.3}, {7.9, 0.8}},
                                                                          {{0.3, 2.2}, {0.8, 3.6}},
                                                                          {{2.8, 9.2}, {6.5, 9.7}},
                                                                          {{9.2, 2.0}, {9.7, 4.0}}};
  const int boots = count(options.max_ski_boots);
  for (int k = 0; k < boots; ++k) {
    const auto& region = floor[std::uniform_int_distribution<size_t>(0, floor.size() - 1)(rng)];
    scene.clutter.push_back(Drop(scene, "ski_boot", region.first, region.second, 0.4, scale(), 0));
  }
  // Look-alikes on the desks: mugs and cups in other colours, not landmarks.
  const int look_alikes = count(options.max_look_alikes);
  for (int k = 0; k < look_alikes; ++k) {
    const Desk& desk = desks[std::uniform_int_distribution<size_t>(0, desks.size() - 1)(rng)];
    scenes::ClutterItem item;
    item.mesh = ClassMesh(scene, k % 2 == 0 ? "mug" : "cup");
    item.scale = scale();
    item.region_min = desk.centre - Eigen::Vector2d(0.27, 0.62);
    item.region_max = desk.centre + Eigen::Vector2d(0.27, 0.62);
    item.drop_z_m = 0.9;
    item.upright = true;
    item.variation.color_jitter = 0.6;
    item.variation.seed = rng();
    scene.clutter.push_back(item);
  }
  // Distractors of similar size and shape, not landmarks: bowls, bottles and small boxes on the
  // desks, boxes on the floor by the boots.
  const std::filesystem::path assets = ClassMesh(scene, "mug").path.parent_path();
  const auto distractor = [&](const char* mesh, const Eigen::Vector2d& min,
                              const Eigen::Vector2d& max, double drop_z) {
    scenes::ClutterItem item;
    item.mesh = scenes::MeshRef{.path = assets / mesh};
    item.scale = scale();
    item.region_min = min;
    item.region_max = max;
    item.drop_z_m = drop_z;
    item.upright = true;
    item.variation.color_jitter = 0.5;
    item.variation.seed = rng();
    scene.clutter.push_back(item);
  };
  const char* desk_distractors[] = {"bowl.obj", "bottle.obj", "small_box.obj"};
  const int on_desks = count(options.max_desk_distractors);
  for (int k = 0; k < on_desks; ++k) {
    const Desk& desk = desks[std::uniform_int_distribution<size_t>(0, desks.size() - 1)(rng)];
    const Eigen::Vector2d half(0.27, 0.62);
    distractor(desk_distractors[k % 3], desk.centre - half, desk.centre + half, 0.9);
  }
  const int on_floor = count(options.max_floor_distractors);
  for (int k = 0; k < on_floor; ++k) {
    const auto& region = floor[std::uniform_int_distribution<size_t>(0, floor.size() - 1)(rng)];
    distractor("small_box.obj", region.first, region.second, 0.3);
  }
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    scene.objects[i].instance_id = static_cast<int>(i) + 1;
  }
  return scene;
}

bool IsSeed002Class(const std::string& class_name) {
  return std::any_of(std::begin(kSeed002Classes), std::end(kSeed002Classes),
                     [&](const char* c) { return class_name == c; });
}

}  // namespace semloc::harness
