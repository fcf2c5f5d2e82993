#include "sim/collision_world.h"

#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <thread>

#include "scenes/scene.h"
#include "sim/laser.h"
#include "sim/ray_caster.h"
#include "sim/world.h"
#include "tests/support/box_room.h"

namespace semloc::sim {
namespace {

std::filesystem::path Shipped(const std::string& name) {
  return std::filesystem::path(SEMLOC_SOURCE_DIR) / "scenes" / name;
}

// Rays from random points inside the hall's bounds (below 4 m) in uniformly random directions.
std::vector<Ray> RandomRays(const World& world, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::AlignedBox3d& bounds = world.bounds();
  std::vector<Ray> rays(count);
  for (Ray& ray : rays) {
    const Eigen::Vector3d origin(
        bounds.min().x() + 0.05 * bounds.sizes().x() + 0.9 * bounds.sizes().x() * unit(rng),
        bounds.min().y() + 0.05 * bounds.sizes().y() + 0.9 * bounds.sizes().y() * unit(rng),
        0.2 + 3.8 * unit(rng));
    const double z = 2.0 * unit(rng) - 1.0;
    const double phi = 2.0 * M_PI * unit(rng);
    const double r = std::sqrt(1.0 - z * z);
    ray.origin = origin.cast<float>();
    ray.direction = Eigen::Vector3f(r * std::cos(phi), r * std::sin(phi), z);
  }
  return rays;
}

class Station : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { world_ = new World(scenes::LoadScene(Shipped("station.yaml"))); }
  static void TearDownTestSuite() { delete world_; }
  static World* world_;
};
World* Station::world_ = nullptr;

TEST_F(Station, EmbreeAndBulletFindTheSameFirstSurface) {
  const RayCaster embree(*world_);
  const CollisionWorld bullet(*world_);
  const std::vector<Ray> rays = RandomRays(*world_, 20000, 1);
  std::vector<RayHit> a(rays.size());
  std::vector<RayHit> b(rays.size());
  embree.Cast(rays, a);
  bullet.Cast(rays, b);
  int agree = 0;
  int hits = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    hits += a[i].IsHit() ? 1 : 0;
    const bool same_instance = a[i].instance_index == b[i].instance_index;
    // Bullet's quantised BVH and single precision put its hits within a millimetre.
    const bool same_distance =
        (!a[i].IsHit() && !b[i].IsHit()) || std::abs(a[i].distance - b[i].distance) < 1e-3f;
    agree += same_instance && same_distance ? 1 : 0;
  }
  EXPECT_GT(hits, 19000);  // the hall is closed.
  EXPECT_GE(agree, 0.999 * rays.size()) << agree << " of " << rays.size();
}

TEST(Office, EmbreeAndBulletFindTheSameFirstSurface) {
  const World world(scenes::LoadScene(Shipped("office.yaml")));
  const RayCaster embree(world);
  const CollisionWorld bullet(world);
  const std::vector<Ray> rays = RandomRays(world, 20000, 3);
  std::vector<RayHit> a(rays.size());
  std::vector<RayHit> b(rays.size());
  embree.Cast(rays, a);
  bullet.Cast(rays, b);
  int agree = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const bool same_distance =
        (!a[i].IsHit() && !b[i].IsHit()) || std::abs(a[i].distance - b[i].distance) < 1e-3f;
    agree += a[i].instance_index == b[i].instance_index && same_distance ? 1 : 0;
  }
  EXPECT_GE(agree, 0.999 * rays.size()) << agree << " of " << rays.size();
}

