#pragma once

// For sim/*.cpp only: the World's meshes and textures as GL objects, and each instance's draw
// calls with their culling bounds.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <unordered_map>
#include <vector>

#include "core/image.h"
#include "scenes/mesh.h"
#include "sim/internal/gl.h"
#include "sim/world.h"

namespace semloc::sim::internal {

// A spatially coherent run of a part's triangles with its own bounding sphere, so the views
// draw only the pieces of a large mesh (the hall) they see: vertex work runs on one thread.
struct Chunk {
  GLsizei first_index = 0;
  GLsizei index_count = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // mesh frame.
  double radius = 0.0;
};

// One mesh part on the GPU: interleaved position, normal, uv (attributes 0, 1, 2) and its
// triangles' indices reordered chunk by chunk.
struct GpuPart {
  GLuint vao = 0, vertex_buffer = 0, index_buffer = 0;
  GLsizei index_count = 0;
  int material = 0;
  std::vector<Chunk> chunks;  // cover [0, index_count) in order.
};

struct GpuMesh {
  std::vector<GpuPart> parts;
  // Closed and consistently wound outwards: back faces never show from outside.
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

// Every instance of a World uploaded once: each mesh asset and each texture image only once
// however many instances share it. Construct and destroy with the owning GL context current;
// the World must outlive it.
class GpuWorld {
 public:
  // Textures sample mipmaps trilinearly if `trilinear_filtering`, else the nearest level
  // bilinearly (RendererOptions::trilinear_filtering). Throws std::runtime_error for a texture
  // over GL's size limit or a GL error.
  GpuWorld(const World& world, bool trilinear_filtering);
  ~GpuWorld();
  GpuWorld(const GpuWorld&) = delete;
  GpuWorld& operator=(const GpuWorld&) = delete;

  // In World::instances() order.
  const std::vector<GpuInstance>& instances() const { return instances_; }
  // Per ObjectMap landmark, in its order: the index into instances(), or -1 if the world has
  // no instance of it.
  const std::vector<int>& landmark_instances() const { return landmark_instances_; }

  // Camera-relative transforms of every instance for a camera at `centre` (world frame,
  // metres). Back faces are culled only if `cull_back_faces`, for closed outward meshes whose
  // box, grown by near_m, does not contain the centre.
  std::vector<FrameInstance> FrameInstances(const Eigen::Vector3d& centre, double near_m,
                                            bool cull_back_faces) const;

 private:
  GLuint TextureOf(const std::shared_ptr<const ImageRgb8>& image);
  const GpuMesh* MeshOf(const scenes::MeshAsset& asset,
                        std::unordered_map<const scenes::MeshAsset*, const GpuMesh*>& uploaded);

  bool trilinear_filtering_ = false;
  std::vector<std::unique_ptr<GpuMesh>> meshes_;
  std::unordered_map<const ImageRgb8*, GLuint> textures_;
  std::vector<GpuInstance> instances_;
  std::vector<int> landmark_instances_;
};

}  // namespace semloc::sim::internal
