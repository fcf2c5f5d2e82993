#include "stress/scene_oracle.h"

#include <cmath>
#include <memory>

#include "core/error.h"
#include "core/validation.h"
#include "harness/floor_plan_builder.h"
#include "sim/ray_caster.h"
#include "sim/world.h"

namespace semloc::stress {

std::string SceneOracleOptions::Validate() const {
  std::string v;
  const std::string p = "SceneOracleOptions";
  RequireFinite(v, rays_per_landmark >= 1, p, "rays_per_landmark", rays_per_landmark, ">= 1");
  RequireFinite(v, std::isfinite(eye_height_m), p, "eye_height_m", eye_height_m, "finite");
  RequireFinite(v, std::isfinite(max_range_m), p, "max_range_m", max_range_m, "finite");
  return v + oracle.Validate();
}

AmbiguityOracle MakeSceneOracle(const scenes::SceneDescription& scene,
                                const SceneOracleOptions& options) {
  ThrowIfInvalid(options.Validate());
  harness::FloorPlanBuildOptions plan_options;
  plan_options.resolution_m = options.oracle.cell_m;
  const localization::FloorPlan plan = harness::BuildFloorPlan(scene, plan_options);
  std::vector<Eigen::Vector2d> cells;
  for (int row = 0; row < plan.rows(); ++row) {
    for (int col = 0; col < plan.cols(); ++col) {
      const Eigen::Vector2d centre =
          plan.floor_min() + plan.resolution_m() * Eigen::Vector2d(col + 0.5, row + 0.5);
      if (plan.IsFree(centre)) cells.push_back(centre);
    }
  }
  // The visibility function owns the world and its ray caster.
  auto world = std::make_shared<const sim::World>(scene);
  auto caster = std::make_shared<const sim::RayCaster>(*world);
  const double eye =
      options.eye_height_m > 0.0 ? options.eye_height_m : scene.robot.camera_height_m;
  const ObjectMap& map = world->object_map();
  const int rays = options.rays_per_landmark;
  const double max_range = options.max_range_m;
  VisibilityFn visible = [world, caster, eye, rays, max_range](const Eigen::Vector2d& at,
                                                               const Landmark& l) {
    const Eigen::Vector2d flat = l.xyz_world.head<2>() - at;
    if (max_range > 0.0 && flat.norm() > max_range) return false;
    const int target = world->LandmarkIndex(l.instance_id);
    const ObjectMap& map = world->object_map();
    const VerticalExtent extent =
        map.class_extents.empty() ? VerticalExtent{} : map.class_extents[l.class_id - 1];
    const Eigen::Vector3f origin(static_cast<float>(at.x()), static_cast<float>(at.y()),
                                 static_cast<float>(eye));
    for (int k = 0; k < rays; ++k) {
      const double f = (k + 0.5) / rays;
      const Eigen::Vector3d point =
          l.xyz_world +
          Eigen::Vector3d(0, 0, extent.bottom_m + f * (extent.top_m - extent.bottom_m));
      const Eigen::Vector3f d = point.cast<float>() - origin;
      sim::Ray ray;
      ray.origin = origin;
      ray.direction = d.normalized();
      ray.max_distance = d.norm() + 0.05f;  // a little past the point: its own surface counts.
      const sim::RayHit hit = caster->Cast(ray);
      if (!hit.IsHit() || hit.instance_index == target) return true;
    }
    return false;
  };
  return AmbiguityOracle(map, std::move(cells), std::move(visible), options.oracle);
}

}  // namespace semloc::stress