TEST_F(Station, EveryLaserPointCarriesTheLandmarkItHit) {
  const LaserScanner scanner(*world_);
  const ObjectMap& map = world_->object_map();
  std::mt19937_64 rng(1);
  int labelled = 0;
  std::set<int> seen;
  // A spinning scan from every 10th frame of the trajectory.
  const std::vector<Pose2> poses =
      scenes::LoadScene(Shipped("station.yaml")).TrajectoryFramePoses();
  for (std::size_t f = 0; f < poses.size(); f += 10) {
    const LaserScan scan = scanner.Scan(SpinningLaserModel{}, poses[f], rng);
    for (const LaserPoint& point : scan.points) {
      if (point.instance_id == 0) continue;
      ++labelled;
      seen.insert(static_cast<int>(point.instance_id));
      const Landmark* landmark = map.FindInstance(static_cast<int>(point.instance_id));
      ASSERT_NE(landmark, nullptr);
      EXPECT_EQ(static_cast<int>(point.class_id), landmark->class_id);
      // The point lies on that landmark's mesh: inside its world bounds (1 mm slack).
      const Eigen::Vector2d xy = poses[f].TransformPoint(point.xyz.cast<double>().head<2>());
      const Eigen::Vector3d world_point(xy.x(), xy.y(), point.xyz.z());
      const WorldInstance& instance =
          world_->instances()[world_->LandmarkIndex(static_cast<int>(point.instance_id))];
      EXPECT_LT(instance.world_box.exteriorDistance(world_point), 1e-3);
    }
  }
  EXPECT_GT(labelled, 100);
  EXPECT_GE(seen.size(), 5u);
}

TEST_F(Station, CollisionObjectsCarryInstanceIndexAndLandmarkIds) {
  CollisionWorld bullet(*world_);
  ASSERT_EQ(bullet.num_objects(), static_cast<int>(world_->instances().size()));
  int landmarks = 0;
  for (int i = 0; i < bullet.num_objects(); ++i) {
    const btCollisionObject& object = bullet.object(i);
    const WorldInstance& instance = world_->instances()[i];
    EXPECT_EQ(object.getUserIndex(), i);
    EXPECT_EQ(object.getUserIndex2(), instance.instance_id);
    EXPECT_EQ(object.getUserIndex3(), instance.class_id);
    landmarks += instance.instance_id > 0 ? 1 : 0;
  }
  EXPECT_EQ(landmarks, static_cast<int>(world_->object_map().landmarks.size()));
  EXPECT_EQ(bullet.bullet_world().getNumCollisionObjects(), bullet.num_objects());
}

TEST_F(Station, CopiesOnTwoThreadsGiveTheSameHitsAsOne) {
  const CollisionWorld bullet(*world_);
  const CollisionWorld copy(bullet);
  const std::vector<Ray> rays = RandomRays(*world_, 4000, 2);
  std::vector<RayHit> serial(rays.size());
  bullet.Cast(rays, serial);
  std::vector<RayHit> parallel(rays.size());
  const std::size_t half = rays.size() / 2;
  std::thread other(
      [&] { copy.Cast(std::span(rays).subspan(half), std::span(parallel).subspan(half)); });
  bullet.Cast(std::span(rays).first(half), std::span(parallel).first(half));
  other.join();
  for (std::size_t i = 0; i < rays.size(); ++i) {
    EXPECT_EQ(serial[i].instance_index, parallel[i].instance_index);
    EXPECT_EQ(serial[i].distance, parallel[i].distance);
  }
}

TEST(RayCaster, FindsTheAnalyticWallOfTheBoxRoom) {
  const World world(testing::BoxRoomScene());
  const RayCaster caster(world);
  const Ray ray{.origin = Eigen::Vector3f(1.0f, 2.0f, 1.0f),
                .direction = Eigen::Vector3f(-1.0f, 0.0f, 0.0f)};
  const RayHit hit = caster.Cast(ray);
  ASSERT_TRUE(hit.IsHit());
  EXPECT_NEAR(hit.distance, 1.0, 1e-6);
  const RayHit short_ray =
      caster.Cast(Ray{.origin = ray.origin, .direction = ray.direction, .max_distance = 0.5f});
  EXPECT_FALSE(short_ray.IsHit());
  EXPECT_TRUE(std::isinf(short_ray.distance));
}

}  // namespace
}  // namespace semloc::sim
