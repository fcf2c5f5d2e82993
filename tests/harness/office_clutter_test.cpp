// The generated office clutter scenes of seed 002 (harness/office_clutter.h).
#include "harness/office_clutter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "core/error.h"
#include "sim/settling.h"

namespace semloc::harness {
namespace {

const scenes::SceneDescription& Office() {
  static const scenes::SceneDescription office =
      scenes::LoadScene(std::filesystem::path(SEMLOC_SOURCE_DIR) / "scenes/office.yaml");
  return office;
}

std::map<std::string, int> Counts(const scenes::SceneDescription& scene) {
  std::map<std::string, int> counts;
  for (const scenes::ObjectInstance& o : scene.objects) ++counts[o.class_name];
  return counts;
}

TEST(OfficeClutter, IsDeterministicPerSeedAndIndexAndDiffersAcrossThem) {
  const std::string a = scenes::SceneToYaml(MakeOfficeClutterScene(Office(), 3));
  EXPECT_EQ(scenes::SceneToYaml(MakeOfficeClutterScene(Office(), 3)), a);
  EXPECT_NE(scenes::SceneToYaml(MakeOfficeClutterScene(Office(), 4)), a);
  OfficeClutterOptions other;
  other.seed = 2;
  EXPECT_NE(scenes::SceneToYaml(MakeOfficeClutterScene(Office(), 3, other)), a);
}

TEST(OfficeClutter, PlacesWallAndDoorObjectsWhereTheyBelongAndKeepsTheFurniture) {
  for (int index = 0; index < 10; ++index) {
    const scenes::SceneDescription scene = MakeOfficeClutterScene(Office(), index);
    const std::map<std::string, int> counts = Counts(scene);
    EXPECT_EQ(counts.at("bookshelf"), 3);
    EXPECT_EQ(counts.at("door_handle"), 1);
    EXPECT_GE(counts.at("clock"), 1);
    EXPECT_LE(counts.at("clock"), 2);
    for (const scenes::ObjectInstance& o : scene.objects) {
      if (o.class_name == "clock") {
        EXPECT_GE(o.placement.xyz.z(), 1.55);
        EXPECT_LE(o.placement.xyz.z(), 1.95);
      }
      if (o.class_name == "monitor") {
        EXPECT_EQ(o.placement.xyz.z(), 0.74);
      }
    }
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      EXPECT_EQ(scene.objects[i].instance_id, static_cast<int>(i) + 1);
    }
  }
}

TEST(OfficeClutter, MugsAndCupsSettleOnTheDesksAndBootsOnTheFloor) {
  const scenes::SceneDescription scene = MakeOfficeClutterScene(Office(), 1);
  ASSERT_FALSE(scene.clutter.empty());
  std::mt19937_64 rng(1);
  const sim::SettlingResult settled = sim::SettleClutter(scene, sim::SettlingOptions{}, rng);
  EXPECT_TRUE(settled.at_rest);
  int on_desks = 0, on_floor = 0;
  for (const sim::SettledItem& item : settled.items) {
    const scenes::ClutterItem& dropped = scene.clutter[item.clutter_index];
    const std::string& name = dropped.class_name;
    // Boots (and the boxes dropped by them) may tip over, so what each copy rests on is
    // checked, not its origin's height.
    if (name == "ski_boot" || dropped.drop_z_m < 0.5) {
      EXPECT_EQ(item.support, "the floor");
      ++on_floor;
    } else {
      // Mugs, cups and the look-alikes rest on a desk top (0.74 m), or on each other.
      EXPECT_THAT(item.support, ::testing::AnyOf(::testing::HasSubstr("desk.obj"),
                                                 ::testing::HasSubstr("clutter[")))
          << (name.empty() ? dropped.mesh->path.filename().string() : name);
      EXPECT_GT(item.placement.xyz.z(), 0.70);
      ++on_desks;
    }
  }
  EXPECT_GT(on_desks, 0);
  EXPECT_EQ(on_desks + on_floor, static_cast<int>(scene.clutter.size()));
}

TEST(OfficeClutter, AddsBowlsBottlesAndBoxesAsDistractors) {
  std::map<std::string, int> meshes;
  for (int index = 0; index < 6; ++index) {
    for (const scenes::ClutterItem& item : MakeOfficeClutterScene(Office(), index).clutter) {
      if (item.mesh) ++meshes[item.mesh->path.filename().string()];
    }
  }
  EXPECT_GT(meshes["bowl.obj"], 0);
  EXPECT_GT(meshes["bottle.obj"], 0);
  EXPECT_GT(meshes["small_box.obj"], 0);
  EXPECT_GT(meshes["mug.obj"] + meshes["cup.obj"], 0);  // the look-alikes.
}

TEST(OfficeClutter, RefusesBadOptionsAndIndices) {
  OfficeClutterOptions options;
  options.monitor_probability = 2.0;
  options.max_clocks = 0;
  EXPECT_THAT([&] { MakeOfficeClutterScene(Office(), 0, options); },
              ::testing::ThrowsMessage<InputError>(::testing::AllOf(
                  ::testing::HasSubstr("OfficeClutterOptions.monitor_probability = 2"),
                  ::testing::HasSubstr("OfficeClutterOptions.max_clocks = 0"))));
  EXPECT_THROW(MakeOfficeClutterScene(Office(), -1), InputError);
}

}  // namespace
}  // namespace semloc::harness
