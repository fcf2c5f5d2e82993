#include "stress/transforms.h"

#include "core/angles.h"
#include "core/error.h"

namespace semloc::stress {

scenes::SceneDescription Symmetrize(const scenes::SceneDescription& scene,
                                    const Eigen::Vector2d& centre) {
  if (!centre.allFinite()) {
    throw InputError("Symmetrize: centre (" + std::to_string(centre.x()) + ", " +
                     std::to_string(centre.y()) + "): expected finite metres");
  }
  scenes::SceneDescription out = scene;
  out.objects.clear();
  std::vector<scenes::ObjectInstance> kept;
  for (const scenes::ObjectInstance& o : scene.objects) {
    const Eigen::Vector2d d = o.placement.xyz.head<2>() - centre;
    if (d.x() < 0.0 || (d.x() == 0.0 && d.y() < 0.0)) kept.push_back(o);
  }
  for (const scenes::ObjectInstance& o : kept) out.objects.push_back(o);
  for (const scenes::ObjectInstance& o : kept) {
    scenes::ObjectInstance turned = o;
    turned.placement.xyz.x() = 2.0 * centre.x() - o.placement.xyz.x();
    turned.placement.xyz.y() = 2.0 * centre.y() - o.placement.xyz.y();
    turned.placement.yaw = WrapAngle(o.placement.yaw + kPi);
    out.objects.push_back(turned);
  }
  for (size_t i = 0; i < out.objects.size(); ++i) {
    out.objects[i].instance_id = static_cast<int>(i) + 1;
  }
  return out;
}

}  // namespace semloc::stress
