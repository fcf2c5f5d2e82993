#include "sim/internal/gl_programs.h"

#include <Eigen/Core>
#include <sstream>
#include <stdexcept>
#include <string>

namespace semloc::sim::internal {
namespace {

// Both programs share this vertex stage; `invariant` keeps the rasterised coverage of a mesh
// identical between the full pass and the landmark-alone pass.
constexpr const char* kVertexShader = R"(#version 430 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
uniform mat4 u_model;            // mesh frame -> world axes, origin at the camera centre.
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;  // world axes at the camera centre -> clip space.
out vec3 v_offset;               // from the camera centre, metres.
out vec3 v_normal;
out vec2 v_uv;
invariant gl_Position;
void main() {
  vec4 offset = u_model * vec4(a_position, 1.0);
  v_offset = offset.xyz;
  v_normal = u_normal_matrix * a_normal;
  v_uv = a_uv;
  gl_Position = u_view_projection * offset;
}
)";

constexpr const char* kSceneFragmentShader = R"(#version 430 core
in vec3 v_offset;
in vec3 v_normal;
in vec2 v_uv;
layout(binding = 0) uniform sampler2D u_texture;
uniform bool u_textured;
uniform vec3 u_diffuse;
uniform vec3 u_emissive;
uniform uvec2 u_ids;           // class id, instance id.
uniform vec3 u_towards_sun;    // unit, world frame.
uniform float u_sun_intensity;
uniform float u_ambient;
layout(location = 0) out vec4 o_colour;
layout(location = 1) out float o_range;
// Class id, instance id, and the range's change per pixel along x and y as two halves: the
// resampling moves each nearest sample to its panorama ray's exact position with them.
layout(location = 2) out uvec4 o_ids;
void main() {
  vec3 normal = normalize(v_normal);
  if (!gl_FrontFacing) normal = -normal;  // open meshes are lit from whichever side is seen.
  vec3 base = u_diffuse;
  // Mesh uvs have (0, 0) at the texture's bottom-left; texture rows were uploaded top first.
  if (u_textured) base *= texture(u_texture, vec2(v_uv.x, 1.0 - v_uv.y)).rgb;
  float light = u_ambient + u_sun_intensity * max(dot(normal, u_towards_sun), 0.0);
  o_colour = vec4(min(base * light + u_emissive, vec3(1.0)), 1.0);
  float range = length(v_offset);
  o_range = range;
  uint gradient = packHalf2x16(clamp(vec2(dFdx(range), dFdy(range)), -1000.0, 1000.0));
  o_ids = uvec4(u_ids, gradient & 0xFFFFu, gradient >> 16);
}
)";

// Landmark-alone pass: each covered atlas pixel adds the number of panorama pixels that take
// their nearest sample from it. The stencil test (before the shader, so each pixel counts
// once per landmark) rejects pixels the landmark already covered.
constexpr const char* kCountFragmentShader = R"(#version 430 core
layout(early_fragment_tests) in;
layout(std430, binding = 0) buffer Counts { uint counts[]; };
layout(binding = 1) uniform usampler2D u_weights;
uniform uint u_slot;
void main() {
  uint weight = texelFetch(u_weights, ivec2(gl_FragCoord.xy), 0).r;
  if (weight != 0u) atomicAdd(counts[u_slot], weight);
}
)";

GLuint CompileShader(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("renderer shader does not compile: ") + log);
  }
  return shader;
}

GLuint LinkProgram(const char* vertex_source, const char* fragment_source) {
  const GLuint vertex = CompileShader(GL_VERTEX_SHADER, vertex_source);
  const GLuint fragment = CompileShader(GL_FRAGMENT_SHADER, fragment_source);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetProgramInfoLog(program, sizeof(log), nullptr, log);
    glDeleteProgram(program);
    throw std::runtime_error(std::string("renderer program does not link: ") + log);
  }
  return program;
}

// The scene program's lighting uniforms; leaves the program current.
void SetLighting(GLuint program, const scenes::LightingSpec& lighting) {
  glUseProgram(program);
  Eigen::Vector3d towards_sun = -lighting.sun_direction;
  towards_sun = towards_sun.norm() > 0 ? towards_sun.normalized() : Eigen::Vector3d::UnitZ();
  glUniform3f(glGetUniformLocation(program, "u_towards_sun"), static_cast<float>(towards_sun.x()),
              static_cast<float>(towards_sun.y()), static_cast<float>(towards_sun.z()));
  glUniform1f(glGetUniformLocation(program, "u_sun_intensity"),
              static_cast<float>(lighting.sun_intensity));
  glUniform1f(glGetUniformLocation(program, "u_ambient"), static_cast<float>(lighting.ambient));
}

}  // namespace

void CheckGl(const char* what) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    std::ostringstream message;
    message << "OpenGL error 0x" << std::hex << error << " during " << what;
    throw std::runtime_error(message.str());
  }
}

GlPrograms::GlPrograms(const scenes::LightingSpec& lighting) {
  scene.program = LinkProgram(kVertexShader, kSceneFragmentShader);
  count.program = LinkProgram(kVertexShader, kCountFragmentShader);
  scene.model = glGetUniformLocation(scene.program, "u_model");
  scene.normal_matrix = glGetUniformLocation(scene.program, "u_normal_matrix");
  scene.view_projection = glGetUniformLocation(scene.program, "u_view_projection");
  scene.textured = glGetUniformLocation(scene.program, "u_textured");
  scene.diffuse = glGetUniformLocation(scene.program, "u_diffuse");
  scene.emissive = glGetUniformLocation(scene.program, "u_emissive");
  scene.ids = glGetUniformLocation(scene.program, "u_ids");
  count.model = glGetUniformLocation(count.program, "u_model");
  count.normal_matrix = glGetUniformLocation(count.program, "u_normal_matrix");
  count.view_projection = glGetUniformLocation(count.program, "u_view_projection");
  count.slot = glGetUniformLocation(count.program, "u_slot");
  SetLighting(scene.program, lighting);
}

GlPrograms::~GlPrograms() {
  glDeleteProgram(scene.program);
  glDeleteProgram(count.program);
}

}  // namespace semloc::sim::internal
