#include "sim/internal/view_atlas.h"

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/error.h"
#include "sim/internal/frustum.h"
#include "sim/internal/gl_programs.h"

namespace semloc::sim::internal {
namespace {

bool SameCamera(const PanoramaCamera& a, const PanoramaCamera& b) {
  return a.width == b.width && a.height == b.height && a.model == b.model &&
         a.min_elevation == b.min_elevation && a.max_elevation == b.max_elevation;
}

bool SamePinhole(const PinholeCamera& a, const PinholeCamera& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy &&
         a.cx == b.cx && a.cy == b.cy;
}

ViewLayout LayoutOf(const PanoramaCamera& camera, const RendererOptions& options) {
  ViewLayoutOptions view_options;
  view_options.side_views = options.side_views;
  view_options.resolution_scale = options.resolution_scale;
  view_options.max_side_elevation = options.max_side_elevation;
  try {
    return MakeViewLayout(camera, view_options);
  } catch (const std::invalid_argument& error) {
    throw InputError(error.what());
  }
}

GLuint Renderbuffer(GLenum format, int width, int height) {
  GLuint buffer = 0;
  glGenRenderbuffers(1, &buffer);
  glBindRenderbuffer(GL_RENDERBUFFER, buffer);
  glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  return buffer;
}

void CheckFramebuffer(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    std::ostringstream message;
    message << what << " framebuffer incomplete (status 0x" << std::hex << status << ")";
    throw std::runtime_error(message.str());
  }
}

}  // namespace

ViewAtlas::~ViewAtlas() { Release(); }

void ViewAtlas::Prepare(const PanoramaCamera& camera, const RendererOptions& options) {
  if (camera_ && SameCamera(*camera_, camera)) return;
  Build(LayoutOf(camera, options), options,
        "panorama of " + std::to_string(camera.width) + " x " + std::to_string(camera.height) +
            " px");
  camera_ = camera;
}

void ViewAtlas::Prepare(const PinholeCamera& camera, const Eigen::Matrix3d& R_robot_optical,
                        const RendererOptions& options) {
  if (pinhole_ && SamePinhole(pinhole_->first, camera) && pinhole_->second == R_robot_optical) {
    return;
  }
  if (camera.width > 16384 || camera.height > 16384) {
    throw InputError("camera image of " + std::to_string(camera.width) + " x " +
                     std::to_string(camera.height) + " px: more than 16384 px a side");
  }
  Build(MakePinholeLayout(camera, R_robot_optical), options,
        "camera image of " + std::to_string(camera.width) + " x " + std::to_string(camera.height) +
            " px");
  pinhole_ = std::make_pair(camera, R_robot_optical);
}

void ViewAtlas::Build(ViewLayout layout, const RendererOptions& options, const std::string& what) {
  camera_.reset();  // until every object below exists.
  pinhole_.reset();
  layout_ = std::move(layout);
  projections_.clear();
  for (const PerspectiveView& view : layout_.views) {
    projections_.push_back(ProjectionOf(view, options.near_m));
  }
  Release();
  const int width = layout_.atlas_width, height = layout_.atlas_height;
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width > max_size || height > max_size) {
    throw InputError(what + " needs a " + std::to_string(width) + " x " + std::to_string(height) +
                     " px view atlas, over GL's limit of " + std::to_string(max_size));
  }
  CreateSceneFramebuffer(width, height);
  CreateCountFramebuffer(width, height);
  CreateWeightTexture(width, height);
  images_.rgba.create(height, width, CV_8UC4);
  images_.range.create(height, width, CV_32FC1);
  images_.ids.create(height, width, CV_16UC4);
  CheckGl("atlas set-up");
}

void ViewAtlas::ReadBack() {
  const int width = layout_.atlas_width, height = layout_.atlas_height;
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, images_.rgba.data);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, width, height, GL_RED, GL_FLOAT, images_.range.data);
  glReadBuffer(GL_COLOR_ATTACHMENT2);
  glReadPixels(0, 0, width, height, GL_RGBA_INTEGER, GL_UNSIGNED_SHORT, images_.ids.data);
}

void ViewAtlas::Release() {
  const GLuint renderbuffers[] = {colour_buffer_, range_buffer_, ids_buffer_, depth_buffer_,
                                  stencil_buffer_};
  for (GLuint buffer : renderbuffers) {
    if (buffer != 0) glDeleteRenderbuffers(1, &buffer);
  }
  if (scene_framebuffer_ != 0) glDeleteFramebuffers(1, &scene_framebuffer_);
  if (count_framebuffer_ != 0) glDeleteFramebuffers(1, &count_framebuffer_);
  if (weight_texture_ != 0) glDeleteTextures(1, &weight_texture_);
  colour_buffer_ = range_buffer_ = ids_buffer_ = depth_buffer_ = stencil_buffer_ = 0;
  scene_framebuffer_ = count_framebuffer_ = weight_texture_ = 0;
}

void ViewAtlas::CreateSceneFramebuffer(int width, int height) {
  colour_buffer_ = Renderbuffer(GL_RGBA8, width, height);
  range_buffer_ = Renderbuffer(GL_R32F, width, height);
  ids_buffer_ = Renderbuffer(GL_RGBA16UI, width, height);
  depth_buffer_ = Renderbuffer(GL_DEPTH_COMPONENT32F, width, height);
  glGenFramebuffers(1, &scene_framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, scene_framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_buffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, range_buffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_RENDERBUFFER, ids_buffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_buffer_);
  const GLenum draw_buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glDrawBuffers(3, draw_buffers);
  CheckFramebuffer("scene");
}

void ViewAtlas::CreateCountFramebuffer(int width, int height) {
  stencil_buffer_ = Renderbuffer(GL_STENCIL_INDEX8, width, height);
  glGenFramebuffers(1, &count_framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, count_framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            stencil_buffer_);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  CheckFramebuffer("landmark count");
}

void ViewAtlas::CreateWeightTexture(int width, int height) {
  glGenTextures(1, &weight_texture_);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, weight_texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R32UI, width, height, 0, GL_RED_INTEGER, GL_UNSIGNED_INT,
               layout_.atlas_weights.data());
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace semloc::sim::internal
