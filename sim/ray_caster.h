#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <span>

#include "sim/world.h"

namespace semloc::sim {

// One ray in the world frame W.
struct Ray {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();             // metres.
  Eigen::Vector3f direction = Eigen::Vector3f::UnitX();         // unit length.
  float max_distance = std::numeric_limits<float>::infinity();  // metres; > 0.
};

// The first surface along a ray.
struct RayHit {
  float distance = std::numeric_limits<float>::infinity();  // metres; +inf if nothing within.
  int instance_index = -1;  // index into World::instances() of the surface hit; -1 if none.
  bool IsHit() const { return instance_index >= 0; }
};

// The laser's ray caster: Embree 3 over every triangle of every World instance (the renderer's
// geometry, transformed to W), with geometry id = instance index. Casting is read-only and
// thread-safe, so one RayCaster serves every thread. Faces are hit from both sides.
class RayCaster {
 public:
  // Builds the BVH (tens of milliseconds for the station). Keeps no reference to `world`.
  // Throws std::runtime_error if Embree fails.
  explicit RayCaster(const World& world);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // Closest hit of each ray within [0, max_distance]; hits.size() must equal rays.size()
  // (asserted). Casts in packets of eight; coherent (neighbouring) rays are fastest.
  void Cast(std::span<const Ray> rays, std::span<RayHit> hits) const;
  RayHit Cast(const Ray& ray) const;

  std::size_t num_triangles() const { return num_triangles_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t num_triangles_ = 0;
};

}  // namespace semloc::sim
