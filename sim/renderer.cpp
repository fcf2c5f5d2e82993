#include "sim/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "core/angles.h"
#include "core/error.h"
#include "core/internal/opencv.h"
#include "sim/internal/gl.h"
#include "sim/internal/gl_context.h"
#include "sim/internal/view_layout.h"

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

using internal::PerspectiveView;
using internal::ViewLayout;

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

void CheckGl(const char* what) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    std::ostringstream message;
    message << "OpenGL error 0x" << std::hex << error << " during " << what;
    throw std::runtime_error(message.str());
  }
}

// True if the mesh is closed and consistently oriented with outward normals: after welding
// equal positions, every directed edge appears exactly once and its reverse exactly once, and
// the enclosed signed volume is positive. Only then do back faces never show from outside.
bool IsClosedOutwards(const scenes::MeshAsset& asset) {
  std::unordered_map<std::uint64_t, std::uint32_t> weld;  // quantised position -> vertex id.
  const float extent = std::max(asset.bounds.sizes().maxCoeff(), 1e-6f);
  const float quantum = extent * 1e-6f;
  auto id_of = [&](const Eigen::Vector3f& p) {
    const Eigen::Vector3f offset = (p - asset.bounds.min()) / quantum;
    const auto q = [](float value) { return static_cast<std::uint64_t>(std::llround(value)); };
    const std::uint64_t key =
        (q(offset.x()) * 2097152ull + q(offset.y())) * 2097152ull + q(offset.z());
    const auto [it, inserted] = weld.emplace(key, static_cast<std::uint32_t>(weld.size()));
    return it->second;
  };
  std::unordered_map<std::uint64_t, int> edges;  // directed (a, b) -> count.
  double volume = 0.0;
  for (const scenes::MeshPart& part : asset.parts) {
    for (size_t t = 0; t + 2 < part.indices.size(); t += 3) {
      const Eigen::Vector3f& a = part.positions[part.indices[t]];
      const Eigen::Vector3f& b = part.positions[part.indices[t + 1]];
      const Eigen::Vector3f& c = part.positions[part.indices[t + 2]];
      const std::uint32_t ids[3] = {id_of(a), id_of(b), id_of(c)};
      if (ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2]) continue;  // degenerate.
      for (int e = 0; e < 3; ++e) {
        const std::uint64_t key = (std::uint64_t{ids[e]} << 32) | ids[(e + 1) % 3];
        if (++edges[key] > 1) return false;
      }
      volume += a.cast<double>().dot(b.cast<double>().cross(c.cast<double>()));
    }
  }
  if (edges.empty()) return false;
  for (const auto& [key, count] : edges) {
    const std::uint64_t reverse = (key << 32) | (key >> 32);
    if (edges.find(reverse) == edges.end()) return false;
  }
  return volume > 0.0;
}

// A spatially coherent run of a part's triangles with its own bounding sphere, so the views
// draw only the pieces of a large mesh (the hall) they see: vertex work runs on one thread.
struct Chunk {
  GLsizei first_index = 0;
  GLsizei index_count = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // mesh frame.
  double radius = 0.0;
};

// Triangles per chunk: small enough that a view skips most of a hall, large enough that draw
// calls stay few.
constexpr size_t kChunkTriangles = 1024;

