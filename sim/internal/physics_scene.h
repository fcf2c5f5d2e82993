#pragma once

// Bullet world of a scene's static geometry, shared by the robot's footprint check and physics
// settling. Internal: Bullet types stay out of the public headers.

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <string>
#include <vector>

#include "scenes/mesh.h"
#include "scenes/scene.h"

namespace semloc::sim::internal {

// Which scene entry a static collision object is; stored in its user index.
struct StaticEntry {
  std::string name;  // for messages: "distractors[12] bench.obj (station.yaml:95)".
};

// A btDiscreteDynamicsWorld holding every structure element, object and distractor of a scene
// as a static BVH triangle mesh (one shared BVH per mesh asset, scaled per instance), plus an
// infinite floor plane at z = 0 (so scenes whose meshes have no floor still have one).
// Not copyable; not thread-safe (Bullet worlds are not).
class PhysicsScene {
 public:
  // Loads the meshes through `cache`. Throws semloc::InputError naming the entry for a mesh
  // that cannot be imported.
  PhysicsScene(const scenes::SceneDescription& scene, scenes::MeshCache& cache);
  ~PhysicsScene();
  PhysicsScene(const PhysicsScene&) = delete;
  PhysicsScene& operator=(const PhysicsScene&) = delete;

  btDiscreteDynamicsWorld& world() { return *world_; }
  // The entry a collision object of this scene stands for, or null for other objects.
  const StaticEntry* EntryOf(const btCollisionObject& object) const;
  // The name EntryOf gives the floor plane.
  static constexpr const char* kFloorName = "the floor";

 private:
  void AddStatic(const scenes::MeshAsset& asset, const scenes::Placement& placement,
                 std::string name);
  btBvhTriangleMeshShape* ShapeOf(const scenes::MeshAsset& asset);

  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;

  struct MeshShape {
    const scenes::MeshAsset* asset;
    std::unique_ptr<btTriangleMesh> triangles;
    std::unique_ptr<btBvhTriangleMeshShape> shape;
  };
  std::vector<MeshShape> meshes_;
  std::vector<std::shared_ptr<const scenes::MeshAsset>> assets_;  // keeps boxes alive.
  std::vector<std::unique_ptr<btCollisionShape>> instance_shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> objects_;
  std::vector<StaticEntry> entries_;
};

// The rigid part of a placement (translation and rotation, without scale) as a btTransform.
btTransform RigidTransform(const scenes::Placement& placement);

}  // namespace semloc::sim::internal
