#include "sim/settling.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "core/angles.h"
#include "core/error.h"
#include "core/random.h"
#include "sim/internal/physics_scene.h"

namespace semloc::sim {
namespace {

// Contacts closer than this (metres, between margin-inflated shapes) count as touching when
// looking for what a body rests on.
constexpr double kTouchDistance = 0.002;
// A contact supports a body if its normal (pointing into the body) is within ~60 degrees of up.
constexpr double kSupportNormalZ = 0.5;

// One dropped copy during the simulation.
struct Body {
  int clutter_index = 0;
  int copy = 0;
  std::string name;  // "clutter[1] #0".
  scenes::MeshRef mesh;
  double scale = 1.0;
  btVector3 centre_in_mesh;  // the body origin (bounding-box centre) in the scaled mesh frame.
  std::unique_ptr<btConvexHullShape> hull;
  std::unique_ptr<btRigidBody> body;
};

// Uniformly random rotation (Shoemake's method) from three uniforms in [0, 1).
btQuaternion RandomRotation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double u1 = unit(rng), u2 = unit(rng), u3 = unit(rng);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  return btQuaternion(a * std::sin(kTwoPi * u2), a * std::cos(kTwoPi * u2),
                      b * std::sin(kTwoPi * u3), b * std::cos(kTwoPi * u3));
}

// Placement of the mesh origin of a body with world transform `body` (scale kept).
scenes::Placement PlacementOf(const btTransform& body, const btVector3& centre_in_mesh,
                              double scale) {
  const btTransform mesh = body * btTransform(btQuaternion::getIdentity(), -centre_in_mesh);
  const btMatrix3x3& r = mesh.getBasis();
  const btVector3& t = mesh.getOrigin();
  scenes::Placement placement;
  placement.xyz = Eigen::Vector3d(t.x(), t.y(), t.z());
  // R = Rz(yaw) Ry(pitch) Rx(roll).
  const double r00 = r[0][0], r10 = r[1][0], r20 = r[2][0], r21 = r[2][1], r22 = r[2][2];
  placement.pitch = std::atan2(-r20, std::sqrt(r00 * r00 + r10 * r10));
  placement.yaw = WrapAngle(std::atan2(r10, r00));
  placement.roll = WrapAngle(std::atan2(r21, r22));
  placement.scale = scale;
  return placement;
}

// Deepest overlap and what supports `object`, from a fresh narrow-phase contact test.
struct ContactReport : btCollisionWorld::ContactResultCallback {
  const btCollisionObject* self = nullptr;
  double deepest = 0.0;                                            // most negative distance.
  std::vector<std::pair<const btCollisionObject*, int>> supports;  // object, contact count.

  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                           const btCollisionObjectWrapper* b, int, int) override {
    const bool self_is_a = a->getCollisionObject() == self;
    const btCollisionObject* other = self_is_a ? b->getCollisionObject() : a->getCollisionObject();
    const double distance = cp.getDistance();
    deepest = std::min(deepest, distance);
    // m_normalWorldOnB points from B towards A.
    const double up = self_is_a ? cp.m_normalWorldOnB.z() : -cp.m_normalWorldOnB.z();
    if (distance < kTouchDistance && up > kSupportNormalZ) {
      auto it = std::find_if(supports.begin(), supports.end(),
                             [&](const auto& entry) { return entry.first == other; });
      if (it == supports.end()) {
        supports.emplace_back(other, 1);
      } else {
        ++it->second;
      }
    }
    return 0;
  }
};

// Feeds the contact points of the world's persistent manifolds that involve report.self.
void AddManifoldContacts(btCollisionWorld& world, ContactReport& report) {
  btDispatcher& dispatcher = *world.getDispatcher();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    btPersistentManifold& manifold = *dispatcher.getManifoldByIndexInternal(m);
    const btCollisionObject* a = manifold.getBody0();
    const btCollisionObject* b = manifold.getBody1();
    if (a != report.self && b != report.self) continue;
    btCollisionObjectWrapper wrap_a(nullptr, a->getCollisionShape(), a, a->getWorldTransform(), -1,
                                    -1);
    btCollisionObjectWrapper wrap_b(nullptr, b->getCollisionShape(), b, b->getWorldTransform(), -1,
                                    -1);
    for (int p = 0; p < manifold.getNumContacts(); ++p) {
      report.addSingleResult(manifold.getContactPoint(p), &wrap_a, 0, -1, &wrap_b, 0, -1);
    }
  }
}

