#pragma once

#include <memory>
#include <string>

#include "core/annotations.h"
#include "core/camera_annotations.h"
#include "core/camera_image.h"
#include "core/object_map.h"
#include "core/panorama.h"
#include "core/panorama_camera.h"
#include "core/pose2.h"
#include "scenes/scene.h"
#include "sim/renderer.h"

namespace semloc::sim {

// Knobs of Simulator.
struct SimulatorOptions {
  RendererOptions renderer;
  // Render each landmark alone to count the pixels it would cover unoccluded, for
  // visible_fraction. Off: visible_fraction is 1 for every landmark with a visible pixel.
  bool compute_visible_fraction = true;

  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// A rendered panorama and its ground truth.
struct RenderedFrame {
  Panorama panorama;
  FrameAnnotations annotations;
};

// A rendered perspective image and its ground truth.
struct RenderedCameraFrame {
  CameraImage image;
  CameraAnnotations annotations;
};

// The scene simulator the command line and the harness drive: a World with its renderer.
// Owns one OpenGL context; use one Simulator per thread.
class Simulator {
 public:
  // Loads meshes, builds the World, creates the GL context. Throws InputError for bad scene
  // content or options, std::runtime_error for GL failures.
  explicit Simulator(const scenes::SceneDescription& scene, const SimulatorOptions& options = {});
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Renders the panorama at T_world_robot (camera at scene.robot.camera_height_m) with `camera`,
  // plus its ground truth (ComputeAnnotations). Throws InputError if `camera` is invalid.
  RenderedFrame Render(const Pose2& T_world_robot, const PanoramaCamera& camera);
  // The same into `frame`, reusing its image storage when sizes match (for frame loops).
  void RenderInto(const Pose2& T_world_robot, const PanoramaCamera& camera, RenderedFrame& frame);

  // Renders the scene's perspective camera (sensors.camera) on the robot at T_world_robot,
  // plus its ground truth (ComputeCameraAnnotations). Throws InputError if the scene has no
  // camera.
  RenderedCameraFrame RenderCamera(const Pose2& T_world_robot);
  // Whether the scene configures a perspective camera.
  bool has_camera() const;

  const ObjectMap& object_map() const;
  // Timings of the panorama part of the last Render.
  const RenderStats& last_render_stats() const;
  const World& world() const;
  double camera_height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace semloc::sim
