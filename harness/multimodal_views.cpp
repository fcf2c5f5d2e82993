#include "harness/multimodal_views.h"

#include <cmath>
#include <random>
#include <vector>

#include "core/angles.h"
#include "core/error.h"
#include "core/random.h"
#include "core/validation.h"
#include "depth/registration.h"
#include "sim/laser.h"
#include "sim/ray_caster.h"
#include "sim/settling.h"
#include "sim/simulator.h"

namespace semloc::harness {
namespace {

constexpr std::uint64_t kViewStream = 0x5eed002000000000ull;

// No obstacle within `clearance` around the robot at three heights.
bool Free(const sim::RayCaster& caster, const Pose2& pose, double clearance) {
  for (double z : {0.1, 0.6, 1.2}) {
    for (int k = 0; k < 16; ++k) {
      const double a = kTwoPi * k / 16;
      sim::Ray ray;
      ray.origin = Eigen::Vector3f(pose.x, pose.y, z);
      ray.direction = Eigen::Vector3f(std::cos(a), std::sin(a), 0.0f);
      ray.max_distance = static_cast<float>(clearance);
      if (caster.Cast(ray).IsHit()) return false;
    }
  }
  return true;
}

// The first surface from the camera towards `target` is the target landmark itself.
bool InSight(const sim::RayCaster& caster, const sim::World& world, const Eigen::Vector3d& from,
             const Eigen::Vector3d& target, int instance_id) {
  sim::Ray ray;
  ray.origin = from.cast<float>();
  ray.direction = (target - from).normalized().cast<float>();
  const sim::RayHit hit = caster.Cast(ray);
  return hit.IsHit() && world.instances()[hit.instance_index].instance_id == instance_id;
}

// The centre of the landmark's placed mesh (its world box), else its placement.
Eigen::Vector3d TargetCentre(const sim::World& world, const scenes::ObjectInstance& target) {
  for (const sim::WorldInstance& instance : world.instances()) {
    if (instance.kind == sim::InstanceKind::kLandmark &&
        instance.instance_id == target.instance_id) {
      return instance.world_box.center();
    }
  }
  return target.placement.xyz;
}

// `point` (world) projects inside the camera image, 5 % of its size in from every edge.
bool InFrame(const CameraSensor& sensor, const Pose2& pose, const Eigen::Vector3d& point) {
  const Eigen::Vector3d in_camera = CameraPoseInWorld(pose, sensor).inverse() * point;
  if (in_camera.z() <= 0.0) return false;
  const Eigen::Vector2d uv = sensor.intrinsics.Project(in_camera);
  const double mu = 0.05 * sensor.intrinsics.width, mv = 0.05 * sensor.intrinsics.height;
  return uv.x() >= mu && uv.x() <= sensor.intrinsics.width - mu && uv.y() >= mv &&
         uv.y() <= sensor.intrinsics.height - mv;
}

// Draws up to max_attempts instances of `of_class` with poses at their class's distance until
// one is free and sees its object; fills the view's pose and target. False if none.
bool FindViewPose(const std::vector<const scenes::ObjectInstance*>& of_class,
                  const MultimodalViewOptions& options, const scenes::SceneDescription& scene,
                  const sim::Simulator& simulator, const sim::RayCaster& caster,
                  std::mt19937_64& rng, MultimodalView& view) {
  const CameraSensor& sensor = *scene.sensors.camera;
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    const scenes::ObjectInstance& target =
        *of_class[std::uniform_int_distribution<size_t>(0, of_class.size() - 1)(rng)];
    DistanceRange range{options.min_distance_m, options.max_distance_m};
    if (const auto it = options.class_distance_m.find(target.class_name);
        it != options.class_distance_m.end()) {
      range = it->second;
    }
    const double distance = std::uniform_real_distribution<double>(range.min_m, range.max_m)(rng);
    const double bearing = std::uniform_real_distribution<double>(-kPi, kPi)(rng);
    const Eigen::Vector3d& at = target.placement.xyz;
    Pose2 pose{at.x() - distance * std::cos(bearing), at.y() - distance * std::sin(bearing),
               bearing};
    if (pose.x < scene.floor_min.x() + 0.3 || pose.y < scene.floor_min.y() + 0.3 ||
        pose.x > scene.floor_max.x() - 0.3 || pose.y > scene.floor_max.y() - 0.3 ||
        !Free(caster, pose, options.clearance_m)) {
      continue;
    }
    const Eigen::Vector3d camera = CameraPoseInWorld(pose, sensor).translation();
    // Aim at the middle of the placed mesh: an origin is at an object's base, or at its mount
    // for a door handle or a clock.
    const Eigen::Vector3d aim = TargetCentre(simulator.world(), target);
    if (!InSight(caster, simulator.world(), camera, aim, target.instance_id) ||
        !InFrame(sensor, pose, aim)) {
      continue;
    }
    view.T_world_robot = pose;
    view.target_class = target.class_name;
    view.target_instance_id = target.instance_id;
    return true;
  }
  return false;
}

}  // namespace