// True if `shape` at `pose` overlaps anything already in `world`.
bool Overlaps(btCollisionWorld& world, btCollisionShape& shape, const btTransform& pose) {
  btCollisionObject probe;
  probe.setCollisionShape(&shape);
  probe.setWorldTransform(pose);
  ContactReport report;
  report.self = &probe;
  world.contactTest(&probe, report);
  return report.deepest < 0.0;
}

// The mesh clutter item `key` drops: its own, or its class's. Throws InputError for a class
// that is not in the scene.
scenes::MeshRef ClutterMesh(const scenes::SceneDescription& scene, const scenes::ClutterItem& item,
                            const std::string& key) {
  if (item.mesh) return *item.mesh;
  const int class_index = item.class_id - 1;
  if (class_index < 0 || class_index >= static_cast<int>(scene.classes.size())) {
    throw InputError(Problem{.file = item.source.file,
                             .line = item.source.line,
                             .key = key + ".class",
                             .value = item.class_name,
                             .expected = "expected a class of the scene"});
  }
  return scene.classes[class_index].mesh;
}

// One clutter item's mesh, prepared once for all its copies.
struct ClutterShape {
  int clutter_index = 0;
  std::string key;  // "clutter[1]".
  scenes::MeshRef ref;
  std::shared_ptr<const scenes::MeshAsset> asset;
  Eigen::Vector3d centre;  // bounding-box centre of the scaled mesh.
  Eigen::Vector3d size;    // bounding-box size of the scaled mesh.
};

// The convex hull of the scaled mesh around its bounding-box centre.
std::unique_ptr<btConvexHullShape> MakeHull(const ClutterShape& shape, double scale,
                                            double margin) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const scenes::MeshPart& part : shape.asset->parts) {
    for (const Eigen::Vector3f& p : part.positions) {
      const Eigen::Vector3d q = p.cast<double>() * scale - shape.centre;
      hull->addPoint(btVector3(q.x(), q.y(), q.z()), /*recalculateLocalAabb=*/false);
    }
  }
  hull->optimizeConvexHull();
  hull->recalcLocalAabb();
  hull->setMargin(margin);
  return hull;
}

// A drop pose of `hull` that overlaps nothing in `world`. Throws InputError naming the item
// when max_drop_attempts draws find none.
btTransform DrawDropPose(btCollisionWorld& world, btConvexHullShape& hull,
                         const scenes::ClutterItem& item, const std::string& key, int copy,
                         const SettlingOptions& options, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(item.region_min.x(), item.region_max.x());
  std::uniform_real_distribution<double> y(item.region_min.y(), item.region_max.y());
  std::uniform_real_distribution<double> yaw(-kPi, kPi);
  btTransform pose;
  bool free = false;
  for (int attempt = 0; attempt < options.max_drop_attempts && !free; ++attempt) {
    const double px = x(rng), py = y(rng);
    const btQuaternion rotation =
        item.upright ? btQuaternion(btVector3(0, 0, 1), yaw(rng)) : RandomRotation(rng);
    pose = btTransform(rotation, btVector3(px, py, item.drop_z_m));
    free = !Overlaps(world, hull, pose);
  }
  if (!free) {
    throw InputError(
        Problem{.file = item.source.file,
                .line = item.source.line,
                .key = key,
                .expected = "expected a drop region with room: no free pose for copy " +
                            std::to_string(copy) + " in " +
                            std::to_string(options.max_drop_attempts) + " draws"});
  }
  return pose;
}

