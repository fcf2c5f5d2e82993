#include "harness/feature_training.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/angles.h"
#include "core/error.h"
#include "core/validation.h"
#include "harness/internal/timing.h"
#include "sim/simulator.h"

namespace semloc::harness {
namespace {

using internal::Clock;
using internal::MsSince;

struct Viewpoint {
  int object = 0;  // index into scene.objects.
  int ring_index = 0;
  Pose2 pose;
};

// The object's crop, mask and centre from a panorama rendered looking at it; false if it covers
// too few pixels or touches the panorama's top or bottom (cut off).
bool CutView(const sim::RenderedFrame& frame, int instance_id, const PanoramaCamera& camera,
             int min_pixels, recognition::TrainingView& view) {
  const auto it =
      std::find_if(frame.annotations.landmarks.begin(), frame.annotations.landmarks.end(),
                   [&](const LandmarkAnnotation& l) { return l.instance_id == instance_id; });
  if (it == frame.annotations.landmarks.end() || it->visible_pixels < min_pixels) return false;
  const auto& [u0, v0, u1, v1] = it->box;
  if (u1 < u0 || v0 <= 0 || v1 >= camera.height - 1) return false;
  const Panorama& p = frame.panorama;
  view.rgb = ImageRgb8(u1 - u0 + 1, v1 - v0 + 1, 3);
  view.mask = Image<std::uint8_t>(u1 - u0 + 1, v1 - v0 + 1, 1, 0);
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) {
      for (int c = 0; c < 3; ++c) view.rgb.at(u - u0, v - v0, c) = p.rgb.at(u, v, c);
      if (p.instance_id.at(u, v) == instance_id) view.mask.at(u - u0, v - v0) = 255;
    }
  }
  // The centre column is the map position's bearing, which is what localization compares
  // against; the row is the crop's middle (only boxes use it).
  view.centre_x = static_cast<float>(camera.XOfBearing(it->bearing) - u0);
  view.centre_y = (v1 - v0 + 1) / 2.0f;
  view.horizon_y = static_cast<float>(camera.YOfElevation(0.0) - v0);
  view.range_m = static_cast<float>(it->range_m * std::cos(it->elevation));
  return true;
}

// Whether an object of vertical extent `extent` at `distance_m` can cover min_pixels: its
// height in rows, squared, must reach a quarter of them (objects are about as wide as tall; the
// factor keeps thin tall ones). Saves rendering views of mugs from across the room.
bool BigEnough(const std::vector<VerticalExtent>& extents, const scenes::ObjectInstance& object,
               const scenes::SceneDescription& scene, const PanoramaCamera& camera,
               double distance_m, int min_pixels) {
  if (extents.empty()) return true;
  const VerticalExtent& e = extents[object.class_id - 1];
  const double z = object.placement.xyz.z() - scene.robot.camera_height_m;
  const double rows = std::abs(camera.YOfElevation(std::atan2(z + e.top_m, distance_m)) -
                               camera.YOfElevation(std::atan2(z + e.bottom_m, distance_m)));
  return 4.0 * rows * rows >= min_pixels;
}

std::vector<Viewpoint> PlanViewpoints(const scenes::SceneDescription& scene,
                                      const PanoramaCamera& camera,
                                      const TrainingViewOptions& options,
                                      const std::vector<int>& class_ids) {
  const std::vector<VerticalExtent> extents = scene.MakeObjectMap().class_extents;
  std::vector<Viewpoint> plan;
  const int steps = static_cast<int>(std::floor(options.max_angle_deg / options.angle_step_deg));
  for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
    const scenes::ObjectInstance& object = scene.objects[o];
    if (std::find(class_ids.begin(), class_ids.end(), object.class_id) == class_ids.end()) {
      continue;
    }
    int ring_index = 0;
    for (double distance : options.distances_m) {
      if (!BigEnough(extents, object, scene, camera, distance, options.min_pixels)) {
        ring_index += 2 * steps + 1;
        continue;
      }
      for (int k = -steps; k <= steps; ++k) {
        const double direction = object.placement.yaw + DegToRad(k * options.angle_step_deg);
        const double x = object.placement.xyz.x() + distance * std::cos(direction);
        const double y = object.placement.xyz.y() + distance * std::sin(direction);
        const double m = options.floor_margin_m;
        const int index = ring_index++;
        if (x < scene.floor_min.x() + m || x > scene.floor_max.x() - m ||
            y < scene.floor_min.y() + m || y > scene.floor_max.y() - m) {
          continue;
        }
        const double heading =
            std::atan2(object.placement.xyz.y() - y, object.placement.xyz.x() - x);
        plan.push_back({o, index, Pose2{x, y, WrapAngle(heading)}});
      }
    }
  }
  return plan;
}

