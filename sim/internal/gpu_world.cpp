#include "sim/internal/gpu_world.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/internal/gl_programs.h"

namespace semloc::sim::internal {
namespace {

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

}  // namespace

GpuWorld::GpuWorld(const World& world, bool trilinear_filtering)
    : trilinear_filtering_(trilinear_filtering) {
  std::unordered_map<const scenes::MeshAsset*, const GpuMesh*> uploaded;
  instances_.reserve(world.instances().size());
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
    instances_.push_back(std::move(gpu));
  }
  for (const Landmark& landmark : world.object_map().landmarks) {
    const int index = world.LandmarkIndex(landmark.instance_id);
    landmark_instances_.push_back(index);
  }
  CheckGl("mesh upload");
}

GpuWorld::~GpuWorld() {
  for (const auto& mesh : meshes_) {
    for (const GpuPart& part : mesh->parts) {
      glDeleteVertexArrays(1, &part.vao);
      glDeleteBuffers(1, &part.vertex_buffer);
      glDeleteBuffers(1, &part.index_buffer);
    }
  }
  for (const auto& [image, texture] : textures_) glDeleteTextures(1, &texture);
}

GLuint GpuWorld::TextureOf(const std::shared_ptr<const ImageRgb8>& image) {
  if (!image || image->empty()) return 0;
  if (auto it = textures_.find(image.get()); it != textures_.end()) return it->second;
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
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image->width, image->height, 0, GL_RGB, GL_UNSIGNED_BYTE,
               image->data.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                  trilinear_filtering_ ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  textures_[image.get()] = texture;
  return texture;
}

const GpuMesh* GpuWorld::MeshOf(
    const scenes::MeshAsset& asset,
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
  meshes_.push_back(std::move(mesh));
  uploaded[&asset] = result;
  return result;
}

std::vector<FrameInstance> GpuWorld::FrameInstances(const Eigen::Vector3d& centre, double near_m,
                                                    bool cull_back_faces) const {
  std::vector<FrameInstance> frame(instances_.size());
  for (size_t i = 0; i < instances_.size(); ++i) {
    const WorldInstance& instance = *instances_[i].instance;
    Eigen::Matrix4d model = instance.T_world_mesh.matrix();
    model.block<3, 1>(0, 3) -= centre;  // subtract in double: metres stay exact far away.
    frame[i].model = model.cast<float>();
    frame[i].normal_matrix = instance.T_world_mesh.linear().cast<float>();
    Eigen::AlignedBox3d box = instance.world_box;
    box.min().array() -= near_m;
    box.max().array() += near_m;
    frame[i].cull_back_faces =
        cull_back_faces && instances_[i].mesh->closed_outwards && !box.contains(centre);
  }
  return frame;
}

}  // namespace semloc::sim::internal
