#pragma once

// For sim/*.cpp only: the renderer's two shader programs (scene pass and landmark count pass)
// and GL error checks. Every call needs the renderer's context current.

#include "scenes/scene.h"
#include "sim/internal/gl.h"

namespace semloc::sim::internal {

// Throws std::runtime_error naming `what` if the current context has a GL error pending.
void CheckGl(const char* what);

// The scene pass: colour with the scene's lighting, range along each pixel's ray (metres), class
// and instance ids and the range's screen-space gradient, into three colour targets.
struct SceneProgram {
  GLuint program = 0;
  GLint model = -1, normal_matrix = -1, view_projection = -1;
  GLint textured = -1, diffuse = -1, emissive = -1, ids = -1;
};

// The landmark-alone pass: each covered atlas pixel adds its resampling weight to the landmark's
// slot of the counts buffer (shader storage binding 0; weights at texture unit 1).
struct CountProgram {
  GLuint program = 0;
  GLint model = -1, normal_matrix = -1, view_projection = -1, slot = -1;
};

// Both programs, compiled and linked at construction and deleted at destruction; the scene
// program is left current with the scene's lighting set (the sun's direction normalised, a
// zero direction lighting from straight above). Throws std::runtime_error (with GL's log) if a
// shader does not compile or a program does not link.
class GlPrograms {
 public:
  explicit GlPrograms(const scenes::LightingSpec& lighting);
  ~GlPrograms();
  GlPrograms(const GlPrograms&) = delete;
  GlPrograms& operator=(const GlPrograms&) = delete;

  SceneProgram scene;
  CountProgram count;
};

}  // namespace semloc::sim::internal