std::vector<int> ClassIds(const scenes::SceneDescription& scene,
                          const TrainingViewOptions& options) {
  std::vector<int> ids;
  std::vector<Problem> problems;
  for (const std::string& name : options.classes) {
    const auto it = std::find_if(scene.classes.begin(), scene.classes.end(),
                                 [&](const scenes::LandmarkClass& c) { return c.name == name; });
    if (it == scene.classes.end()) {
      problems.push_back({.key = "TrainingViewOptions.classes",
                          .value = name,
                          .expected = "a class of scene '" + scene.name + "'"});
    } else {
      ids.push_back(it->class_id);
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  if (options.classes.empty()) {
    for (const scenes::LandmarkClass& c : scene.classes) ids.push_back(c.class_id);
  }
  return ids;
}

}  // namespace

std::string TrainingViewOptions::Validate() const {
  std::string v;
  const std::string p = "TrainingViewOptions";
  RequireFinite(v, angle_step_deg > 0.0, p, "angle_step_deg", angle_step_deg, "> 0 (degrees)");
  RequireFinite(v, max_angle_deg >= 0.0 && max_angle_deg <= 180.0, p, "max_angle_deg",
                max_angle_deg, "in [0, 180] (degrees)");
  if (distances_m.empty()) v += p + ".distances_m: empty: must list at least one distance\n";
  for (double d : distances_m) {
    RequireFinite(v, d > 0.0, p, "distances_m", d, "> 0 (metres)");
  }
  RequireFinite(v, min_pixels >= 1, p, "min_pixels", min_pixels, ">= 1");
  RequireFinite(v, floor_margin_m >= 0.0, p, "floor_margin_m", floor_margin_m, ">= 0 (metres)");
  return v;
}

TrainingSet RenderTrainingViews(const scenes::SceneDescription& scene, const PanoramaCamera& camera,
                                const TrainingViewOptions& options,
                                const std::function<void(int, int)>& progress) {
  ThrowIfInvalid(options.Validate());
  ThrowIfInvalid(camera.Validate(), "camera");
  const std::vector<int> class_ids = ClassIds(scene, options);
  const std::vector<Viewpoint> plan = PlanViewpoints(scene, camera, options, class_ids);
  sim::SimulatorOptions sim_options;
  sim_options.compute_visible_fraction = false;
  sim::Simulator simulator(scene, sim_options);
  TrainingSet set;
  std::vector<int> views_per_class(scene.classes.size() + 1, 0);
  int view_id = 0;
  for (size_t i = 0; i < plan.size(); ++i) {
    const Viewpoint& viewpoint = plan[i];
    const scenes::ObjectInstance& object = scene.objects[viewpoint.object];
    const sim::RenderedFrame frame = simulator.Render(viewpoint.pose, camera);
    recognition::TrainingView view;
    if (CutView(frame, object.instance_id, camera, options.min_pixels, view)) {
      view.class_id = object.class_id;
      view.view_id = view_id++;
      ++views_per_class[object.class_id];
      // "Every two views": alternate along each object's rings.
      if (viewpoint.ring_index % 2 == 0) {
        set.train.push_back(std::move(view));
      } else {
        const auto it = std::find_if(
            frame.annotations.landmarks.begin(), frame.annotations.landmarks.end(),
            [&](const LandmarkAnnotation& l) { return l.instance_id == object.instance_id; });
        set.held_out_bearings.push_back(it->bearing);
        set.held_out_poses.push_back(viewpoint.pose);
        set.held_out.push_back(std::move(view));
      }
    }
    if (progress) progress(static_cast<int>(i) + 1, static_cast<int>(plan.size()));
  }
  for (int id : class_ids) {
    if (views_per_class[id] == 0) set.skipped_classes.push_back(scene.classes[id - 1].name);
  }
  return set;
}

FeatureTrainingResult TrainFeatureDatabase(const scenes::SceneDescription& scene,
                                           const PanoramaCamera& camera,
                                           const FeatureTrainingOptions& options) {
  FeatureTrainingResult result;
  auto start = Clock::now();
  result.views = RenderTrainingViews(scene, camera, options.views, options.progress);
  result.render_ms = MsSince(start);
  start = Clock::now();
  const auto extractor = recognition::MakeExtractor(options.extractor);
  result.database =
      recognition::LearnObjectDatabase(result.views.train, *extractor, options.learning);
  result.learn_ms = MsSince(start);
  result.database.scene_name = scene.name;
  for (const scenes::LandmarkClass& c : scene.classes) {
    result.database.class_names.push_back(c.name);
  }
  return result;
}

}  // namespace semloc::harness
