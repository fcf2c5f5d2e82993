#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "core/camera_image.h"
#include "core/panorama.h"
#include "core/panorama_camera.h"
#include "core/pose2.h"
#include "sim/world.h"

namespace semloc::sim {

// Knobs of PanoramaRenderer. The defaults were chosen with bench/render_bench.cpp on a 2-core
// machine: the fastest setting whose ids are exact and whose ranges stay within a millimetre
// on surfaces (tests/sim).
struct RendererOptions {
  // Perspective views around the horizon: 4, 6 or 8. More views are narrower, so they need
  // fewer pixels in all (less stretch at their edges) but draw more triangles twice.
  int side_views = 8;
  // Side views reach up (down) to this elevation (radians, in [pi/4, 80 deg]); a camera that
  // sees beyond it gets an extra view looking straight up (down). Taller side views cost fewer
  // triangles than an extra view; at 60 deg the two balance for a hall's ceiling.
  double max_side_elevation = 1.0471975511965976;  // 60 deg.
  // View pixels per panorama pixel at each side view's centre (in x and in y), in (0, 4]; the
  // perspective makes view pixels finer towards the views' edges. Below 1 the colour image
  // gets softer and silhouettes in range and ids coarser; ranges on surfaces stay exact.
  double resolution_scale = 0.9;
  double near_m = 0.05;  // nearest distance drawn, metres; > 0.
  // Blend between mipmap levels (GL_LINEAR_MIPMAP_LINEAR). Off, textures sample the nearest
  // level bilinearly: llvmpipe shades textured halls markedly faster, at the price of visible
  // steps in sharpness where the level changes on receding floors.
  bool trilinear_filtering = false;
  // Skip back faces of instances whose mesh is closed and consistently wound outwards, when
  // the camera is outside them (never changes what is visible).
  bool cull_back_faces = true;
  std::array<std::uint8_t, 3> background_rgb = {0, 0, 0};  // where nothing is hit.

  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// Where the time of the last PanoramaRenderer::Render went (wall clock, milliseconds).
struct RenderStats {
  double draw_ms = 0.0;       // issuing the views' draws and waiting for them to finish.
  double read_back_ms = 0.0;  // glReadPixels of colour, range and ids for the whole atlas.
  double resample_ms = 0.0;   // cv::remap of the atlas into the panorama.
  int draw_calls = 0;
  long triangles = 0;                     // submitted after frustum culling, summed over views.
  int atlas_width = 0, atlas_height = 0;  // pixels of all views together.
};

// Renders 360-degree panoramas of a World with OSMesa (llvmpipe): colour with the scene's
// lighting, range in metres along each pixel's ray (+inf where nothing is hit), and exact
// class and instance ids, drawn in one multi-target pass into perspective views around the
// camera centre and resampled into the PanoramaCamera (bilinear for colour, nearest for range
// and ids).
//
// The camera frame is the robot frame R at (x, y, camera_height) turned by the pose's yaw, so
// column u looks at bearing pi - 2 pi (u + 0.5) / width of R.
//
// Range is the length of the eye-space position of the nearest view sample, moved to the
// panorama pixel's own ray with the range's screen-space gradient: exact on surfaces, off
// only on silhouettes where the nearest sample lies across an edge (about 1 % of a hall's
// pixels). Ids and range of a pixel always come from the same sample.
//
// The first Render for a camera model builds its views and resampling tables (a few tenths of
// a second); later ones with the same camera reuse them (only the last camera's are kept). Creating
// a renderer sets LP_NUM_THREADS=2 in the process environment if it is unset (llvmpipe's rasteriser
// threads; see sim/internal/gl_context.h).
//
// Owns one OpenGL context; all calls must come from one thread at a time (the context is made
// current on the calling thread). The World must outlive the renderer.
class PanoramaRenderer {
 public:
  // Uploads every mesh and texture once. Throws InputError for invalid options and
  // std::runtime_error if the GL context or GL resources cannot be created.
  explicit PanoramaRenderer(const World& world, const RendererOptions& options = {});
  ~PanoramaRenderer();
  PanoramaRenderer(const PanoramaRenderer&) = delete;
  PanoramaRenderer& operator=(const PanoramaRenderer&) = delete;

  // The panorama seen from T_world_robot with the camera `camera_height` metres above the
  // floor. Throws InputError if `camera` is invalid. Deterministic: the same arguments give
  // byte-identical images.
  Panorama Render(const Pose2& T_world_robot, double camera_height, const PanoramaCamera& camera);
  // Render into `panorama`, reusing its images when they already have the camera's size: saves
  // allocating and page-faulting ~11 MB per 2048 x 512 frame in loops over many frames.
  void RenderInto(const Pose2& T_world_robot, double camera_height, const PanoramaCamera& camera,
                  Panorama& panorama);

  // For each landmark (instance id -> pixels): how many panorama pixels it would cover from
  // this pose if nothing occluded it, counted through the same resampling as Render's
  // instance image. Landmarks covering nothing are listed with 0.
  std::map<int, long> UnoccludedPixels(const Pose2& T_world_robot, double camera_height,
                                       const PanoramaCamera& camera);

  // The perspective image `sensor` sees on the robot at T_world_robot (the panoramas' lighting,
  // range and id conventions; every pixel drawn directly, no resampling, so range is exact at
  // each pixel centre). Throws InputError if the sensor is invalid. Deterministic.
  CameraImage RenderCamera(const Pose2& T_world_robot, const CameraSensor& sensor);
  // UnoccludedPixels for the perspective image: per landmark, the image pixels it would cover
  // with nothing in front.
  std::map<int, long> UnoccludedCameraPixels(const Pose2& T_world_robot,
                                             const CameraSensor& sensor);

  // Timings of the last Render or RenderCamera (zeros before the first).
  const RenderStats& last_stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace semloc::sim
