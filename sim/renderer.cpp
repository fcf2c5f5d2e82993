#include "sim/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/angles.h"
#include "core/error.h"
#include "sim/internal/atlas_resampling.h"
#include "sim/internal/frustum.h"
#include "sim/internal/gl.h"
#include "sim/internal/gl_context.h"
#include "sim/internal/gl_programs.h"
#include "sim/internal/gpu_world.h"
#include "sim/internal/view_atlas.h"

namespace semloc::sim {

std::string RendererOptions::Validate() const {
  std::ostringstream out;
  if (side_views != 4 && side_views != 6 && side_views != 8) {
    out << "RendererOptions.side_views = " << side_views << ": must be 4, 6 or 8\n";
  }
  if (!(resolution_scale > 0.0 && resolution_scale <= 4.0)) {
    out << "RendererOptions.resolution_scale = " << resolution_scale << ": must be in (0, 4]\n";
  }
  if (!(max_side_elevation >= kPi / 4 - 1e-12 && max_side_elevation <= DegToRad(80.0))) {
    out << "RendererOptions.max_side_elevation = " << max_side_elevation
        << ": must be in [pi/4, 80 deg] (radians)\n";
  }
  if (!(near_m > 0.0 && std::isfinite(near_m))) {
    out << "RendererOptions.near_m = " << near_m << ": must be a finite number > 0\n";
  }
  return out.str();
}

namespace {

using internal::DrawItem;
using internal::FrameInstance;
using internal::GpuInstance;
using internal::PerspectiveView;

void SetMatrixUniforms(GLint model_location, GLint normal_location, const FrameInstance& frame) {
  glUniformMatrix4fv(model_location, 1, GL_FALSE, frame.model.data());
  glUniformMatrix3fv(normal_location, 1, GL_FALSE, frame.normal_matrix.data());
}

void SetCulling(bool cull, bool& culling) {
  if (cull == culling) return;
  cull ? glEnable(GL_CULL_FACE) : glDisable(GL_CULL_FACE);
  culling = cull;
}

// GL state the scene pass tracks across its views, to skip redundant calls.
struct ScenePassState {
  bool culling = false;
  GLuint bound_texture = 0;
  std::vector<std::pair<double, size_t>> order;  // (distance, instance) of one view.
};

}  // namespace

struct PanoramaRenderer::Impl {
  const World& world;
  RendererOptions options;
  internal::GlContext context;
  internal::GlPrograms programs;
  internal::GpuWorld gpu;
  GLuint count_storage = 0;   // UnoccludedPixels' count per ObjectMap landmark.
  internal::ViewAtlas atlas;  // per camera model.
  internal::ResampleScratch resample_scratch;
  RenderStats stats;

  Impl(const World& world_in, const RendererOptions& options_in)
      : world(world_in),
        options(options_in),
        programs(world_in.lighting()),
        gpu(world_in, options_in.trilinear_filtering) {
    glGenBuffers(1, &count_storage);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, count_storage);
    glBufferData(GL_SHADER_STORAGE_BUFFER,
                 static_cast<GLsizeiptr>(std::max<size_t>(1, gpu.landmark_instances().size()) *
                                         sizeof(GLuint)),
                 nullptr, GL_DYNAMIC_READ);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, count_storage);
    glDisable(GL_DITHER);
    const auto clip_control =
        reinterpret_cast<PFNGLCLIPCONTROLPROC>(context.GetProcAddress("glClipControl"));
    if (clip_control == nullptr) {
      throw std::runtime_error("OpenGL implementation lacks glClipControl (GL 4.5)");
    }
    clip_control(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glDepthFunc(GL_GREATER);
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    internal::CheckGl("renderer set-up");
  }

  // The members' GL objects are deleted after this body, with the context current.
  ~Impl() {
    context.MakeCurrent();
    glDeleteBuffers(1, &count_storage);
  }