// Splits the part's triangles at the median centroid along the widest axis until each piece
// has at most kChunkTriangles, and returns the pieces with the indices reordered to match.
std::vector<Chunk> ChunkTriangles(const scenes::MeshPart& part,
                                  std::vector<std::uint32_t>& reordered) {
  const size_t n = part.indices.size() / 3;
  std::vector<std::uint32_t> triangles(n);
  std::vector<Eigen::Vector3f> centroids(n);
  for (size_t t = 0; t < n; ++t) {
    triangles[t] = static_cast<std::uint32_t>(t);
    centroids[t] = (part.positions[part.indices[3 * t]] + part.positions[part.indices[3 * t + 1]] +
                    part.positions[part.indices[3 * t + 2]]) /
                   3.0f;
  }
  std::vector<Chunk> chunks;
  reordered.clear();
  reordered.reserve(part.indices.size());
  std::vector<std::pair<size_t, size_t>> pending = {{0, n}};
  while (!pending.empty()) {
    const auto [begin, end] = pending.back();
    pending.pop_back();
    if (end - begin > kChunkTriangles) {
      Eigen::AlignedBox3f box;
      for (size_t t = begin; t < end; ++t) box.extend(centroids[triangles[t]]);
      int axis = 0;
      box.sizes().maxCoeff(&axis);
      const size_t middle = begin + (end - begin) / 2;
      std::nth_element(triangles.begin() + begin, triangles.begin() + middle,
                       triangles.begin() + end, [&](std::uint32_t a, std::uint32_t b) {
                         return centroids[a][axis] < centroids[b][axis] ||
                                (centroids[a][axis] == centroids[b][axis] && a < b);
                       });
      pending.emplace_back(middle, end);
      pending.emplace_back(begin, middle);
      continue;
    }
    Chunk chunk;
    chunk.first_index = static_cast<GLsizei>(reordered.size());
    Eigen::AlignedBox3d box;
    for (size_t t = begin; t < end; ++t) {
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t index = part.indices[3 * triangles[t] + k];
        reordered.push_back(index);
        box.extend(part.positions[index].cast<double>());
      }
    }
    chunk.index_count = static_cast<GLsizei>(reordered.size()) - chunk.first_index;
    chunk.centre = box.center();
    for (size_t i = chunk.first_index; i < reordered.size(); ++i) {
      chunk.radius = std::max(chunk.radius,
                              (part.positions[reordered[i]].cast<double>() - chunk.centre).norm());
    }
    chunks.push_back(chunk);
  }
  return chunks;
}

struct GpuPart {
  GLuint vao = 0, vertex_buffer = 0, index_buffer = 0;
  GLsizei index_count = 0;
  int material = 0;
  std::vector<Chunk> chunks;  // cover [0, index_count) in order.
};

struct GpuMesh {
  std::vector<GpuPart> parts;
  bool closed_outwards = false;
};

// One draw call of an instance: a part with its material resolved for that instance.
struct DrawItem {
  const GpuPart* part = nullptr;
  // The part's chunks' bounding spheres in the world frame (the world is static).
  std::vector<Eigen::Vector3d> chunk_centres;
  std::vector<double> chunk_radii;
  GLuint texture = 0;  // 0 = untextured.
  Eigen::Vector3f diffuse = Eigen::Vector3f::Ones();
  Eigen::Vector3f emissive = Eigen::Vector3f::Zero();
};

struct GpuInstance {
  const WorldInstance* instance = nullptr;
  const GpuMesh* mesh = nullptr;
  std::vector<DrawItem> draws;
};

// Per-frame state of one instance relative to the camera centre.
struct FrameInstance {
  Eigen::Matrix4f model;          // mesh -> world axes at the camera centre.
  Eigen::Matrix3f normal_matrix;  // linear part of the placement.
  bool cull_back_faces = false;
};

// IEEE half to float, for the range gradients (finite: the shader clamps them to +-1000);
// subnormal halves (below 6.1e-5 m per pixel) read as 0.
inline float HalfToFloat(std::uint16_t half) {
  const std::uint32_t sign = static_cast<std::uint32_t>(half & 0x8000u) << 16;
  const std::uint32_t magnitude = half & 0x7FFFu;
  const std::uint32_t bits =
      magnitude < 0x0400u ? sign : sign | ((magnitude << 13) + 0x38000000u);  // rebias 15->127.
  float value;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

bool SameCamera(const PanoramaCamera& a, const PanoramaCamera& b) {
  return a.width == b.width && a.height == b.height && a.model == b.model &&
         a.min_elevation == b.min_elevation && a.max_elevation == b.max_elevation;
}

// Reversed-z perspective with an infinite far plane (depth = near / distance along the view
// axis, cleared to 0, test GREATER): float depth then resolves millimetres at any range.
Eigen::Matrix4f ProjectionOf(const PerspectiveView& view, double near_m) {
  const double l = view.left(), r = view.right(), b = view.bottom(), t = view.top();
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = 2.0 / (r - l);
  projection(0, 2) = (r + l) / (r - l);
  projection(1, 1) = 2.0 / (t - b);
  projection(1, 2) = (t + b) / (t - b);
  projection(2, 3) = near_m;
  projection(3, 2) = -1.0;
  return projection.cast<float>();
}

}  // namespace

struct PanoramaRenderer::Impl {
  const World& world;
  RendererOptions options;
  internal::GlContext context;

  GLuint scene_program = 0, count_program = 0;
  struct {
    GLint model, normal_matrix, view_projection, textured, diffuse, emissive, ids;
  } scene_uniforms{};
  struct {
    GLint model, normal_matrix, view_projection, slot;
  } count_uniforms{};

