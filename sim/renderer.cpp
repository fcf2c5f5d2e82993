#include "sim/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/angles.h"
#include "core/error.h"
#include "core/opencv_bridge.h"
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
  GLuint count_storage = 0;          // UnoccludedPixels' count per ObjectMap landmark.
  internal::ViewAtlas atlas;         // per panorama camera model.
  internal::ViewAtlas camera_atlas;  // per perspective camera model and mount.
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
    const Eigen::Vector3d centre(pose.x, pose.y, camera_height);
    const auto read = DrawAndReadBack(atlas, centre, pose.yaw);
    internal::ResampleAtlas(atlas.layout(), atlas.images(), camera, resample_scratch, panorama);
    stats.resample_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - read).count();
  }

  void RenderCamera(const Pose2& pose, const CameraSensor& sensor, CameraImage& image) {
    ThrowIfInvalid(sensor.Validate(), "camera");
    context.MakeCurrent();
    const Eigen::Isometry3d T_robot_camera = sensor.T_robot_camera();
    camera_atlas.Prepare(sensor.intrinsics, T_robot_camera.linear(), options);
    const Eigen::Isometry3d T_world_camera = CameraPoseInWorld(pose, sensor);
    const auto read = DrawAndReadBack(camera_atlas, T_world_camera.translation(), pose.yaw);
    // The atlas is the image upside down (GL's rows count from the bottom).
    const PinholeCamera& camera = sensor.intrinsics;
    image.camera = camera;
    image.T_world_camera = T_world_camera;
    image.rgb = ImageRgb8(camera.width, camera.height, 3);
    image.range = ImageF32(camera.width, camera.height, 1);
    image.class_id = ImageU16(camera.width, camera.height, 1);
    image.instance_id = ImageU16(camera.width, camera.height, 1);
    const internal::AtlasImages& images = camera_atlas.images();
    cv::Mat rgb = cv_bridge::AsMat(image.rgb), range = cv_bridge::AsMat(image.range);
    cv::Mat rgba;
    cv::flip(images.rgba, rgba, 0);
    cv::cvtColor(rgba, rgb, cv::COLOR_RGBA2RGB);
    cv::flip(images.range, range, 0);
    cv::Mat ids;
    cv::flip(images.ids, ids, 0);
    cv::Mat channels[4];
    cv::split(ids, channels);
    channels[0].copyTo(cv_bridge::AsMat(image.class_id));
    channels[1].copyTo(cv_bridge::AsMat(image.instance_id));
    stats.resample_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - read).count();
  }

  // Draws every view of `target` from the eye at `centre` (world frame) turned by `yaw`, and
  // reads the atlas back; fills stats but for resample_ms. Returns when the read-back ended.
  std::chrono::steady_clock::time_point DrawAndReadBack(internal::ViewAtlas& target,
                                                        const Eigen::Vector3d& centre, double yaw) {
    const auto start = std::chrono::steady_clock::now();
    stats = RenderStats{};
    stats.atlas_width = target.layout().atlas_width;
    stats.atlas_height = target.layout().atlas_height;
    const std::vector<FrameInstance> frame =
        gpu.FrameInstances(centre, options.near_m, options.cull_back_faces);

    BeginScenePass(target);
    ScenePassState state;
    const std::vector<PerspectiveView>& views = target.layout().views;
    for (size_t v = 0; v < views.size(); ++v) {
      DrawView(views[v], target.projections()[v], internal::EyeFromWorld(views[v], yaw), centre,
               frame, state);
    }
    glBindVertexArray(0);
    // Waiting here costs nothing extra (glReadPixels would wait) and separates the timings.
    glFinish();
    const auto drawn = std::chrono::steady_clock::now();
    target.ReadBack();
    internal::CheckGl("rendering");
    const auto read = std::chrono::steady_clock::now();
    using Ms = std::chrono::duration<double, std::milli>;
    stats.draw_ms = Ms(drawn - start).count();
    stats.read_back_ms = Ms(read - drawn).count();
    return read;
  }

  // Binds and clears the scene framebuffer's targets and makes the scene program current.
  void BeginScenePass(const internal::ViewAtlas& target) {
    glBindFramebuffer(GL_FRAMEBUFFER, target.scene_framebuffer());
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
    return CountLandmarks(atlas, Eigen::Vector3d(pose.x, pose.y, camera_height), pose.yaw);
  }

  std::map<int, long> UnoccludedCameraPixels(const Pose2& pose, const CameraSensor& sensor) {
    ThrowIfInvalid(sensor.Validate(), "camera");
    context.MakeCurrent();
    const Eigen::Isometry3d T_robot_camera = sensor.T_robot_camera();
    camera_atlas.Prepare(sensor.intrinsics, T_robot_camera.linear(), options);
    return CountLandmarks(camera_atlas, CameraPoseInWorld(pose, sensor).translation(), pose.yaw);
  }

  // Every landmark drawn alone into `target`'s views from `centre` turned by `yaw`, its pixels
  // counted with the atlas weights.
  std::map<int, long> CountLandmarks(const internal::ViewAtlas& target,
                                     const Eigen::Vector3d& centre, double yaw) {
    const std::vector<FrameInstance> frame =
        gpu.FrameInstances(centre, options.near_m, options.cull_back_faces);
    BeginCountPass(target);
    bool culling = false;
    std::vector<Eigen::Matrix3d> eye_from_world;
    for (size_t v = 0; v < target.layout().views.size(); ++v) {
      eye_from_world.push_back(internal::EyeFromWorld(target.layout().views[v], yaw));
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
      DrawLandmarkAlone(target, gpu.instances()[index], frame[index], eye_from_world, centre,
                        culling);
    }
    return EndCountPass();
  }

  // Zeroes the counts, binds the count framebuffer with a cleared stencil and makes the count
  // program current with the resampling weights at texture unit 1.
  void BeginCountPass(const internal::ViewAtlas& target) {
    const GLuint zero = 0;
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, count_storage);
    glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, count_storage);
    glBindFramebuffer(GL_FRAMEBUFFER, target.count_framebuffer());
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
    glBindTexture(GL_TEXTURE_2D, target.weight_texture());
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_CULL_FACE);
  }

  // The landmark alone into every view it reaches, scissored to its projected box.
  void DrawLandmarkAlone(const internal::ViewAtlas& target, const GpuInstance& landmark,
                         const FrameInstance& frame,
                         const std::vector<Eigen::Matrix3d>& eye_from_world,
                         const Eigen::Vector3d& centre, bool& culling) {
    bool matrices_set = false;
    for (size_t v = 0; v < target.layout().views.size(); ++v) {
      const PerspectiveView& view = target.layout().views[v];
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
      view_projection = target.projections()[v] * view_projection;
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

CameraImage PanoramaRenderer::RenderCamera(const Pose2& T_world_robot, const CameraSensor& sensor) {
  CameraImage image;
  impl_->RenderCamera(T_world_robot, sensor, image);
  return image;
}

std::map<int, long> PanoramaRenderer::UnoccludedCameraPixels(const Pose2& T_world_robot,
                                                             const CameraSensor& sensor) {
  return impl_->UnoccludedCameraPixels(T_world_robot, sensor);
}

const RenderStats& PanoramaRenderer::last_stats() const { return impl_->stats; }

}  // namespace semloc::sim
