#include "tests/support/test_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "core/image_io.h"

namespace semloc::sim::testing {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string unique = name;
  if (info != nullptr) unique += std::string("_") + info->test_suite_name() + "_" + info->name();
  const fs::path folder = fs::temp_directory_path() / ("semloc_sim_test_" + unique);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

fs::path WriteBoxObj(const fs::path& folder, const std::string& name, const Eigen::Vector3d& size) {
  const fs::path path = folder / (name + ".obj");
  std::ofstream out(path);
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i) {
    out << "v " << ((i & 1) ? h.x() : -h.x()) << " " << ((i & 2) ? h.y() : -h.y()) << " "
        << ((i & 4) ? h.z() : -h.z()) << "\n";
  }
  // Faces as 1-based vertex indices, counter-clockwise seen from outside.
  out << "f 1 3 4 2\n"   // -z
      << "f 5 6 8 7\n"   // +z
      << "f 1 2 6 5\n"   // -y
      << "f 3 7 8 4\n"   // +y
      << "f 1 5 7 3\n"   // -x
      << "f 2 4 8 6\n";  // +x
  return path;
}

scenes::SceneDescription EmptyScene() {
  scenes::SceneDescription scene;
  scene.name = "sim-test";
  scene.floor_min = Eigen::Vector2d(-20, -20);
  scene.floor_max = Eigen::Vector2d(20, 20);
  scene.ceiling_height_m = 5.0;
  scene.robot.camera_height_m = 1.6;
  return scene;
}

int AddLandmark(scenes::SceneDescription& scene, const std::string& class_name,
                const scenes::MeshRef& mesh, const Eigen::Vector3d& xyz, double yaw) {
  auto it = std::find_if(scene.classes.begin(), scene.classes.end(),
                         [&](const scenes::LandmarkClass& c) { return c.name == class_name; });
  int class_id;
  if (it == scene.classes.end()) {
    scenes::LandmarkClass landmark_class;
    landmark_class.name = class_name;
    landmark_class.class_id = static_cast<int>(scene.classes.size()) + 1;
    landmark_class.mesh = mesh;
    scene.classes.push_back(landmark_class);
    class_id = landmark_class.class_id;
  } else {
    class_id = it->class_id;
  }
  scenes::ObjectInstance object;
  object.class_name = class_name;
  object.class_id = class_id;
  object.instance_id = static_cast<int>(scene.objects.size()) + 1;
  object.placement.xyz = xyz;
  object.placement.yaw = yaw;
  scene.objects.push_back(object);
  return object.instance_id;
}

void AddBox(scenes::SceneDescription& scene, const Eigen::Vector3d& size,
            const Eigen::Vector3d& xyz, const std::string& material) {
  scenes::StructureElement element;
  element.box_size = size;
  element.material = material;
  element.placement.xyz = xyz;
  scene.structure.push_back(element);
}

void MaybeDump(const Panorama& panorama, const std::string& name) {
  if (std::getenv("SEMLOC_SIM_DUMP") == nullptr) return;
  const std::string prefix = "/tmp/semloc_sim_" + name;
  WriteRgbPng(prefix + "_rgb.png", panorama.rgb);
  // Ids and range scaled so they are visible in an image viewer.
  ImageRgb8 ids(panorama.camera.width, panorama.camera.height, 3);
  ImageRgb8 range(panorama.camera.width, panorama.camera.height, 3);
  for (int v = 0; v < ids.height; ++v) {
    for (int u = 0; u < ids.width; ++u) {
      const int instance = panorama.instance_id.at(u, v);
      const int cls = panorama.class_id.at(u, v);
      ids.at(u, v, 0) = static_cast<std::uint8_t>((instance * 97) % 256);
      ids.at(u, v, 1) = static_cast<std::uint8_t>((cls * 61) % 256);
      ids.at(u, v, 2) = instance ? 255 : 0;
      const float r = panorama.range.at(u, v);
      const auto grey = static_cast<std::uint8_t>(
          std::isfinite(r) ? std::clamp(255.0 - r * 10.0, 0.0, 255.0) : 0.0);
      for (int c = 0; c < 3; ++c) range.at(u, v, c) = grey;
    }
  }
  WriteRgbPng(prefix + "_ids.png", ids);
  WriteRgbPng(prefix + "_range.png", range);
}

}  // namespace semloc::sim::testing