// Copy `copy` of `shape`'s item at a free drop pose, added to `world` as body number `index`.
std::unique_ptr<Body> DropCopy(btDiscreteDynamicsWorld& world, const ClutterShape& shape,
                               const scenes::ClutterItem& item, int copy, int index,
                               const SettlingOptions& options, std::mt19937_64& rng) {
  auto body = std::make_unique<Body>();
  body->clutter_index = shape.clutter_index;
  body->copy = copy;
  body->name = shape.key + " #" + std::to_string(copy);
  body->mesh = shape.ref;
  body->scale = item.scale;
  body->centre_in_mesh = btVector3(shape.centre.x(), shape.centre.y(), shape.centre.z());
  body->hull = MakeHull(shape, item.scale, options.hull_margin_m);
  const btTransform pose = DrawDropPose(world, *body->hull, item, shape.key, copy, options, rng);
  const double mass = options.density * shape.size.prod();
  btVector3 inertia(0, 0, 0);
  body->hull->calculateLocalInertia(mass, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, body->hull.get(), inertia);
  info.m_startWorldTransform = pose;
  info.m_friction = options.friction;
  info.m_rollingFriction = options.rolling_friction;
  info.m_spinningFriction = options.rolling_friction;
  info.m_restitution = options.restitution;
  body->body = std::make_unique<btRigidBody>(info);
  // The rest test of Simulate decides when to stop; Bullet's sleeping could freeze a body
  // mid-tip.
  body->body->setActivationState(DISABLE_DEACTIVATION);
  body->body->setUserIndex(index);
  world.addRigidBody(body->body.get());
  return body;
}

// Every copy of every clutter item of `scene`, dropped into `world` in clutter order.
std::vector<std::unique_ptr<Body>> DropClutter(const scenes::SceneDescription& scene,
                                               scenes::MeshCache& cache,
                                               btDiscreteDynamicsWorld& world,
                                               const SettlingOptions& options,
                                               std::mt19937_64& rng) {
  std::vector<std::unique_ptr<Body>> bodies;
  for (std::size_t i = 0; i < scene.clutter.size(); ++i) {
    const scenes::ClutterItem& item = scene.clutter[i];
    ClutterShape shape{.clutter_index = static_cast<int>(i),
                       .key = "clutter[" + std::to_string(i) + "]"};
    shape.ref = ClutterMesh(scene, item, shape.key);
    try {
      shape.asset = cache.Get(shape.ref);
    } catch (const InputError& error) {
      throw InputError(Problem{.file = item.source.file,
                               .line = item.source.line,
                               .key = shape.key,
                               .expected = error.what()});
    }
    shape.centre = (shape.asset->bounds.center().cast<double>()) * item.scale;
    shape.size = shape.asset->bounds.sizes().cast<double>() * item.scale;
    for (int copy = 0; copy < item.count; ++copy) {
      bodies.push_back(
          DropCopy(world, shape, item, copy, static_cast<int>(bodies.size()), options, rng));
    }
  }
  return bodies;
}

// Steps `world` until every body has been at rest for rest_duration_s or max_time_s has run
// out; sets result.simulated_time and result.at_rest.
void Simulate(btDiscreteDynamicsWorld& world, const std::vector<std::unique_ptr<Body>>& bodies,
              const SettlingOptions& options, SettlingResult& result) {
  const long max_steps = static_cast<long>(std::ceil(options.max_time_s / options.time_step_s));
  const long rest_steps =
      static_cast<long>(std::ceil(options.rest_duration_s / options.time_step_s));
  long quiet_steps = 0;
  long step = 0;
  result.at_rest = false;
  for (; step < max_steps; ++step) {
    // maxSubSteps = 0: exactly one step of time_step_s, no interpolation.
    world.stepSimulation(options.time_step_s, 0);
    const bool quiet = std::all_of(bodies.begin(), bodies.end(), [&](const auto& body) {
      return body->body->getLinearVelocity().length() < options.rest_linear_speed_mps &&
             body->body->getAngularVelocity().length() < options.rest_angular_speed_radps;
    });
    quiet_steps = quiet ? quiet_steps + 1 : 0;
    if (quiet_steps > rest_steps) {
      result.at_rest = true;
      ++step;
      break;
    }
  }
  result.simulated_time = static_cast<double>(step) * options.time_step_s;
}

// Where `body` ended: pose, speeds, penetration and what it rests on.
SettledItem Describe(const Body& body, const std::vector<std::unique_ptr<Body>>& bodies,
                     internal::PhysicsScene& physics) {
  btDiscreteDynamicsWorld& world = physics.world();
  SettledItem settled;
  settled.clutter_index = body.clutter_index;
  settled.copy = body.copy;
  settled.placement = PlacementOf(body.body->getWorldTransform(), body.centre_in_mesh, body.scale);
  settled.linear_speed = body.body->getLinearVelocity().length();
  settled.angular_speed = body.body->getAngularVelocity().length();
  // The solver's contact manifolds, then a fresh narrow-phase test for the penetration.
  ContactReport report;
  report.self = body.body.get();
  AddManifoldContacts(world, report);
  world.contactTest(body.body.get(), report);
  settled.penetration = std::max(0.0, -report.deepest);
  if (!report.supports.empty()) {
    const auto best =
        std::max_element(report.supports.begin(), report.supports.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; });
    if (const internal::StaticEntry* entry = physics.EntryOf(*best->first)) {
      settled.support = entry->name;
    } else {
      settled.support = bodies[static_cast<std::size_t>(best->first->getUserIndex())]->name;
    }
  }
  return settled;
}