std::string MultimodalViewOptions::Validate() const {
  std::string v;
  const std::string p = "MultimodalViewOptions";
  RequireFinite(v, scenes >= 1, p, "scenes", scenes, ">= 1");
  RequireFinite(v, first_scene >= 0, p, "first_scene", first_scene, ">= 0");
  RequireFinite(v, views_per_scene >= 1, p, "views_per_scene", views_per_scene, ">= 1");
  RequireFinite(v, min_distance_m > 0.0 && min_distance_m <= max_distance_m, p, "min_distance_m",
                min_distance_m, "> 0 and <= max_distance_m");
  for (const auto& [name, range] : class_distance_m) {
    if (!IsSeed002Class(name)) {
      v += p + ".class_distance_m: key '" + name +
           "': must be one of mug, cup, monitor, clock, door_handle, ski_boot\n";
    }
    RequireFinite(v, range.min_m > 0.0 && range.min_m <= range.max_m, p,
                  ("class_distance_m." + name + ".min_m").c_str(), range.min_m,
                  "> 0 and <= max_m (metres)");
  }
  RequireFinite(v, clearance_m > 0.0, p, "clearance_m", clearance_m, "> 0 (metres)");
  RequireFinite(v, max_attempts >= 1, p, "max_attempts", max_attempts, ">= 1");
  return v + clutter.Validate();
}

void CheckMultimodalOffice(const scenes::SceneDescription& office) {
  std::vector<Problem> problems;
  for (const auto& [key, present] :
       {std::pair<const char*, bool>{"sensors.camera", office.sensors.camera.has_value()},
        {"sensors.tilting_laser", office.sensors.tilting_laser.has_value()}}) {
    if (!present) {
      problems.push_back({.file = office.source_file.string(),
                          .key = key,
                          .value = "missing",
                          .expected = "expected the camera and the tilting laser of seed 002"});
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
}

void GenerateMultimodalViews(const scenes::SceneDescription& office,
                             const MultimodalViewOptions& options,
                             const std::function<void(const MultimodalView&)>& consume) {
  ThrowIfInvalid(options.Validate());
  CheckMultimodalOffice(office);
  OfficeClutterOptions clutter = options.clutter;
  clutter.seed = options.seed;
  for (int s = options.first_scene; s < options.first_scene + options.scenes; ++s) {
    std::mt19937_64 rng(DeriveSeed(options.seed, kViewStream, static_cast<std::uint64_t>(s)));
    const scenes::SceneDescription scene =
        sim::SettleClutter(MakeOfficeClutterScene(office, s, clutter), sim::SettlingOptions{}, rng)
            .scene;
    sim::SimulatorOptions sim_options;
    sim::Simulator simulator(scene, sim_options);
    const sim::RayCaster caster(simulator.world());
    const sim::LaserScanner scanner(simulator.world());
    // The scene's seed-002 objects by class, in kSeed002Classes' order.
    std::vector<std::vector<const scenes::ObjectInstance*>> targets;
    for (const char* c : kSeed002Classes) {
      std::vector<const scenes::ObjectInstance*> of_class;
      for (const scenes::ObjectInstance& o : scene.objects) {
        if (o.class_name == c) of_class.push_back(&o);
      }
      if (!of_class.empty()) targets.push_back(std::move(of_class));
    }
    for (int v = 0; v < options.views_per_scene; ++v) {
      MultimodalView view;
      view.scene = s;
      view.view = v;
      // The class is drawn once per view (re-drawing it with every pose would favour the
      // classes that are easy to see); only a class with no pose in max_attempts draws gives
      // way to the next.
      const size_t first = std::uniform_int_distribution<size_t>(0, targets.size() - 1)(rng);
      bool found = false;
      for (size_t k = 0; k < targets.size() && !found; ++k) {
        found = FindViewPose(targets[(first + k) % targets.size()], options, scene, simulator,
                             caster, rng, view);
      }
      if (!found) {
        throw InputError("GenerateMultimodalViews: scene " + std::to_string(s) + " view " +
                         std::to_string(v) + ": no free pose with a seed-002 object in sight in " +
                         std::to_string(options.max_attempts) + " draws per class");
      }
      sim::RenderedCameraFrame frame = simulator.RenderCamera(view.T_world_robot);
      view.image = std::move(frame.image);
      view.annotations = std::move(frame.annotations);
      const LaserScan scan = scanner.Scan(*scene.sensors.tilting_laser, view.T_world_robot, rng);
      view.laser =
          depth::RegisterScan(
              scan, depth::StandingGeometry(*scene.sensors.camera, view.T_world_robot,
                                            DepthFromRange(view.image.camera, view.image.range)))
              .depth;
      consume(view);
    }
  }
}

}  // namespace semloc::harness
