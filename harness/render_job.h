#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/panorama_camera.h"
#include "core/pose2.h"

namespace semloc::harness {

// Options of RunRenderJob (`semloc render`).
struct RenderJobOptions {
  std::filesystem::path scene;
  std::vector<std::string> overrides;  // "dotted.key=VALUE" per-run scene overrides.
  // Robot pose in W; the scene's start pose (robot.start) if not given. Must lie on the floor.
  std::optional<Pose2> pose;
  // Camera overrides: size in pixels (> 0) and model; the scene's sensors.panorama otherwise.
  std::optional<int> width;
  std::optional<int> height;
  std::optional<PanoramaModel> model;
  std::filesystem::path out;  // created if missing.

  std::string Validate() const;
};

// What a render wrote.
struct RenderJobSummary {
  std::string scene_name;
  Pose2 pose;
  PanoramaCamera camera;
  double ms = 0.0;  // simulator set-up and render.
  int landmarks = 0;
  int visible_landmarks = 0;
  std::filesystem::path dir;
};

// Renders one panorama and its ground truth and writes `out`/rgb.png (8-bit RGB), range.tiff
// (float32 metres, +inf = no hit), class.png and instance.png (16-bit ids) and annotations.json,
// each through a temporary file renamed when complete. Throws InputError for a bad scene, bad
// options, a pose off the floor (naming RenderJobOptions.pose, or robot.start when no pose was
// given) or an output folder that cannot be created; std::runtime_error for GL or write errors.
RenderJobSummary RunRenderJob(const RenderJobOptions& options);

}  // namespace semloc::harness