// Appends the settled copy to `scene`: a class copy as an object (the next instance id), a mesh
// copy as a distractor; sets settled.is_object and settled.index.
void AddToScene(const scenes::ClutterItem& item, int copy, SettledItem& settled,
                scenes::SceneDescription& scene) {
  scenes::Variation variation = item.variation;
  variation.seed = DeriveSeed(item.variation.seed, 0, static_cast<std::uint64_t>(copy));
  if (item.mesh) {
    settled.is_object = false;
    settled.index = static_cast<int>(scene.distractors.size());
    scenes::Distractor distractor;
    distractor.mesh = *item.mesh;
    distractor.placement = settled.placement;
    distractor.variation = variation;
    distractor.source = item.source;
    scene.distractors.push_back(std::move(distractor));
  } else {
    settled.is_object = true;
    settled.index = static_cast<int>(scene.objects.size());
    scenes::ObjectInstance object;
    object.class_name = item.class_name;
    object.class_id = item.class_id;
    object.instance_id = settled.index + 1;
    object.placement = settled.placement;
    object.variation = variation;
    object.source = item.source;
    scene.objects.push_back(std::move(object));
  }
}

}  // namespace

std::string SettlingOptions::Validate() const {
  std::string violations;
  const auto check = [&](bool ok, const char* name, double value, const char* what) {
    if (!ok || !std::isfinite(value)) {
      violations += std::string("SettlingOptions.") + name + " = " + std::to_string(value) +
                    ": must be " + what + "\n";
    }
  };
  check(time_step_s > 0.0, "time_step_s", time_step_s, "> 0 (seconds)");
  check(max_time_s > 0.0, "max_time_s", max_time_s, "> 0 (seconds)");
  check(rest_linear_speed_mps > 0.0, "rest_linear_speed_mps", rest_linear_speed_mps, "> 0 (m/s)");
  check(rest_angular_speed_radps > 0.0, "rest_angular_speed_radps", rest_angular_speed_radps,
        "> 0 (rad/s)");
  check(rest_duration_s >= 0.0, "rest_duration_s", rest_duration_s, ">= 0 (seconds)");
  check(friction >= 0.0, "friction", friction, ">= 0");
  check(rolling_friction >= 0.0, "rolling_friction", rolling_friction, ">= 0");
  check(restitution >= 0.0 && restitution <= 1.0, "restitution", restitution, "in [0, 1]");
  check(density > 0.0, "density", density, "> 0 (kg/m^3)");
  check(hull_margin_m > 0.0, "hull_margin_m", hull_margin_m, "> 0 (metres)");
  check(max_drop_attempts >= 1, "max_drop_attempts", max_drop_attempts, ">= 1");
  return violations;
}

SettlingResult SettleClutter(const scenes::SceneDescription& scene, const SettlingOptions& options,
                             std::mt19937_64& rng) {
  ThrowIfInvalid(options.Validate());
  SettlingResult result;
  result.scene = scene;
  result.scene.clutter.clear();
  result.at_rest = true;
  if (scene.clutter.empty()) return result;

  scenes::MeshCache cache;
  internal::PhysicsScene physics(scene, cache);
  btDiscreteDynamicsWorld& world = physics.world();
  const std::vector<std::unique_ptr<Body>> bodies = DropClutter(scene, cache, world, options, rng);
  Simulate(world, bodies, options, result);
  for (const auto& body : bodies) {
    SettledItem settled = Describe(*body, bodies, physics);
    AddToScene(scene.clutter[body->clutter_index], body->copy, settled, result.scene);
    result.items.push_back(std::move(settled));
  }
  for (const auto& body : bodies) world.removeRigidBody(body->body.get());
  return result;
}

}  // namespace semloc::sim
