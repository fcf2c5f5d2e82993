#include "sim/world.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "core/error.h"
#include "core/image_io.h"
#include "tests/support/test_scenes.h"

namespace semloc::sim {
namespace {

using testing::AddBox;
using testing::AddLandmark;
using testing::EmptyScene;
using ::testing::HasSubstr;
using testing::TempDir;
using testing::WriteBoxObj;

// A textured quad OBJ with its material and texture file `wall.png` in `folder`.
std::filesystem::path WriteTexturedQuad(const std::filesystem::path& folder) {
  WriteRgbPng(folder / "wall.png", ImageRgb8(4, 4, 3, 200));
  std::ofstream(folder / "quad.mtl") << "newmtl wall\nKd 1 1 1\nmap_Kd wall.png\n";
  std::ofstream(folder / "quad.obj") << "mtllib quad.mtl\n"
                                        "v 0 -1 0\nv 0 1 0\nv 0 1 2\nv 0 -1 2\n"
                                        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                        "usemtl wall\nf 1/1 2/2 3/3 4/4\n";
  return folder / "quad.obj";
}

TEST(World, GivesLandmarksTheirIdsAndEverythingElseZero) {
  scenes::SceneDescription scene = EmptyScene();
  const auto cube = WriteBoxObj(TempDir("ids"), "cube", Eigen::Vector3d::Ones());
  AddBox(scene, Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(0, 5, 0.5));
  AddLandmark(scene, "a", {.path = cube}, Eigen::Vector3d(3, 0, 1));
  AddLandmark(scene, "b", {.path = cube}, Eigen::Vector3d(-3, 0, 1));
  scenes::Distractor distractor;
  distractor.mesh.path = cube;
  scene.distractors.push_back(distractor);
  const World world(scene);
  ASSERT_EQ(world.instances().size(), 4u);
  EXPECT_EQ(world.instances()[0].kind, InstanceKind::kStructure);
  EXPECT_EQ(world.instances()[0].instance_id, 0);
  EXPECT_EQ(world.instances()[1].class_id, 1);
  EXPECT_EQ(world.instances()[1].instance_id, 1);
  EXPECT_EQ(world.instances()[2].class_id, 2);
  EXPECT_EQ(world.instances()[2].instance_id, 2);
  EXPECT_EQ(world.instances()[3].kind, InstanceKind::kDistractor);
  EXPECT_EQ(world.instances()[3].class_id, 0);
  // Both landmarks share one loaded mesh.
  EXPECT_EQ(world.instances()[1].asset, world.instances()[2].asset);
  EXPECT_EQ(world.LandmarkIndex(2), 2);
  EXPECT_EQ(world.object_map().landmarks.size(), 2u);
}

TEST(World, BoundingSphereHoldsThePlacedMesh) {
  scenes::SceneDescription scene = EmptyScene();
  const auto box = WriteBoxObj(TempDir("sphere"), "box", Eigen::Vector3d(2, 1, 0.5));
  AddLandmark(scene, "box", {.path = box}, Eigen::Vector3d(3, 4, 1), 0.7);
  scene.objects[0].placement.scale = 1.5;
  const World world(scene);
  const WorldInstance& instance = world.instances()[0];
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p =
        instance.T_world_mesh *
        instance.asset->bounds.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner))
            .cast<double>();
    EXPECT_LE((p - instance.sphere_centre).norm(), instance.sphere_radius + 1e-9);
    EXPECT_TRUE(instance.world_box.exteriorDistance(p) < 1e-9);
  }
  EXPECT_NEAR(instance.sphere_radius, 1.5 * 0.5 * std::sqrt(4 + 1 + 0.25), 1e-6);
}

TEST(World, ColourJitterIsSeededAndBounded) {
  scenes::Variation variation{.color_jitter = 0.2, .seed = 42};
  const Eigen::Vector3f a = ColourScaleOf(variation);
  EXPECT_EQ(a, ColourScaleOf(variation));
  EXPECT_TRUE((a.array() >= 0.8f).all() && (a.array() <= 1.2f).all());
  variation.seed = 43;
  EXPECT_NE(a, ColourScaleOf(variation));
  EXPECT_EQ(ColourScaleOf(scenes::Variation{}), Eigen::Vector3f::Ones());
}

TEST(World, TextureVariantNamesTheFileBesideTheTexture) {
  EXPECT_EQ(TextureVariantPath("/a/b/wall.png", 2), std::filesystem::path("/a/b/wall_v2.png"));
}

TEST(World, MissingTextureVariantIsAnErrorNamingTheFile) {
  const auto folder = TempDir("variant_missing");
  scenes::SceneDescription scene = EmptyScene();
  AddLandmark(scene, "quad", {.path = WriteTexturedQuad(folder)}, Eigen::Vector3d(2, 0, 0));
  scene.objects[0].variation.texture_variant = 3;
  scene.objects[0].source = {.file = "scene.yaml", .line = 7};
  try {
    World world(scene);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("wall_v3.png"));
    EXPECT_THAT(error.what(), HasSubstr("scene.yaml:7"));
  }
}

TEST(World, TextureVariantReplacesTheTexture) {
  const auto folder = TempDir("variant_present");
  const auto quad = WriteTexturedQuad(folder);
  WriteRgbPng(folder / "wall_v1.png", ImageRgb8(4, 4, 3, 10));
  scenes::SceneDescription scene = EmptyScene();
  AddLandmark(scene, "quad", {.path = quad}, Eigen::Vector3d(2, 0, 0));
  AddLandmark(scene, "quad", {.path = quad}, Eigen::Vector3d(2, 3, 0));
  scene.objects[1].variation.texture_variant = 1;
  const World world(scene);
  const auto& materials = world.instances()[0].asset->materials;
  const auto textured = std::find_if(materials.begin(), materials.end(),
                                     [](const auto& m) { return !m.texture_path.empty(); });
  ASSERT_NE(textured, materials.end());
  const size_t m = textured - materials.begin();
  EXPECT_EQ(world.instances()[0].texture_overrides[m], nullptr);
  ASSERT_NE(world.instances()[1].texture_overrides[m], nullptr);
  EXPECT_EQ(world.instances()[1].texture_overrides[m]->data[0], 10);
}

TEST(World, ReportsAnUnloadableMeshWithTheSceneEntry) {
  scenes::SceneDescription scene = EmptyScene();
  AddLandmark(scene, "ghost", {.path = "/nonexistent/ghost.obj"}, Eigen::Vector3d(2, 0, 0));
  scene.classes[0].source = {.file = "scene.yaml", .line = 3};
  try {
    World world(scene);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("scene.yaml:3"));
    EXPECT_THAT(error.what(), HasSubstr("ghost.obj"));
  }
}

}  // namespace
}  // namespace semloc::sim
