#include "sim/simulator.h"

#include "core/error.h"
#include "sim/ground_truth.h"

namespace semloc::sim {

std::string SimulatorOptions::Validate() const { return renderer.Validate(); }

struct Simulator::Impl {
  double camera_height;
  World world;
  PanoramaRenderer renderer;
  bool compute_visible_fraction;

  Impl(const scenes::SceneDescription& scene, const SimulatorOptions& options)
      : camera_height(scene.robot.camera_height_m),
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

const ObjectMap& Simulator::object_map() const { return impl_->world.object_map(); }
const RenderStats& Simulator::last_render_stats() const { return impl_->renderer.last_stats(); }
const World& Simulator::world() const { return impl_->world; }
double Simulator::camera_height() const { return impl_->camera_height; }

}  // namespace semloc::sim
