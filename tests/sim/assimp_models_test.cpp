// Real-world models shipped with assimp (Debian's assimp-testmodels): they load through
// scenes::LoadMeshAsset and render as landmarks; the invalid ones are rejected cleanly.

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "scenes/mesh.h"
#include "sim/simulator.h"
#include "tests/support/test_scenes.h"

namespace semloc::sim {
namespace {

namespace fs = std::filesystem;

const fs::path kModels = "/usr/share/assimp/models";

class AssimpModelTest : public ::testing::TestWithParam<const char*> {};

TEST_P(AssimpModelTest, LoadsAndRendersAsALandmarkInFrontOfTheCamera) {
  const fs::path path = kModels / GetParam();
  if (!fs::exists(path)) GTEST_SKIP() << path << " is not installed";
  // Scale the model to 1 m and put its centre 3 m ahead at camera height.
  scenes::MeshRef ref{.path = path,
                      .up = path.extension() == ".obj" ? scenes::UpAxis::kY : scenes::UpAxis::kZ};
  const scenes::MeshAsset unit = scenes::LoadMeshAsset(ref);
  ref.scale = 1.0 / unit.bounds.sizes().maxCoeff();
  const scenes::MeshAsset scaled = scenes::LoadMeshAsset(ref);
  scenes::SceneDescription scene = testing::EmptyScene();
  const Eigen::Vector3d target(3.0, 0.0, scene.robot.camera_height_m);
  const int id =
      testing::AddLandmark(scene, "model", ref, target - scaled.bounds.center().cast<double>());

  Simulator simulator(scene);
  PanoramaCamera camera;
  const RenderedFrame frame = simulator.Render(Pose2{}, camera);
  testing::MaybeDump(frame.panorama, "assimp_" + fs::path(GetParam()).stem().string());
  long instance_pixels = 0, class_pixels = 0;
  for (size_t i = 0; i < frame.panorama.instance_id.data.size(); ++i) {
    instance_pixels += frame.panorama.instance_id.data[i] == id;
    class_pixels += frame.panorama.class_id.data[i] == 1;
  }
  EXPECT_GT(instance_pixels, 200);
  EXPECT_EQ(class_pixels, instance_pixels);
  EXPECT_NEAR(frame.annotations.landmarks[0].visible_fraction, 1.0, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Models, AssimpModelTest,
                         ::testing::Values("OBJ/spider.obj", "OBJ/WusonOBJ.obj",
                                           "glTF2/BoxTextured-glTF/BoxTextured.gltf",
                                           "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb",
                                           "PLY/cube.ply", "PLY/Wuson.ply"),
                         [](const auto& info) {
                           std::string name = fs::path(info.param).filename().string();
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

// The files of assimp's models/invalid folder (its readme.txt says what each breaks).
class AssimpInvalidModelTest : public ::testing::TestWithParam<const char*> {};

TEST_P(AssimpInvalidModelTest, IsRejectedWithInputError) {
  const fs::path path = kModels / "invalid" / GetParam();
  if (!fs::exists(path)) GTEST_SKIP() << path << " is not installed";
  EXPECT_THROW(scenes::LoadMeshAsset(scenes::MeshRef{.path = path}), InputError);
}

INSTANTIATE_TEST_SUITE_P(InvalidModels, AssimpInvalidModelTest,
                         ::testing::Values("OutOfMemory.off", "empty.3ds", "empty.ase", "empty.lwo",
                                           "empty.md5mesh", "empty.obj", "empty.off", "empty.ply",
                                           "empty.raw", "empty.smd", "empty.x", "emptyIrrMesh.xml",
                                           "malformed.obj", "malformed2.obj", "readme.txt"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace semloc::sim
