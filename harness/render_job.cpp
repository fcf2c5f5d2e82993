#include "harness/render_job.h"

#include <chrono>
#include <fstream>
#include <sstream>

#include "core/angles.h"
#include "core/annotations.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/text_file.h"
#include "harness/scene_file.h"
#include "sim/simulator.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;

void CheckPoseOnFloor(const Pose2& pose, const scenes::SceneDescription& scene,
                      const std::string& key) {
  if (pose.x < scene.floor_min.x() || pose.x > scene.floor_max.x() ||
      pose.y < scene.floor_min.y() || pose.y > scene.floor_max.y()) {
    std::ostringstream expected;
    expected << "expected a position on the floor of " << scene.name << ": x in ["
             << scene.floor_min.x() << ", " << scene.floor_max.x() << "], y in ["
             << scene.floor_min.y() << ", " << scene.floor_max.y() << "]";
    std::ostringstream value;
    value << pose.x << "," << pose.y << "," << RadToDeg(pose.yaw);
    throw InputError(Problem{.key = key, .value = value.str(), .expected = expected.str()});
  }
}

// Writes through a temporary sibling and renames, so a reader never sees a half-written file.
template <typename WriteFn>
void WriteAtomically(const fs::path& path, WriteFn write) {
  const fs::path temporary = path.parent_path() / (".tmp." + path.filename().string());
  write(temporary);
  fs::rename(temporary, path);
}

}  // namespace

std::string RenderJobOptions::Validate() const {
  std::ostringstream out;
  if (width && *width <= 0) out << "RenderJobOptions.width = " << *width << ": must be > 0\n";
  if (height && *height <= 0) out << "RenderJobOptions.height = " << *height << ": must be > 0\n";
  if (pose && !(std::isfinite(pose->x) && std::isfinite(pose->y) && std::isfinite(pose->yaw))) {
    out << "RenderJobOptions.pose = " << pose->ToString() << ": must be finite\n";
  }
  return out.str();
}

RenderJobSummary RunRenderJob(const RenderJobOptions& options) {
  ThrowIfInvalid(options.Validate());
  const scenes::SceneDescription scene = LoadSceneFile(options.scene, options.overrides).scene;
  PanoramaCamera camera = scene.sensors.panorama;
  if (options.width) camera.width = *options.width;
  if (options.height) camera.height = *options.height;
  if (options.model) camera.model = *options.model;
  ThrowIfInvalid(camera.Validate());
  const Pose2 pose = options.pose ? *options.pose : scene.StartPose();
  CheckPoseOnFloor(pose, scene, options.pose ? "RenderJobOptions.pose" : "robot.start");

  const fs::path dir = options.out;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) {
    throw InputError(Problem{.key = "RenderJobOptions.out",
                             .value = dir.string(),
                             .expected = "expected a directory that can be created"});
  }

  const auto start = std::chrono::steady_clock::now();
  sim::Simulator simulator(scene);
  const sim::RenderedFrame frame = simulator.Render(pose, camera);
  RenderJobSummary summary{.scene_name = scene.name, .pose = pose, .camera = camera, .dir = dir};
  summary.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  WriteAtomically(dir / "rgb.png", [&](const fs::path& p) { WriteRgbPng(p, frame.panorama.rgb); });
  WriteAtomically(dir / "range.tiff",
                  [&](const fs::path& p) { WriteRangeTiff(p, frame.panorama.range); });
  WriteAtomically(dir / "class.png",
                  [&](const fs::path& p) { WriteU16Png(p, frame.panorama.class_id); });
  WriteAtomically(dir / "instance.png",
                  [&](const fs::path& p) { WriteU16Png(p, frame.panorama.instance_id); });
  WriteAtomically(dir / "annotations.json", [&](const fs::path& p) {
    WriteTextFile(p, AnnotationsToJson(frame.annotations));
  });

  summary.landmarks = static_cast<int>(frame.annotations.landmarks.size());
  for (const auto& l : frame.annotations.landmarks) {
    summary.visible_landmarks += l.visible_fraction > 0.0;
  }
  return summary;
}

}  // namespace semloc::harness
