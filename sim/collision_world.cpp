#include "sim/collision_world.h"

#include <btBulletCollisionCommon.h>

#include <cassert>
#include <cmath>
#include <map>
#include <vector>

namespace semloc::sim {

// Triangle data and shapes of every distinct mesh asset, plus the placement of every instance.
// Immutable after construction, so copies of a CollisionWorld on other threads share it.
struct CollisionWorld::Shapes {
  struct Mesh {
    std::vector<float> vertices;  // x y z per vertex, mesh frame.
    std::vector<int> indices;
    std::unique_ptr<btTriangleIndexVertexArray> array;
    std::unique_ptr<btBvhTriangleMeshShape> shape;
  };
  struct Instance {
    btCollisionShape* shape = nullptr;  // a Mesh's shape or one of `scaled`.
    btTransform transform;              // rigid part of T_world_mesh.
    int instance_id = 0;
    int class_id = 0;
  };
  std::vector<std::unique_ptr<Mesh>> meshes;
  std::vector<std::unique_ptr<btScaledBvhTriangleMeshShape>> scaled;
  std::vector<Instance> instances;
  btVector3 bounds_min{0, 0, 0};
  btVector3 bounds_max{0, 0, 0};
  float far_distance = 1.0f;  // longer than any segment inside the bounds, metres.
};

struct CollisionWorld::Bullet {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};
  std::vector<std::unique_ptr<btCollisionObject>> objects;
};

CollisionWorld::CollisionWorld(const World& world) {
  auto shapes = std::make_shared<Shapes>();
  std::map<const scenes::MeshAsset*, Shapes::Mesh*> mesh_of_asset;
  for (const WorldInstance& instance : world.instances()) {
    const scenes::MeshAsset* asset = instance.asset.get();
    Shapes::Mesh*& mesh = mesh_of_asset[asset];
    if (mesh == nullptr) {
      auto built = std::make_unique<Shapes::Mesh>();
      int base = 0;
      for (const scenes::MeshPart& part : asset->parts) {
        for (const Eigen::Vector3f& p : part.positions) {
          built->vertices.insert(built->vertices.end(), {p.x(), p.y(), p.z()});
        }
        for (std::uint32_t index : part.indices) {
          built->indices.push_back(base + static_cast<int>(index));
        }
        base += static_cast<int>(part.positions.size());
      }
      btIndexedMesh indexed;
      indexed.m_numTriangles = static_cast<int>(built->indices.size() / 3);
      indexed.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(built->indices.data());
      indexed.m_triangleIndexStride = 3 * sizeof(int);
      indexed.m_numVertices = base;
      indexed.m_vertexBase = reinterpret_cast<const unsigned char*>(built->vertices.data());
      indexed.m_vertexStride = 3 * sizeof(float);
      indexed.m_indexType = PHY_INTEGER;
      indexed.m_vertexType = PHY_FLOAT;
      built->array = std::make_unique<btTriangleIndexVertexArray>();
      built->array->addIndexedMesh(indexed, PHY_INTEGER);
      built->shape = std::make_unique<btBvhTriangleMeshShape>(built->array.get(),
                                                              /*useQuantizedAabbCompression=*/true);
      mesh = built.get();
      shapes->meshes.push_back(std::move(built));
    }
    // T_world_mesh = translation * rotation * uniform scale (scenes::PlacementTransform).
    const Eigen::Matrix3d linear = instance.T_world_mesh.linear();
    const double scale = linear.col(0).norm();
    const Eigen::Matrix3d rotation = linear / scale;
    Shapes::Instance placed;
    placed.shape = mesh->shape.get();
    if (std::abs(scale - 1.0) > 1e-12) {
      const btScalar s = static_cast<btScalar>(scale);
      shapes->scaled.push_back(
          std::make_unique<btScaledBvhTriangleMeshShape>(mesh->shape.get(), btVector3(s, s, s)));
      placed.shape = shapes->scaled.back().get();
    }
    const Eigen::Vector3d t = instance.T_world_mesh.translation();
    placed.transform.setBasis(btMatrix3x3(rotation(0, 0), rotation(0, 1), rotation(0, 2),
                                          rotation(1, 0), rotation(1, 1), rotation(1, 2),
                                          rotation(2, 0), rotation(2, 1), rotation(2, 2)));
    placed.transform.setOrigin(btVector3(t.x(), t.y(), t.z()));
    placed.instance_id = instance.instance_id;
    placed.class_id = instance.class_id;
    shapes->instances.push_back(placed);
  }
  const Eigen::AlignedBox3d& bounds = world.bounds();
  if (!bounds.isEmpty()) {
    shapes->bounds_min = btVector3(bounds.min().x(), bounds.min().y(), bounds.min().z());
    shapes->bounds_max = btVector3(bounds.max().x(), bounds.max().y(), bounds.max().z());
    shapes->far_distance = static_cast<float>(bounds.diagonal().norm()) + 1.0f;
  }
  shapes_ = std::move(shapes);
  BuildBullet();
}

