#include "sim/simulator.h"

#include <optional>
#include <string>

#include "core/error.h"
#include "sim/ground_truth.h"

namespace semloc::sim {

std::string SimulatorOptions::Validate() const { return renderer.Validate(); }

struct Simulator::Impl {
  double camera_height;
  std::optional<CameraSensor> camera;
  std::string scene_file;
  World world;
  PanoramaRenderer renderer;
  bool compute_visible_fraction;

  Impl(const scenes::SceneDescription& scene, const SimulatorOptions& options)
      : camera_height(scene.robot.camera_height_m),
        camera(scene.sensors.camera),
        scene_file(scene.source_file.string()),
        world(scene),
        renderer(world, options.renderer),
        compute_visible_fraction(options.compute_visible_fraction) {}
};

Simulator::Simulator(const scenes::SceneDescription& scene, const SimulatorOptions& options) {
  ThrowIfInvalid(options.Validate());
  impl_ = std::make_unique<Impl>(scene, options);
}

Simulator::~Simulator() = default;

RenderedFrame Simulator::Render(const Pose2& T_world_robot, const PanoramaCamera& camera) {
  RenderedFrame frame;
  RenderInto(T_world_robot, camera, frame);
  return frame;
}

void Simulator::RenderInto(const Pose2& T_world_robot, const PanoramaCamera& camera,
                           RenderedFrame& frame) {
  impl_->renderer.RenderInto(T_world_robot, impl_->camera_height, camera, frame.panorama);
  std::map<int, long> unoccluded;
  if (impl_->compute_visible_fraction) {
    unoccluded = impl_->renderer.UnoccludedPixels(T_world_robot, impl_->camera_height, camera);
  } else {
    // Without the landmark-alone pass every visible landmark counts as wholly visible.
    for (const Landmark& landmark : impl_->world.object_map().landmarks) {
      unoccluded[landmark.instance_id] = 0;
    }
    for (int id : frame.panorama.instance_id.data) {
      if (id != 0) ++unoccluded[id];
    }
  }
  frame.annotations = ComputeAnnotations(impl_->world.object_map(), frame.panorama, T_world_robot,
                                         impl_->camera_height, unoccluded);
}

RenderedCameraFrame Simulator::RenderCamera(const Pose2& T_world_robot) {
  if (!impl_->camera) {
    throw InputError(Problem{.file = impl_->scene_file,
                             .key = "sensors.camera",
                             .value = "missing",
                             .expected = "expected a perspective camera to render"});
  }
  const CameraSensor& sensor = *impl_->camera;
  RenderedCameraFrame frame;
  frame.image = impl_->renderer.RenderCamera(T_world_robot, sensor);
  std::map<int, long> unoccluded;
  if (impl_->compute_visible_fraction) {
    unoccluded = impl_->renderer.UnoccludedCameraPixels(T_world_robot, sensor);
  } else {
    for (int id : frame.image.instance_id.data) {
      if (id != 0) ++unoccluded[id];
    }
  }
  frame.annotations = ComputeCameraAnnotations(impl_->world.object_map(), frame.image,
                                               T_world_robot, sensor, unoccluded);
  return frame;
}

bool Simulator::has_camera() const { return impl_->camera.has_value(); }

const ObjectMap& Simulator::object_map() const { return impl_->world.object_map(); }
const RenderStats& Simulator::last_render_stats() const { return impl_->renderer.last_stats(); }
const World& Simulator::world() const { return impl_->world; }
double Simulator::camera_height() const { return impl_->camera_height; }

}  // namespace semloc::sim
