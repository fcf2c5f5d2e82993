#include "stress/transforms.h"

#include <cmath>

#include "core/angles.h"
#include "core/error.h"
#include "core/validation.h"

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

}  // namespace semloc::stress
