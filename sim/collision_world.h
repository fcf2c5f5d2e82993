#pragma once

#include <memory>
#include <span>

#include "sim/ray_caster.h"
#include "sim/world.h"

class btCollisionWorld;
class btCollisionObject;

namespace semloc::sim {

// A Bullet collision world built from the same placed meshes the renderer draws: one static
// btBvhTriangleMeshShape per mesh asset, shared by all its instances (scaled instances wrap it
// in a btScaledBvhTriangleMeshShape), and one btCollisionObject per World instance with
//   getUserIndex()  = index into World::instances(),
//   getUserIndex2() = the landmark's instance id (0 for structure and distractors),
//   getUserIndex3() = the landmark's class id (0 for structure and distractors).
// For collision checks (robot footprint) and dynamics (settling); laser rays are cast with
// the faster RayCaster, and the two agree (tests/sim/collision_world_test.cpp).
//
// Debian's Bullet is built without its thread-safety option, so a CollisionWorld must be used
// by one thread at a time. Copies share the (read-only) mesh shapes and own their Bullet world,
// so give each thread its own copy.
class CollisionWorld {
 public:
  // Builds the shapes and the world (about 150 ms for the station). Keeps no reference to
  // `world`.
  explicit CollisionWorld(const World& world);
  // A new Bullet world over the same shared shapes.
  CollisionWorld(const CollisionWorld& other);
  CollisionWorld& operator=(const CollisionWorld&) = delete;
  ~CollisionWorld();

  // Closest hit of each ray with btCollisionWorld::rayTest. Rays with an infinite max_distance
  // are cut at the far side of the world's bounds. hits.size() must equal rays.size().
  void Cast(std::span<const Ray> rays, std::span<RayHit> hits) const;
  RayHit Cast(const Ray& ray) const;

  // The Bullet world, for contact tests and dynamics. Owned by this object.
  btCollisionWorld& bullet_world();
  // The collision object of World instance `index`.
  const btCollisionObject& object(int index) const;
  int num_objects() const;

 private:
  struct Shapes;
  struct Bullet;
  void BuildBullet();

  std::shared_ptr<const Shapes> shapes_;
  std::unique_ptr<Bullet> bullet_;
};

}  // namespace semloc::sim
