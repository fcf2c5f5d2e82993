#include "sim/internal/physics_scene.h"

#include <utility>

#include "core/error.h"

namespace semloc::sim::internal {
namespace {

// Contact margin of the static meshes, metres. Bullet's default (4 cm) would make small clutter
// float visibly above desks; 1 mm is enough for stable contacts at the settling time step.
constexpr btScalar kStaticMargin = 0.001;

std::string EntryName(const std::string& list, std::size_t index, const std::string& what,
                      const scenes::SourceLocation& source) {
  // Appended piece by piece: GCC 12 misreads chained `+` on temporaries here as overlapping
  // copies (-Wrestrict) once inlined.
  std::string name = list;
  name += "[";
  name += std::to_string(index);
  name += "] ";
  name += what;
  if (!source.file.empty()) {
    name += " (";
    name += std::filesystem::path(source.file).filename().string();
    if (source.line > 0) {
      name += ":";
      name += std::to_string(source.line);
    }
    name += ")";
  }
  return name;
}

std::shared_ptr<const scenes::MeshAsset> Load(scenes::MeshCache& cache, const scenes::MeshRef& ref,
                                              const std::string& name) {
  try {
    return cache.Get(ref);
  } catch (const InputError& error) {
    throw InputError(name + ": " + error.what());
  }
}

}  // namespace

btTransform RigidTransform(const scenes::Placement& placement) {
  scenes::Placement rigid = placement;
  rigid.scale = 1.0;
  const Eigen::Affine3d transform = scenes::PlacementTransform(rigid);
  const Eigen::Matrix3d& r = transform.linear();
  const Eigen::Vector3d& t = transform.translation();
  btMatrix3x3 basis(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1),
                    r(2, 2));
  return btTransform(basis, btVector3(t.x(), t.y(), t.z()));
}

PhysicsScene::PhysicsScene(const scenes::SceneDescription& scene, scenes::MeshCache& cache)
    : configuration_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(configuration_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btSequentialImpulseConstraintSolver>()),
      world_(std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                       solver_.get(), configuration_.get())) {
  world_->setGravity(btVector3(0, 0, -9.81));
  for (std::size_t i = 0; i < scene.structure.size(); ++i) {
    const scenes::StructureElement& element = scene.structure[i];
    if (element.box_size) {
      const std::string name = EntryName("structure", i, "box", element.source);
      auto box = std::make_shared<const scenes::MeshAsset>(
          scenes::MakeBoxAsset(*element.box_size, element.material));
      assets_.push_back(box);
      AddStatic(*box, element.placement, name);
    } else if (element.mesh) {
      const std::string name =
          EntryName("structure", i, element.mesh->path.filename().string(), element.source);
      assets_.push_back(Load(cache, *element.mesh, name));
      AddStatic(*assets_.back(), element.placement, name);
    }
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const scenes::ObjectInstance& object = scene.objects[i];
    const int class_index = object.class_id - 1;
    if (class_index < 0 || class_index >= static_cast<int>(scene.classes.size())) continue;
    const std::string name = EntryName("objects", i, object.class_name, object.source);
    assets_.push_back(Load(cache, scene.classes[class_index].mesh, name));
    AddStatic(*assets_.back(), object.placement, name);
  }
  for (std::size_t i = 0; i < scene.distractors.size(); ++i) {
    const scenes::Distractor& distractor = scene.distractors[i];
    const std::string name =
        EntryName("distractors", i, distractor.mesh.path.filename().string(), distractor.source);
    assets_.push_back(Load(cache, distractor.mesh, name));
    AddStatic(*assets_.back(), distractor.placement, name);
  }
  // The floor plane, last, so entries_ indices of scene entries stay in scene order.
  auto plane = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
  plane->setMargin(kStaticMargin);
  auto object = std::make_unique<btCollisionObject>();
  object->setCollisionShape(plane.get());
  object->setUserIndex(static_cast<int>(entries_.size()));
  object->setFriction(0.8);
  object->setRollingFriction(0.01);
  object->setUserPointer(this);
  entries_.push_back(StaticEntry{kFloorName});
  world_->addCollisionObject(object.get(), btBroadphaseProxy::StaticFilter,
                             btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  instance_shapes_.push_back(std::move(plane));
  objects_.push_back(std::move(object));
}

PhysicsScene::~PhysicsScene() {
  // Bodies added later by users of world() are theirs to remove; ours go first.
  for (auto& object : objects_) world_->removeCollisionObject(object.get());
}

btBvhTriangleMeshShape* PhysicsScene::ShapeOf(const scenes::MeshAsset& asset) {
  for (MeshShape& mesh : meshes_) {
    if (mesh.asset == &asset) return mesh.shape.get();
  }
  auto triangles = std::make_unique<btTriangleMesh>(/*use32bitIndices=*/true,
                                                    /*use4componentVertices=*/false);
  for (const scenes::MeshPart& part : asset.parts) {
    for (std::size_t k = 0; k + 2 < part.indices.size(); k += 3) {
      const Eigen::Vector3f& a = part.positions[part.indices[k]];
      const Eigen::Vector3f& b = part.positions[part.indices[k + 1]];
      const Eigen::Vector3f& c = part.positions[part.indices[k + 2]];
      triangles->addTriangle(btVector3(a.x(), a.y(), a.z()), btVector3(b.x(), b.y(), b.z()),
                             btVector3(c.x(), c.y(), c.z()), /*removeDuplicateVertices=*/false);
    }
  }
  auto shape = std::make_unique<btBvhTriangleMeshShape>(triangles.get(),
                                                        /*useQuantizedAabbCompression=*/true);
  shape->setMargin(kStaticMargin);
  meshes_.push_back(MeshShape{&asset, std::move(triangles), std::move(shape)});
  return meshes_.back().shape.get();
}

void PhysicsScene::AddStatic(const scenes::MeshAsset& asset, const scenes::Placement& placement,
                             std::string name) {
  if (asset.NumTriangles() == 0) return;
  btCollisionShape* shape = ShapeOf(asset);
  if (placement.scale != 1.0) {
    const btScalar s = static_cast<btScalar>(placement.scale);
    auto scaled = std::make_unique<btScaledBvhTriangleMeshShape>(
        static_cast<btBvhTriangleMeshShape*>(shape), btVector3(s, s, s));
    shape = scaled.get();
    instance_shapes_.push_back(std::move(scaled));
  }
  auto object = std::make_unique<btCollisionObject>();
  object->setCollisionShape(shape);
  object->setWorldTransform(RigidTransform(placement));
  object->setUserIndex(static_cast<int>(entries_.size()));
  object->setUserPointer(this);
  object->setFriction(0.8);
  object->setRollingFriction(0.01);
  entries_.push_back(StaticEntry{std::move(name)});
  world_->addCollisionObject(object.get(), btBroadphaseProxy::StaticFilter,
                             btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  objects_.push_back(std::move(object));
}

const StaticEntry* PhysicsScene::EntryOf(const btCollisionObject& object) const {
  if (object.getUserPointer() != this) return nullptr;
  return &entries_[static_cast<std::size_t>(object.getUserIndex())];
}

}  // namespace semloc::sim::internal