  std::vector<std::unique_ptr<GpuMesh>> meshes;
  std::unordered_map<const ImageRgb8*, GLuint> textures;
  std::vector<GpuInstance> instances;
  std::vector<int> landmark_instances;  // indices into `instances`, in ObjectMap order.

  // Per camera model: the view layout and everything sized by its atlas.
  std::optional<PanoramaCamera> layout_camera;
  ViewLayout layout;
  std::vector<Eigen::Matrix4f> projections;  // per view.
  GLuint scene_framebuffer = 0, count_framebuffer = 0;
  GLuint colour_buffer = 0, range_buffer = 0, ids_buffer = 0, depth_buffer = 0, stencil_buffer = 0;
  GLuint weight_texture = 0;
  GLuint count_storage = 0;
  cv::Mat atlas_rgba, atlas_range, atlas_ids, panorama_rgba, panorama_ids;
  RenderStats stats;

  Impl(const World& world_in, const RendererOptions& options_in)
      : world(world_in), options(options_in) {
    scene_program = LinkProgram(kVertexShader, kSceneFragmentShader);
    count_program = LinkProgram(kVertexShader, kCountFragmentShader);
    scene_uniforms = {glGetUniformLocation(scene_program, "u_model"),
                      glGetUniformLocation(scene_program, "u_normal_matrix"),
                      glGetUniformLocation(scene_program, "u_view_projection"),
                      glGetUniformLocation(scene_program, "u_textured"),
                      glGetUniformLocation(scene_program, "u_diffuse"),
                      glGetUniformLocation(scene_program, "u_emissive"),
                      glGetUniformLocation(scene_program, "u_ids")};
    count_uniforms = {glGetUniformLocation(count_program, "u_model"),
                      glGetUniformLocation(count_program, "u_normal_matrix"),
                      glGetUniformLocation(count_program, "u_view_projection"),
                      glGetUniformLocation(count_program, "u_slot")};
    glUseProgram(scene_program);
    const scenes::LightingSpec& lighting = world.lighting();
    Eigen::Vector3d towards_sun = -lighting.sun_direction;
    towards_sun = towards_sun.norm() > 0 ? towards_sun.normalized() : Eigen::Vector3d::UnitZ();
    glUniform3f(glGetUniformLocation(scene_program, "u_towards_sun"),
                static_cast<float>(towards_sun.x()), static_cast<float>(towards_sun.y()),
                static_cast<float>(towards_sun.z()));
    glUniform1f(glGetUniformLocation(scene_program, "u_sun_intensity"),
                static_cast<float>(lighting.sun_intensity));
    glUniform1f(glGetUniformLocation(scene_program, "u_ambient"),
                static_cast<float>(lighting.ambient));
    UploadWorld();
    glGenBuffers(1, &count_storage);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, count_storage);
    glBufferData(
        GL_SHADER_STORAGE_BUFFER,
        static_cast<GLsizeiptr>(std::max<size_t>(1, landmark_instances.size()) * sizeof(GLuint)),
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
    CheckGl("renderer set-up");
  }

  ~Impl() {
    context.MakeCurrent();
    DeleteAtlasResources();
    for (const auto& mesh : meshes) {
      for (const GpuPart& part : mesh->parts) {
        glDeleteVertexArrays(1, &part.vao);
        glDeleteBuffers(1, &part.vertex_buffer);
        glDeleteBuffers(1, &part.index_buffer);
      }
    }
    for (const auto& [image, texture] : textures) glDeleteTextures(1, &texture);
    glDeleteBuffers(1, &count_storage);
    glDeleteProgram(scene_program);
    glDeleteProgram(count_program);
  }

