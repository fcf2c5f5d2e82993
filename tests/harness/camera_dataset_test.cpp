// `semloc dataset` on a scene with a perspective camera: camera/ frames, their annotations and
// the tilting laser registered into them, read back by DatasetReader.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "core/dataset.h"
#include "core/error.h"
#include "harness/dataset_job.h"
#include "scenes/scene.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;

DatasetJobSummary WriteOffice(const fs::path& out, bool camera) {
  const scenes::SceneDescription scene =
      scenes::LoadScene(fs::path(SEMLOC_SOURCE_DIR) / "scenes/office.yaml");
  DatasetJobOptions options;
  options.num_frames = 2;
  options.width = 512;
  options.height = 128;
  options.force = true;
  options.camera = camera;
  return RunDatasetJob(scene, out, options);
}

TEST(CameraDataset, WritesCameraFramesThatReadBackWithTheirLaserDepth) {
  const fs::path out = fs::temp_directory_path() / "semloc_camera_dataset";
  const DatasetJobSummary summary = WriteOffice(out, /*camera=*/true);
  EXPECT_TRUE(summary.camera);
  EXPECT_TRUE(fs::exists(out / "camera/rgb/000001.png"));
  EXPECT_TRUE(fs::exists(out / "camera/laser_depth/000001.tiff"));
  const DatasetReader reader(out);
  ASSERT_TRUE(reader.meta().camera_sensor.has_value());
  EXPECT_TRUE(reader.meta().camera_laser_depth);
  const Frame frame = reader.ReadFrame(1);
  ASSERT_TRUE(frame.camera.has_value());
  const CameraFrame& camera = *frame.camera;
  EXPECT_EQ(camera.image.Validate(), "");
  EXPECT_EQ(camera.image.rgb.width, 640);
  EXPECT_EQ(camera.annotations.landmarks.size(), reader.object_map().landmarks.size());
  // The registered laser depths lie on the rendered surfaces (the laser's noise is 5 mm).
  const ImageF32 depth = DepthFromRange(camera.image.camera, camera.image.range);
  std::vector<double> errors;
  for (size_t p = 0; p < depth.data.size(); ++p) {
    const float laser = camera.laser_depth_m.data[p];
    if (std::isfinite(laser) && std::isfinite(depth.data[p])) {
      errors.push_back(std::abs(double(laser) - depth.data[p]));
    }
  }
  ASSERT_GT(errors.size(), 5000u);
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.008);
}

TEST(CameraDataset, AMissingCameraFileIsRejectedNamingIt) {
  const fs::path out = fs::temp_directory_path() / "semloc_camera_dataset_missing";
  WriteOffice(out, /*camera=*/true);
  fs::remove(out / "camera/laser_depth/000001.tiff");
  try {
    DatasetReader reader(out);
    FAIL() << "read a dataset with a missing camera file";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("camera/laser_depth/000001.tiff"), std::string::npos)
        << error.what();
  }
}

TEST(CameraDataset, NoCameraWritesNoCameraFolder) {
  const fs::path out = fs::temp_directory_path() / "semloc_camera_dataset_off";
  const DatasetJobSummary summary = WriteOffice(out, /*camera=*/false);
  EXPECT_FALSE(summary.camera);
  EXPECT_FALSE(fs::exists(out / "camera"));
  EXPECT_FALSE(DatasetReader(out).ReadFrame(0).camera.has_value());
}

}  // namespace
}  // namespace semloc::harness
