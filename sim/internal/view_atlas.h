#pragma once

// For sim/*.cpp only: the view atlas on the GPU, rebuilt per camera model: the views' layout
// and projections, the scene pass's and the landmark count pass's framebuffers, the resampling
// weights as a texture, and the images the atlas is read back into.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/panorama_camera.h"
#include "core/pinhole_camera.h"
#include "sim/internal/atlas_resampling.h"
#include "sim/internal/gl.h"
#include "sim/internal/view_layout.h"
#include "sim/renderer.h"

namespace semloc::sim::internal {

// Every GL object sized by the atlas of one camera model. Use and destroy with the owning GL
// context current.
class ViewAtlas {
 public:
  ViewAtlas() = default;
  ~ViewAtlas();
  ViewAtlas(const ViewAtlas&) = delete;
  ViewAtlas& operator=(const ViewAtlas&) = delete;

  // Builds the views of `camera` with `options` and everything sized by their atlas, unless the
  // last successful call had the same camera model (size, projection and elevations). Throws
  // InputError if the atlas exceeds 16384 px or GL's renderbuffer limit, std::runtime_error if
  // a framebuffer is incomplete or GL reports an error. Leaves texture unit 0 active.
  void Prepare(const PanoramaCamera& camera, const RendererOptions& options);
  // The same for a perspective camera mounted with R_robot_optical (MakePinholeLayout): one
  // view of the image's size, rebuilt when the intrinsics or the mount's rotation change.
  // Throws InputError if the image exceeds 16384 px or GL's renderbuffer limit.
  void Prepare(const PinholeCamera& camera, const Eigen::Matrix3d& R_robot_optical,
               const RendererOptions& options);

  // Reads every target of the whole atlas (all views at once) into images(); the scene
  // framebuffer must be bound for reading.
  void ReadBack();

  const ViewLayout& layout() const { return layout_; }
  // Per view of layout(): ProjectionOf(view, near_m).
  const std::vector<Eigen::Matrix4f>& projections() const { return projections_; }
  // Colour (RGBA8), range (R32F) and ids (RGBA16UI) at colour attachments 0, 1, 2, and depth.
  GLuint scene_framebuffer() const { return scene_framebuffer_; }
  // A stencil (8 bits) only: marks the pixels a landmark has covered.
  GLuint count_framebuffer() const { return count_framebuffer_; }
  // layout().atlas_weights as an R32UI texture of the atlas's size.
  GLuint weight_texture() const { return weight_texture_; }
  const AtlasImages& images() const { return images_; }

 private:
  // Replaces the layout and every GL object sized by it; `what` names the camera in errors.
  void Build(ViewLayout layout, const RendererOptions& options, const std::string& what);
  void Release();
  void CreateSceneFramebuffer(int width, int height);
  void CreateCountFramebuffer(int width, int height);
  void CreateWeightTexture(int width, int height);

  // The camera model of layout_, once built: a panorama or a mounted pinhole.
  std::optional<PanoramaCamera> camera_;
  std::optional<std::pair<PinholeCamera, Eigen::Matrix3d>> pinhole_;
  ViewLayout layout_;
  std::vector<Eigen::Matrix4f> projections_;
  GLuint scene_framebuffer_ = 0, count_framebuffer_ = 0;
  GLuint colour_buffer_ = 0, range_buffer_ = 0, ids_buffer_ = 0, depth_buffer_ = 0;
  GLuint stencil_buffer_ = 0;
  GLuint weight_texture_ = 0;
  AtlasImages images_;
};

}  // namespace semloc::sim::internal