  void Render(const Pose2& pose, double camera_height, const PanoramaCamera& camera,
              Panorama& panorama) {
    ThrowIfInvalid(camera.Validate());
    context.MakeCurrent();
    atlas.Prepare(camera, options);
    const auto start = std::chrono::steady_clock::now();
    stats = RenderStats{};
    stats.atlas_width = atlas.layout().atlas_width;
    stats.atlas_height = atlas.layout().atlas_height;
    const Eigen::Vector3d centre(pose.x, pose.y, camera_height);
    const std::vector<FrameInstance> frame =
        gpu.FrameInstances(centre, options.near_m, options.cull_back_faces);

    BeginScenePass();
    ScenePassState state;
    const std::vector<PerspectiveView>& views = atlas.layout().views;
    for (size_t v = 0; v < views.size(); ++v) {
      DrawView(views[v], atlas.projections()[v], internal::EyeFromWorld(views[v], pose.yaw), centre,
               frame, state);
    }
    glBindVertexArray(0);
    // Waiting here costs nothing extra (glReadPixels would wait) and separates the timings.
    glFinish();
    const auto drawn = std::chrono::steady_clock::now();
    atlas.ReadBack();
    internal::CheckGl("panorama rendering");
    const auto read = std::chrono::steady_clock::now();
    internal::ResampleAtlas(atlas.layout(), atlas.images(), camera, resample_scratch, panorama);
    const auto resampled = std::chrono::steady_clock::now();
    using Ms = std::chrono::duration<double, std::milli>;
    stats.draw_ms = Ms(drawn - start).count();
    stats.read_back_ms = Ms(read - drawn).count();
    stats.resample_ms = Ms(resampled - read).count();
  }