  GLuint TextureOf(const std::shared_ptr<const ImageRgb8>& image) {
    if (!image || image->empty()) return 0;
    if (auto it = textures.find(image.get()); it != textures.end()) return it->second;
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (image->width > max_size || image->height > max_size) {
      throw std::runtime_error("texture of " + std::to_string(image->width) + " x " +
                               std::to_string(image->height) + " px exceeds GL's limit of " +
                               std::to_string(max_size));
    }
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image->width, image->height, 0, GL_RGB,
                 GL_UNSIGNED_BYTE, image->data.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(
        GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
        options.trilinear_filtering ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    textures[image.get()] = texture;
    return texture;
  }

  const GpuMesh* MeshOf(const scenes::MeshAsset& asset,
                        std::unordered_map<const scenes::MeshAsset*, const GpuMesh*>& uploaded) {
    if (auto it = uploaded.find(&asset); it != uploaded.end()) return it->second;
    auto mesh = std::make_unique<GpuMesh>();
    mesh->closed_outwards = IsClosedOutwards(asset);
    for (const scenes::MeshPart& part : asset.parts) {
      if (part.indices.empty()) continue;
      std::vector<float> vertices;
      vertices.reserve(part.positions.size() * 8);
      for (size_t i = 0; i < part.positions.size(); ++i) {
        const Eigen::Vector3f& p = part.positions[i];
        const Eigen::Vector3f n =
            i < part.normals.size() ? part.normals[i] : Eigen::Vector3f::UnitZ();
        const Eigen::Vector2f uv = i < part.uvs.size() ? part.uvs[i] : Eigen::Vector2f::Zero();
        vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), uv.x(), uv.y()});
      }
      GpuPart gpu;
      gpu.material = part.material;
      gpu.index_count = static_cast<GLsizei>(part.indices.size());
      std::vector<std::uint32_t> indices;
      gpu.chunks = ChunkTriangles(part, indices);
      glGenVertexArrays(1, &gpu.vao);
      glBindVertexArray(gpu.vao);
      glGenBuffers(1, &gpu.vertex_buffer);
      glBindBuffer(GL_ARRAY_BUFFER, gpu.vertex_buffer);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                   vertices.data(), GL_STATIC_DRAW);
      glGenBuffers(1, &gpu.index_buffer);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.index_buffer);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                   static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                   GL_STATIC_DRAW);
      const GLsizei stride = 8 * sizeof(float);
      glEnableVertexAttribArray(0);
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<const void*>(3 * sizeof(float)));
      glEnableVertexAttribArray(2);
      glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<const void*>(6 * sizeof(float)));
      glBindVertexArray(0);
      mesh->parts.push_back(gpu);
    }
    const GpuMesh* result = mesh.get();
    meshes.push_back(std::move(mesh));
    uploaded[&asset] = result;
    return result;
  }

  void UploadWorld() {
    std::unordered_map<const scenes::MeshAsset*, const GpuMesh*> uploaded;
    instances.reserve(world.instances().size());
    for (const WorldInstance& instance : world.instances()) {
      GpuInstance gpu;
      gpu.instance = &instance;
      gpu.mesh = MeshOf(*instance.asset, uploaded);
      const auto& materials = instance.asset->materials;
      for (const GpuPart& part : gpu.mesh->parts) {
        DrawItem draw;
        draw.part = &part;
        const double scale = instance.T_world_mesh.linear().col(0).norm();  // uniform.
        for (const Chunk& chunk : part.chunks) {
          draw.chunk_centres.push_back(instance.T_world_mesh * chunk.centre);
          draw.chunk_radii.push_back(chunk.radius * scale);
        }
        if (part.material >= 0 && part.material < static_cast<int>(materials.size())) {
          const scenes::Material& material = materials[part.material];
          const auto& override_texture =
              part.material < static_cast<int>(instance.texture_overrides.size())
                  ? instance.texture_overrides[part.material]
                  : nullptr;
          draw.texture = TextureOf(override_texture ? override_texture : material.diffuse_texture);
          draw.diffuse = material.diffuse_rgb.cwiseProduct(instance.colour_scale);
          draw.emissive = material.emissive_rgb;
        }
        gpu.draws.push_back(draw);
      }
      instances.push_back(std::move(gpu));
    }
    for (const Landmark& landmark : world.object_map().landmarks) {
      const int index = world.LandmarkIndex(landmark.instance_id);
      landmark_instances.push_back(index);
    }
    CheckGl("mesh upload");
  }

  void DeleteAtlasResources() {
    const GLuint renderbuffers[] = {colour_buffer, range_buffer, ids_buffer, depth_buffer,
                                    stencil_buffer};
    for (GLuint buffer : renderbuffers) {
      if (buffer != 0) glDeleteRenderbuffers(1, &buffer);
    }
    if (scene_framebuffer != 0) glDeleteFramebuffers(1, &scene_framebuffer);
    if (count_framebuffer != 0) glDeleteFramebuffers(1, &count_framebuffer);
    if (weight_texture != 0) glDeleteTextures(1, &weight_texture);
    colour_buffer = range_buffer = ids_buffer = depth_buffer = stencil_buffer = 0;
    scene_framebuffer = count_framebuffer = weight_texture = 0;
  }

  static GLuint Renderbuffer(GLenum format, int width, int height) {
    GLuint buffer = 0;
    glGenRenderbuffers(1, &buffer);
    glBindRenderbuffer(GL_RENDERBUFFER, buffer);
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    return buffer;
  }

  static void CheckFramebuffer(const char* what) {
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      std::ostringstream message;
      message << what << " framebuffer incomplete (status 0x" << std::hex << status << ")";
      throw std::runtime_error(message.str());
    }
  }

  void PrepareLayout(const PanoramaCamera& camera) {
    if (layout_camera && SameCamera(*layout_camera, camera)) return;
    internal::ViewLayoutOptions view_options;
    view_options.side_views = options.side_views;
    view_options.resolution_scale = options.resolution_scale;
    view_options.max_side_elevation = options.max_side_elevation;
    try {
      layout = internal::MakeViewLayout(camera, view_options);
    } catch (const std::invalid_argument& error) {
      throw InputError(error.what());
    }
    projections.clear();
    for (const PerspectiveView& view : layout.views) {
      projections.push_back(ProjectionOf(view, options.near_m));
    }
    DeleteAtlasResources();
    const int width = layout.atlas_width, height = layout.atlas_height;
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (width > max_size || height > max_size) {
      throw InputError("panorama of " + std::to_string(camera.width) + " x " +
                       std::to_string(camera.height) + " px needs a " + std::to_string(width) +
                       " x " + std::to_string(height) + " px view atlas, over GL's limit of " +
                       std::to_string(max_size));
    }
    colour_buffer = Renderbuffer(GL_RGBA8, width, height);
    range_buffer = Renderbuffer(GL_R32F, width, height);
    ids_buffer = Renderbuffer(GL_RGBA16UI, width, height);
    depth_buffer = Renderbuffer(GL_DEPTH_COMPONENT32F, width, height);
    glGenFramebuffers(1, &scene_framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, scene_framebuffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_buffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, range_buffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_RENDERBUFFER, ids_buffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_buffer);
    const GLenum draw_buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1,
                                   GL_COLOR_ATTACHMENT2};
    glDrawBuffers(3, draw_buffers);
    CheckFramebuffer("scene");

    stencil_buffer = Renderbuffer(GL_STENCIL_INDEX8, width, height);
    glGenFramebuffers(1, &count_framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, count_framebuffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              stencil_buffer);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    CheckFramebuffer("landmark count");

    glGenTextures(1, &weight_texture);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, weight_texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32UI, width, height, 0, GL_RED_INTEGER, GL_UNSIGNED_INT,
                 layout.atlas_weights.data());
    glActiveTexture(GL_TEXTURE0);

    atlas_rgba.create(height, width, CV_8UC4);
    atlas_range.create(height, width, CV_32FC1);
    atlas_ids.create(height, width, CV_16UC4);
    CheckGl("atlas set-up");
    layout_camera = camera;
  }

  // Camera-relative transforms of every instance for one pose.
  std::vector<FrameInstance> FrameInstances(const Eigen::Vector3d& centre) const {
    std::vector<FrameInstance> frame(instances.size());
    for (size_t i = 0; i < instances.size(); ++i) {
      const WorldInstance& instance = *instances[i].instance;
      Eigen::Matrix4d model = instance.T_world_mesh.matrix();
      model.block<3, 1>(0, 3) -= centre;  // subtract in double: metres stay exact far away.
      frame[i].model = model.cast<float>();
      frame[i].normal_matrix = instance.T_world_mesh.linear().cast<float>();
      Eigen::AlignedBox3d box = instance.world_box;
      box.min().array() -= options.near_m;
      box.max().array() += options.near_m;
      frame[i].cull_back_faces =
          options.cull_back_faces && instances[i].mesh->closed_outwards && !box.contains(centre);
    }
    return frame;
  }

  // Rotation from world axes to the eye frame of `view` for a camera turned by `yaw`.
  static Eigen::Matrix3d EyeFromWorld(const PerspectiveView& view, double yaw) {
    return view.R_eye_camera *
           Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix().transpose();
  }

  // Whether the instance's bounding sphere reaches into the view's frustum.
  bool InFrustum(const PerspectiveView& view, const Eigen::Matrix3d& R_eye_world,
                 const Eigen::Vector3d& centre, const WorldInstance& instance) const {
    return SphereInFrustum(view, R_eye_world, centre, instance.sphere_centre,
                           instance.sphere_radius);
  }

  bool SphereInFrustum(const PerspectiveView& view, const Eigen::Matrix3d& R_eye_world,
                       const Eigen::Vector3d& centre, const Eigen::Vector3d& sphere_centre,
                       double radius) const {
    const Eigen::Vector3d c = R_eye_world * (sphere_centre - centre);
    if (-c.z() < options.near_m - radius) return false;
    // Side planes through the eye; inward normals (unnormalised) and signed distances.
    const Eigen::Vector3d normals[4] = {{1.0, 0.0, view.left()},
                                        {-1.0, 0.0, -view.right()},
                                        {0.0, 1.0, view.bottom()},
                                        {0.0, -1.0, -view.top()}};
    for (const Eigen::Vector3d& n : normals) {
      if (n.dot(c) < -radius * n.norm()) return false;
    }
    return true;
  }

  void SetMatrixUniforms(GLint model_location, GLint normal_location, const FrameInstance& frame) {
    glUniformMatrix4fv(model_location, 1, GL_FALSE, frame.model.data());
    glUniformMatrix3fv(normal_location, 1, GL_FALSE, frame.normal_matrix.data());
  }

  void SetCulling(bool cull, bool& culling) {
    if (cull == culling) return;
    cull ? glEnable(GL_CULL_FACE) : glDisable(GL_CULL_FACE);
    culling = cull;
  }

  void Render(const Pose2& pose, double camera_height, const PanoramaCamera& camera,
              Panorama& panorama) {
    ThrowIfInvalid(camera.Validate());
    context.MakeCurrent();
    PrepareLayout(camera);
    const auto start = std::chrono::steady_clock::now();
    stats = RenderStats{};
    stats.atlas_width = layout.atlas_width;
    stats.atlas_height = layout.atlas_height;
    const Eigen::Vector3d centre(pose.x, pose.y, camera_height);
    const std::vector<FrameInstance> frame = FrameInstances(centre);

    glBindFramebuffer(GL_FRAMEBUFFER, scene_framebuffer);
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

    glUseProgram(scene_program);
    glActiveTexture(GL_TEXTURE0);
    bool culling = false;
    glDisable(GL_CULL_FACE);
    GLuint bound_texture = 0;
    std::vector<std::pair<double, size_t>> order;
    for (size_t v = 0; v < layout.views.size(); ++v) {
      const PerspectiveView& view = layout.views[v];
      const Eigen::Matrix3d R_eye_world = EyeFromWorld(view, pose.yaw);
      Eigen::Matrix4f view_projection = Eigen::Matrix4f::Identity();
      view_projection.block<3, 3>(0, 0) = R_eye_world.cast<float>();
      view_projection = projections[v] * view_projection;
      glViewport(view.atlas_x, 0, view.width, view.height);
      glUniformMatrix4fv(scene_uniforms.view_projection, 1, GL_FALSE, view_projection.data());
      // Front to back, so early depth tests skip shading hidden fragments; instances around
      // the camera (the hall itself) last, as they are behind everything else.
      order.clear();
      for (size_t i = 0; i < instances.size(); ++i) {
        const WorldInstance& instance = *instances[i].instance;
        if (!InFrustum(view, R_eye_world, centre, instance)) continue;
        const double distance = (instance.sphere_centre - centre).norm();
        const bool around = instance.world_box.contains(centre);
        order.emplace_back(around ? std::numeric_limits<double>::infinity() : distance, i);
      }
      std::sort(order.begin(), order.end());
      for (const auto& [distance, i] : order) {
        const GpuInstance& gpu = instances[i];
        SetMatrixUniforms(scene_uniforms.model, scene_uniforms.normal_matrix, frame[i]);
        SetCulling(frame[i].cull_back_faces, culling);
        glUniform2ui(scene_uniforms.ids, static_cast<GLuint>(gpu.instance->class_id),
                     static_cast<GLuint>(gpu.instance->instance_id));
        for (const DrawItem& draw : gpu.draws) {
          glUniform1i(scene_uniforms.textured, draw.texture != 0 ? 1 : 0);
          if (draw.texture != 0 && draw.texture != bound_texture) {
            glBindTexture(GL_TEXTURE_2D, draw.texture);
            bound_texture = draw.texture;
          }
          glUniform3fv(scene_uniforms.diffuse, 1, draw.diffuse.data());
          glUniform3fv(scene_uniforms.emissive, 1, draw.emissive.data());
          glBindVertexArray(draw.part->vao);
          // Visible chunks, consecutive ones merged into one draw call.
          const std::vector<Chunk>& chunks = draw.part->chunks;
          const bool single = chunks.size() == 1;
          size_t c = 0;
          while (c < chunks.size()) {
            if (!single && !SphereInFrustum(view, R_eye_world, centre, draw.chunk_centres[c],
                                            draw.chunk_radii[c])) {
              ++c;
              continue;
            }
            const GLsizei first = chunks[c].first_index;
            GLsizei count = 0;
            while (c < chunks.size() &&
                   (single || SphereInFrustum(view, R_eye_world, centre, draw.chunk_centres[c],
                                              draw.chunk_radii[c]))) {
              count += chunks[c].index_count;
              ++c;
            }
            glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT,
                           reinterpret_cast<const void*>(first * sizeof(std::uint32_t)));
            ++stats.draw_calls;
            stats.triangles += count / 3;
          }
        }
      }
    }
    glBindVertexArray(0);
    // Waiting here costs nothing extra (glReadPixels would wait) and separates the timings.
    glFinish();
    const auto drawn = std::chrono::steady_clock::now();
    ReadBack();
    CheckGl("panorama rendering");
    const auto read = std::chrono::steady_clock::now();
    Resample(camera, panorama);
    const auto resampled = std::chrono::steady_clock::now();
    using Ms = std::chrono::duration<double, std::milli>;
    stats.draw_ms = Ms(drawn - start).count();
    stats.read_back_ms = Ms(read - drawn).count();
    stats.resample_ms = Ms(resampled - read).count();
  }

  // Reads every target of the whole atlas (all views at once).
  void ReadBack() {
    const int width = layout.atlas_width, height = layout.atlas_height;
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, atlas_rgba.data);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, width, height, GL_RED, GL_FLOAT, atlas_range.data);
    glReadBuffer(GL_COLOR_ATTACHMENT2);
    glReadPixels(0, 0, width, height, GL_RGBA_INTEGER, GL_UNSIGNED_SHORT, atlas_ids.data);
  }

  // Every pixel of `panorama` is written; its images are reallocated only if their size differs.
  void Resample(const PanoramaCamera& camera, Panorama& panorama) {
    panorama.camera = camera;
    auto fit = [&](auto& image, int channels) {
      if (image.width != camera.width || image.height != camera.height ||
          image.channels != channels ||
          image.data.size() != static_cast<size_t>(camera.width) * camera.height * channels) {
        image = std::decay_t<decltype(image)>(camera.width, camera.height, channels);
      }
    };
    fit(panorama.rgb, 3);
    fit(panorama.range, 1);
    fit(panorama.class_id, 1);
    fit(panorama.instance_id, 1);
    cv::remap(atlas_rgba, panorama_rgba, layout.bilinear_xy, layout.bilinear_fraction,
              cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::Mat rgb = semloc::internal::AsMat(panorama.rgb);
    cv::cvtColor(panorama_rgba, rgb, cv::COLOR_RGBA2RGB);
    cv::Mat range = semloc::internal::AsMat(panorama.range);
    cv::remap(atlas_range, range, layout.nearest_xy, cv::Mat(), cv::INTER_NEAREST);
    cv::remap(atlas_ids, panorama_ids, layout.nearest_xy, cv::Mat(), cv::INTER_NEAREST);
    // Split the ids, and move each range sample from its atlas pixel centre to the panorama
    // pixel's own ray with the range's gradient (first order): exact to well under a
    // millimetre on surfaces, whatever the views' resolution.
    const int width = camera.width;
    cv::parallel_for_(cv::Range(0, camera.height), [&](const cv::Range& rows) {
      for (int v = rows.start; v < rows.end; ++v) {
        const auto* ids = panorama_ids.ptr<cv::Vec4w>(v);
        const auto* offsets = layout.nearest_offset.ptr<cv::Vec2f>(v);
        const size_t row = static_cast<size_t>(v) * width;
        float* ranges = panorama.range.data.data() + row;
        std::uint16_t* classes = panorama.class_id.data.data() + row;
        std::uint16_t* instances = panorama.instance_id.data.data() + row;
        for (int u = 0; u < width; ++u) {
          classes[u] = ids[u][0];
          instances[u] = ids[u][1];
          ranges[u] +=
              offsets[u][0] * HalfToFloat(ids[u][2]) + offsets[u][1] * HalfToFloat(ids[u][3]);
        }
      }
    });
  }

  // Pixel rectangle of the view the instance's box projects into (conservative), or nullopt
  // if it is empty. The whole view if the box reaches behind the near plane.
  std::optional<cv::Rect> ProjectedRect(const PerspectiveView& view,
                                        const Eigen::Matrix3d& R_eye_world,
                                        const Eigen::Vector3d& centre,
                                        const WorldInstance& instance) const {
    double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
    double max_x = -min_x, max_y = -min_x;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d eye =
          R_eye_world *
          (instance.world_box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)) -
           centre);
      if (-eye.z() < options.near_m) return cv::Rect(0, 0, view.width, view.height);
      const double x = view.cx + view.focal_x_px * eye.x() / -eye.z();
      const double y = view.cy + view.focal_y_px * eye.y() / -eye.z();
      min_x = std::min(min_x, x);
      max_x = std::max(max_x, x);
      min_y = std::min(min_y, y);
      max_y = std::max(max_y, y);
    }
    const int x0 = std::max(0, static_cast<int>(std::floor(min_x)) - 1);
    const int y0 = std::max(0, static_cast<int>(std::floor(min_y)) - 1);
    const int x1 = std::min(view.width, static_cast<int>(std::ceil(max_x)) + 1);
    const int y1 = std::min(view.height, static_cast<int>(std::ceil(max_y)) + 1);
    if (x1 <= x0 || y1 <= y0) return std::nullopt;
    return cv::Rect(x0, y0, x1 - x0, y1 - y0);
  }

  std::map<int, long> UnoccludedPixels(const Pose2& pose, double camera_height,
                                       const PanoramaCamera& camera) {
    ThrowIfInvalid(camera.Validate());
    context.MakeCurrent();
    PrepareLayout(camera);
    const Eigen::Vector3d centre(pose.x, pose.y, camera_height);
    const std::vector<FrameInstance> frame = FrameInstances(centre);

    const GLuint zero = 0;
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, count_storage);
    glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, count_storage);
    glBindFramebuffer(GL_FRAMEBUFFER, count_framebuffer);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_SCISSOR_TEST);
    glStencilMask(0xFF);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glEnable(GL_SCISSOR_TEST);
    glUseProgram(count_program);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, weight_texture);
    glActiveTexture(GL_TEXTURE0);
    bool culling = false;
    glDisable(GL_CULL_FACE);

    std::vector<Eigen::Matrix3d> eye_from_world;
    for (size_t v = 0; v < layout.views.size(); ++v) {
      eye_from_world.push_back(EyeFromWorld(layout.views[v], pose.yaw));
    }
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
      glUniform1ui(count_uniforms.slot, static_cast<GLuint>(slot));
      const GpuInstance& gpu = instances[index];
      bool matrices_set = false;
      for (size_t v = 0; v < layout.views.size(); ++v) {
        const PerspectiveView& view = layout.views[v];
        if (!InFrustum(view, eye_from_world[v], centre, *gpu.instance)) continue;
        const std::optional<cv::Rect> rect =
            ProjectedRect(view, eye_from_world[v], centre, *gpu.instance);
        if (!rect) continue;
        if (!matrices_set) {
          SetMatrixUniforms(count_uniforms.model, count_uniforms.normal_matrix, frame[index]);
          SetCulling(frame[index].cull_back_faces, culling);
          matrices_set = true;
        }
        Eigen::Matrix4f view_projection = Eigen::Matrix4f::Identity();
        view_projection.block<3, 3>(0, 0) = eye_from_world[v].cast<float>();
        view_projection = projections[v] * view_projection;
        glUniformMatrix4fv(count_uniforms.view_projection, 1, GL_FALSE, view_projection.data());
        glViewport(view.atlas_x, 0, view.width, view.height);
        glScissor(view.atlas_x + rect->x, rect->y, rect->width, rect->height);
        for (const DrawItem& draw : gpu.draws) {
          glBindVertexArray(draw.part->vao);
          glDrawElements(GL_TRIANGLES, draw.part->index_count, GL_UNSIGNED_INT, nullptr);
        }
      }
    }
    glBindVertexArray(0);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glDepthMask(GL_TRUE);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<GLuint> counts(std::max<size_t>(1, landmark_instances.size()), 0);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0,
                       static_cast<GLsizeiptr>(counts.size() * sizeof(GLuint)), counts.data());
    CheckGl("landmark pixel counting");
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