CollisionWorld::CollisionWorld(const CollisionWorld& other) : shapes_(other.shapes_) {
  BuildBullet();
}

CollisionWorld::~CollisionWorld() {
  if (bullet_ == nullptr) return;
  for (auto& object : bullet_->objects) bullet_->world.removeCollisionObject(object.get());
}

void CollisionWorld::BuildBullet() {
  bullet_ = std::make_unique<Bullet>();
  for (std::size_t i = 0; i < shapes_->instances.size(); ++i) {
    const Shapes::Instance& placed = shapes_->instances[i];
    auto object = std::make_unique<btCollisionObject>();
    // Bullet's API takes non-const shapes; it only reads them for static objects.
    object->setCollisionShape(placed.shape);
    object->setWorldTransform(placed.transform);
    object->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
    object->setUserIndex(static_cast<int>(i));
    object->setUserIndex2(placed.instance_id);
    object->setUserIndex3(placed.class_id);
    bullet_->world.addCollisionObject(object.get());
    bullet_->objects.push_back(std::move(object));
  }
  bullet_->world.updateAabbs();
}

void CollisionWorld::Cast(std::span<const Ray> rays, std::span<RayHit> hits) const {
  assert(rays.size() == hits.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Ray& ray = rays[i];
    // Bullet casts segments: an unbounded ray ends beyond the far side of the world. The
    // origin may lie outside the bounds, so add its distance to them.
    float length = ray.max_distance;
    if (!std::isfinite(length)) {
      const btVector3 o(ray.origin.x(), ray.origin.y(), ray.origin.z());
      const btVector3 centre = 0.5f * (shapes_->bounds_min + shapes_->bounds_max);
      length = shapes_->far_distance + (o - centre).length();
    }
    const btVector3 from(ray.origin.x(), ray.origin.y(), ray.origin.z());
    const btVector3 to =
        from + length * btVector3(ray.direction.x(), ray.direction.y(), ray.direction.z());
    btCollisionWorld::ClosestRayResultCallback callback(from, to);
    bullet_->world.rayTest(from, to, callback);
    if (callback.hasHit()) {
      hits[i].distance = callback.m_closestHitFraction * length;
      hits[i].instance_index = callback.m_collisionObject->getUserIndex();
    } else {
      hits[i] = RayHit{};
    }
  }
}

RayHit CollisionWorld::Cast(const Ray& ray) const {
  RayHit hit;
  Cast(std::span<const Ray>(&ray, 1), std::span<RayHit>(&hit, 1));
  return hit;
}

btCollisionWorld& CollisionWorld::bullet_world() { return bullet_->world; }

const btCollisionObject& CollisionWorld::object(int index) const {
  return *bullet_->objects.at(static_cast<std::size_t>(index));
}

int CollisionWorld::num_objects() const { return static_cast<int>(bullet_->objects.size()); }

}  // namespace semloc::sim