  // Binds and clears the scene framebuffer's targets and makes the scene program current.
  void BeginScenePass() {
    glBindFramebuffer(GL_FRAMEBUFFER, atlas.scene_framebuffer());
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    const GLfloat background[4] = {options.background_rgb[0] / 255.0f,
                                   options.background_rgb[1] / 255.0f,
                                   options.background_rgb[2] / 255.0f, 1.0f};
    const GLfloat no_hit[4] = {std::numeric_limits<float>::infinity(), 0, 0, 0};
    const GLuint no_ids[4] = {0, 0, 0, 0};
    const GLfloat far_depth = 0.0f;
    glClearBufferfv(GL_COLOR, 0, background);
    glClearBufferfv(GL_COLOR, 1, no_hit);
    glClearBufferuiv(GL_COLOR, 2, no_ids);
    glClearBufferfv(GL_DEPTH, 0, &far_depth);

    glUseProgram(programs.scene.program);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_CULL_FACE);
  }

  // Every instance whose bounding sphere reaches into the view, front to back.
  void DrawView(const PerspectiveView& view, const Eigen::Matrix4f& projection,
                const Eigen::Matrix3d& R_eye_world, const Eigen::Vector3d& centre,
                const std::vector<FrameInstance>& frame, ScenePassState& state) {
    Eigen::Matrix4f view_projection = Eigen::Matrix4f::Identity();
    view_projection.block<3, 3>(0, 0) = R_eye_world.cast<float>();
    view_projection = projection * view_projection;
    glViewport(view.atlas_x, 0, view.width, view.height);
    glUniformMatrix4fv(programs.scene.view_projection, 1, GL_FALSE, view_projection.data());
    // Front to back, so early depth tests skip shading hidden fragments; instances around
    // the camera (the hall itself) last, as they are behind everything else.
    const std::vector<GpuInstance>& instances = gpu.instances();
    state.order.clear();
    for (size_t i = 0; i < instances.size(); ++i) {
      const WorldInstance& instance = *instances[i].instance;
      if (!internal::InFrustum(view, R_eye_world, centre, instance, options.near_m)) continue;
      const double distance = (instance.sphere_centre - centre).norm();
      const bool around = instance.world_box.contains(centre);
      state.order.emplace_back(around ? std::numeric_limits<double>::infinity() : distance, i);
    }
    std::sort(state.order.begin(), state.order.end());
    for (const auto& [distance, i] : state.order) {
      const GpuInstance& instance = instances[i];
      SetMatrixUniforms(programs.scene.model, programs.scene.normal_matrix, frame[i]);
      SetCulling(frame[i].cull_back_faces, state.culling);
      glUniform2ui(programs.scene.ids, static_cast<GLuint>(instance.instance->class_id),
                   static_cast<GLuint>(instance.instance->instance_id));
      for (const DrawItem& draw : instance.draws) {
        glUniform1i(programs.scene.textured, draw.texture != 0 ? 1 : 0);
        if (draw.texture != 0 && draw.texture != state.bound_texture) {
          glBindTexture(GL_TEXTURE_2D, draw.texture);
          state.bound_texture = draw.texture;
        }
        glUniform3fv(programs.scene.diffuse, 1, draw.diffuse.data());
        glUniform3fv(programs.scene.emissive, 1, draw.emissive.data());
        glBindVertexArray(draw.part->vao);
        DrawVisibleChunks(draw, view, R_eye_world, centre);
      }
    }
  }

  // The draw's chunks in the view, consecutive ones merged into one draw call.
  void DrawVisibleChunks(const DrawItem& draw, const PerspectiveView& view,
                         const Eigen::Matrix3d& R_eye_world, const Eigen::Vector3d& centre) {
    const std::vector<internal::Chunk>& chunks = draw.part->chunks;
    const bool single = chunks.size() == 1;
    const auto visible = [&](size_t c) {
      return single || internal::SphereInFrustum(view, R_eye_world, centre, draw.chunk_centres[c],
                                                 draw.chunk_radii[c], options.near_m);
    };
    size_t c = 0;
    while (c < chunks.size()) {
      if (!visible(c)) {
        ++c;
        continue;
      }
      const GLsizei first = chunks[c].first_index;
      GLsizei count = 0;
      while (c < chunks.size() && visible(c)) {
        count += chunks[c].index_count;
        ++c;
      }
      glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(first * sizeof(std::uint32_t)));
      ++stats.draw_calls;
      stats.triangles += count / 3;
    }
  }

  std::map<int, long> UnoccludedPixels(const Pose2& pose, double camera_height,
                                       const PanoramaCamera& camera) {
    ThrowIfInvalid(camera.Validate());
    context.MakeCurrent();
    atlas.Prepare(camera, options);
    const Eigen::Vector3d centre(pose.x, pose.y, camera_height);
    const std::vector<FrameInstance> frame =
        gpu.FrameInstances(centre, options.near_m, options.cull_back_faces);

    BeginCountPass();
    bool culling = false;
    std::vector<Eigen::Matrix3d> eye_from_world;
    for (size_t v = 0; v < atlas.layout().views.size(); ++v) {
      eye_from_world.push_back(internal::EyeFromWorld(atlas.layout().views[v], pose.yaw));
    }
    const std::vector<int>& landmark_instances = gpu.landmark_instances();
    for (size_t slot = 0; slot < landmark_instances.size(); ++slot) {
      const int index = landmark_instances[slot];
      if (index < 0) continue;
      // Each landmark marks its pixels with its own stencil value; values repeat only after
      // 255 landmarks, when the stencil is cleared.
      const int reference = static_cast<int>(slot % 255) + 1;
      if (reference == 1 && slot > 0) {
        glDisable(GL_SCISSOR_TEST);
        glClear(GL_STENCIL_BUFFER_BIT);
        glEnable(GL_SCISSOR_TEST);
      }
      glStencilFunc(GL_NOTEQUAL, reference, 0xFF);
      glUniform1ui(programs.count.slot, static_cast<GLuint>(slot));
      DrawLandmarkAlone(gpu.instances()[index], frame[index], eye_from_world, centre, culling);
    }
    return EndCountPass();
  }

  // Zeroes the counts, binds the count framebuffer with a cleared stencil and makes the count
  // program current with the resampling weights at texture unit 1.
  void BeginCountPass() {
    const GLuint zero = 0;
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, count_storage);
    glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, count_storage);
    glBindFramebuffer(GL_FRAMEBUFFER, atlas.count_framebuffer());
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_SCISSOR_TEST);
    glStencilMask(0xFF);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glEnable(GL_SCISSOR_TEST);
    glUseProgram(programs.count.program);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, atlas.weight_texture());
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_CULL_FACE);
  }

  // The landmark alone into every view it reaches, scissored to its projected box.
  void DrawLandmarkAlone(const GpuInstance& landmark, const FrameInstance& frame,
                         const std::vector<Eigen::Matrix3d>& eye_from_world,
                         const Eigen::Vector3d& centre, bool& culling) {
    bool matrices_set = false;
    for (size_t v = 0; v < atlas.layout().views.size(); ++v) {
      const PerspectiveView& view = atlas.layout().views[v];
      if (!internal::InFrustum(view, eye_from_world[v], centre, *landmark.instance,
                               options.near_m)) {
        continue;
      }
      const std::optional<cv::Rect> rect = internal::ProjectedRect(
          view, eye_from_world[v], centre, *landmark.instance, options.near_m);
      if (!rect) continue;
      if (!matrices_set) {
        SetMatrixUniforms(programs.count.model, programs.count.normal_matrix, frame);
        SetCulling(frame.cull_back_faces, culling);
        matrices_set = true;
      }
      Eigen::Matrix4f view_projection = Eigen::Matrix4f::Identity();
      view_projection.block<3, 3>(0, 0) = eye_from_world[v].cast<float>();
      view_projection = atlas.projections()[v] * view_projection;
      glUniformMatrix4fv(programs.count.view_projection, 1, GL_FALSE, view_projection.data());
      glViewport(view.atlas_x, 0, view.width, view.height);
      glScissor(view.atlas_x + rect->x, rect->y, rect->width, rect->height);
      for (const DrawItem& draw : landmark.draws) {
        glBindVertexArray(draw.part->vao);
        glDrawElements(GL_TRIANGLES, draw.part->index_count, GL_UNSIGNED_INT, nullptr);
      }
    }
  }

  // Restores the scene pass's state and reads the counts back, per ObjectMap landmark.
  std::map<int, long> EndCountPass() {
    glBindVertexArray(0);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glDepthMask(GL_TRUE);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    const std::vector<int>& landmark_instances = gpu.landmark_instances();
    std::vector<GLuint> counts(std::max<size_t>(1, landmark_instances.size()), 0);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0,
                       static_cast<GLsizeiptr>(counts.size() * sizeof(GLuint)), counts.data());
    internal::CheckGl("landmark pixel counting");
    std::map<int, long> result;
    const auto& landmarks = world.object_map().landmarks;
    for (size_t slot = 0; slot < landmarks.size(); ++slot) {
      result[landmarks[slot].instance_id] =
          landmark_instances[slot] < 0 ? 0 : static_cast<long>(counts[slot]);
    }
    return result;
  }
};

PanoramaRenderer::PanoramaRenderer(const World& world, const RendererOptions& options) {
  ThrowIfInvalid(options.Validate());
  impl_ = std::make_unique<Impl>(world, options);
}

PanoramaRenderer::~PanoramaRenderer() = default;

Panorama PanoramaRenderer::Render(const Pose2& T_world_robot, double camera_height,
                                  const PanoramaCamera& camera) {
  Panorama panorama;
  impl_->Render(T_world_robot, camera_height, camera, panorama);
  return panorama;
}

void PanoramaRenderer::RenderInto(const Pose2& T_world_robot, double camera_height,
                                  const PanoramaCamera& camera, Panorama& panorama) {
  impl_->Render(T_world_robot, camera_height, camera, panorama);
}

std::map<int, long> PanoramaRenderer::UnoccludedPixels(const Pose2& T_world_robot,
                                                       double camera_height,
                                                       const PanoramaCamera& camera) {
  return impl_->UnoccludedPixels(T_world_robot, camera_height, camera);
}

const RenderStats& PanoramaRenderer::last_stats() const { return impl_->stats; }

}  // namespace semloc::sim
