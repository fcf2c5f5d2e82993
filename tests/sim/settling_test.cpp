#include "sim/settling.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/error.h"
#include "scenes/mesh.h"
#include "scenes/scene.h"

namespace semloc::sim {
namespace {

using ::testing::HasSubstr;

const char* const kOffice = SEMLOC_SOURCE_DIR "/scenes/office.yaml";

int ClassId(const scenes::SceneDescription& scene, const std::string& name) {
  for (const scenes::LandmarkClass& c : scene.classes) {
    if (c.name == name) return c.class_id;
  }
  return 0;
}

scenes::ClutterItem Item(const scenes::SceneDescription& scene, const std::string& name, int count,
                         Eigen::Vector2d min, Eigen::Vector2d max, double drop_z, bool upright) {
  scenes::ClutterItem item;
  item.class_name = name;
  item.class_id = ClassId(scene, name);
  item.count = count;
  item.region_min = min;
  item.region_max = max;
  item.drop_z_m = drop_z;
  item.upright = upright;
  return item;
}

// The office with clutter: upright mugs dropped onto the west desk of the south pair (top at
// 0.74 m, x 3.85..4.55, y 2.8..4.2), cups and ski boots tumbling onto the floor of the open
// middle of the room.
scenes::SceneDescription ClutteredOffice() {
  scenes::SceneDescription scene = scenes::LoadScene(kOffice);
  scene.clutter.push_back(Item(scene, "mug", 3, {3.95, 2.95}, {4.25, 4.05}, 0.85, true));
  scene.clutter.push_back(Item(scene, "cup", 3, {2.5, 4.5}, {3.5, 5.5}, 0.4, false));
  scene.clutter.push_back(Item(scene, "ski_boot", 2, {6.5, 4.5}, {7.5, 5.5}, 0.5, false));
  return scene;
}

struct Settled {
  SettlingResult result;
  scenes::SceneDescription input;
};

const Settled& SettledOffice() {
  static const Settled* settled = [] {
    auto* s = new Settled;
    s->input = ClutteredOffice();
    std::mt19937_64 rng(42);
    s->result = SettleClutter(s->input, SettlingOptions{}, rng);
    return s;
  }();
  return *settled;
}

// Lowest point of a placed mesh, metres (world z).
double LowestZ(const scenes::MeshRef& mesh, const scenes::Placement& placement) {
  const scenes::MeshAsset asset = scenes::LoadMeshAsset(mesh);
  const Eigen::Affine3d T = scenes::PlacementTransform(placement);
  double lowest = 1e9;
  for (const scenes::MeshPart& part : asset.parts) {
    for (const Eigen::Vector3f& p : part.positions) {
      lowest = std::min(lowest, (T * p.cast<double>()).z());
    }
  }
  return lowest;
}

// Must show: clutter ends at rest on a supporting surface with interpenetration below 5 mm.
TEST(SettleClutter, EveryCopyEndsAtRestOnASupportWithoutInterpenetration) {
  const Settled& settled = SettledOffice();
  const SettlingResult& result = settled.result;
  ASSERT_TRUE(result.at_rest) << "simulated " << result.simulated_time << " s";
  ASSERT_EQ(result.items.size(), 8u);
  for (const SettledItem& item : result.items) {
    SCOPED_TRACE("clutter[" + std::to_string(item.clutter_index) + "] #" +
                 std::to_string(item.copy) + " on " + item.support);
    EXPECT_FALSE(item.support.empty());
    EXPECT_LT(item.penetration, 0.005);
    EXPECT_LT(item.linear_speed, 0.005);
    EXPECT_LT(item.angular_speed, 0.05);
  }
}

// The resting heights agree with the supports, checked on the meshes themselves: the lowest
// vertex of a copy on the floor is within 5 mm of z = 0, of a mug on the desk within 5 mm of
// the desk top (0.74 m).
TEST(SettleClutter, LowestPointsSitOnTheFloorOrTheDeskTop) {
  const Settled& settled = SettledOffice();
  for (const SettledItem& item : settled.result.items) {
    ASSERT_TRUE(item.is_object);
    const scenes::ObjectInstance& object = settled.result.scene.objects[item.index];
    const scenes::MeshRef& mesh = settled.result.scene.classes[object.class_id - 1].mesh;
    const double lowest = LowestZ(mesh, object.placement);
    SCOPED_TRACE(object.class_name + " on " + item.support);
    if (item.support == "the floor" || item.support.find("office_room.obj") != std::string::npos) {
      EXPECT_NEAR(lowest, 0.0, 0.005);
    } else if (item.support.find("desk.obj") != std::string::npos) {
      EXPECT_NEAR(lowest, 0.74, 0.005);
    } else {
      ADD_FAILURE() << "unexpected support";
    }
  }
  // The upright mugs stay on the desk, the rest reach the floor.
  for (const SettledItem& item : settled.result.items) {
    if (item.clutter_index == 0) {
      EXPECT_THAT(item.support, HasSubstr("distractors[0] desk.obj"));
    } else {
      EXPECT_THAT(item.support, ::testing::AnyOf("the floor", HasSubstr("office_room.obj")));
    }
  }
}

TEST(SettleClutter, CopiesBecomeLandmarksOfTheResultScene) {
  const Settled& settled = SettledOffice();
  const scenes::SceneDescription& scene = settled.result.scene;
  EXPECT_TRUE(scene.clutter.empty());
  ASSERT_EQ(scene.objects.size(), settled.input.objects.size() + 8);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    EXPECT_EQ(scene.objects[i].instance_id, static_cast<int>(i) + 1);
  }
  EXPECT_EQ(scene.MakeObjectMap().landmarks.size(), scene.objects.size());
  // Tumbled cups and boots lie tilted; roll/pitch carry it.
  bool tilted = false;
  for (const SettledItem& item : settled.result.items) {
    tilted = tilted || std::abs(item.placement.roll) > 0.3 || std::abs(item.placement.pitch) > 0.3;
  }
  EXPECT_TRUE(tilted);
}

bool SameBits(const scenes::Placement& a, const scenes::Placement& b) {
  return std::memcmp(a.xyz.data(), b.xyz.data(), sizeof(double) * 3) == 0 && a.yaw == b.yaw &&
         a.pitch == b.pitch && a.roll == b.roll && a.scale == b.scale;
}

// Must show: the same seed gives identical (bitwise) poses, a different seed different ones.
TEST(SettleClutter, SameSeedGivesBitIdenticalPosesAndAnotherSeedOthers) {
  const Settled& settled = SettledOffice();
  std::mt19937_64 same(42);
  const SettlingResult again = SettleClutter(settled.input, SettlingOptions{}, same);
  ASSERT_EQ(again.items.size(), settled.result.items.size());
  for (std::size_t i = 0; i < again.items.size(); ++i) {
    EXPECT_TRUE(SameBits(again.items[i].placement, settled.result.items[i].placement)) << i;
  }
  std::mt19937_64 other(43);
  const SettlingResult different = SettleClutter(settled.input, SettlingOptions{}, other);
  for (std::size_t i = 0; i < different.items.size(); ++i) {
    EXPECT_GT((different.items[i].placement.xyz - settled.result.items[i].placement.xyz).norm(),
              1e-3)
        << i;
  }
}

TEST(SettleClutter, RejectsARegionWithNoRoomNamingTheItem) {
  scenes::SceneDescription scene = scenes::LoadScene(kOffice);
  // Centred in the top slab of a desk (top at 0.74 m): every drop pose overlaps it.
  scene.clutter.push_back(Item(scene, "mug", 1, {4.19, 3.49}, {4.21, 3.51}, 0.72, true));
  std::mt19937_64 rng(1);
  SettlingOptions options;
  options.max_drop_attempts = 5;
  EXPECT_THAT(
      [&] { SettleClutter(scene, options, rng); },
      ::testing::ThrowsMessage<InputError>(HasSubstr("clutter[0]: expected a drop region")));
}

TEST(SettlingOptions, ValidateNamesBadValues) {
  SettlingOptions options;
  options.time_step_s = 0.0;
  options.restitution = 2.0;
  EXPECT_THAT(options.Validate(), HasSubstr("SettlingOptions.time_step_s = 0"));
  EXPECT_THAT(options.Validate(), HasSubstr("SettlingOptions.restitution = 2"));
}

}  // namespace
}  // namespace semloc::sim
