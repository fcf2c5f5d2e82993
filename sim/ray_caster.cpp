#include "sim/ray_caster.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cassert>
#include <stdexcept>
#include <string>

namespace semloc::sim {

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

namespace {

void ThrowOnEmbreeError(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  if (error != RTC_ERROR_NONE) {
    throw std::runtime_error(std::string("Embree: ") + what + " failed (error " +
                             std::to_string(static_cast<int>(error)) + ")");
  }
}

// Embree's packet calls want 32-byte aligned packets and an int mask per lane.
constexpr int kPacket = 8;

}  // namespace

RayCaster::RayCaster(const World& world) : impl_(std::make_unique<Impl>()) {
  // Embree's BVH builder would otherwise start a worker per core for every RayCaster.
  impl_->device = rtcNewDevice("threads=1");
  if (impl_->device == nullptr) throw std::runtime_error("Embree: rtcNewDevice failed");
  impl_->scene = rtcNewScene(impl_->device);
  // ROBUST keeps rays that graze shared edges of a closed mesh from slipping through it.
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);

  const std::vector<WorldInstance>& instances = world.instances();
  for (std::size_t index = 0; index < instances.size(); ++index) {
    const WorldInstance& instance = instances[index];
    std::size_t num_vertices = 0;
    std::size_t num_triangles = 0;
    for (const scenes::MeshPart& part : instance.asset->parts) {
      num_vertices += part.positions.size();
      num_triangles += part.indices.size() / 3;
    }
    // Every geometry id must exist so ids equal instance indices; an empty one stays empty.
    RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), num_vertices));
    auto* triangles = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), num_triangles));
    ThrowOnEmbreeError(impl_->device, "allocating geometry buffers");
    std::size_t vertex_base = 0;
    std::size_t v = 0;
    std::size_t t = 0;
    for (const scenes::MeshPart& part : instance.asset->parts) {
      for (const Eigen::Vector3f& position : part.positions) {
        // Transform in double: the station spans 88 m, and float products lose millimetres.
        const Eigen::Vector3d world_position = instance.T_world_mesh * position.cast<double>();
        vertices[3 * v + 0] = static_cast<float>(world_position.x());
        vertices[3 * v + 1] = static_cast<float>(world_position.y());
        vertices[3 * v + 2] = static_cast<float>(world_position.z());
        ++v;
      }
      for (std::size_t i = 0; i + 2 < part.indices.size(); i += 3) {
        triangles[3 * t + 0] = static_cast<unsigned>(vertex_base + part.indices[i + 0]);
        triangles[3 * t + 1] = static_cast<unsigned>(vertex_base + part.indices[i + 1]);
        triangles[3 * t + 2] = static_cast<unsigned>(vertex_base + part.indices[i + 2]);
        ++t;
      }
      vertex_base += part.positions.size();
    }
    num_triangles_ += num_triangles;
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(impl_->scene, geometry, static_cast<unsigned>(index));
    rtcReleaseGeometry(geometry);
    ThrowOnEmbreeError(impl_->device, "attaching a geometry");
  }
  rtcCommitScene(impl_->scene);
  ThrowOnEmbreeError(impl_->device, "building the BVH");
}

RayCaster::~RayCaster() = default;

void RayCaster::Cast(std::span<const Ray> rays, std::span<RayHit> hits) const {
  assert(rays.size() == hits.size());
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(32) RTCRayHit8 packet;
  alignas(32) int valid[kPacket];
  for (std::size_t start = 0; start < rays.size(); start += kPacket) {
    const int count = static_cast<int>(std::min<std::size_t>(kPacket, rays.size() - start));
    for (int lane = 0; lane < kPacket; ++lane) {
      valid[lane] = lane < count ? -1 : 0;
      // Unused lanes still get well-formed values: Embree reads them.
      const Ray& ray = rays[start + std::min(lane, count - 1)];
      packet.ray.org_x[lane] = ray.origin.x();
      packet.ray.org_y[lane] = ray.origin.y();
      packet.ray.org_z[lane] = ray.origin.z();
      packet.ray.dir_x[lane] = ray.direction.x();
      packet.ray.dir_y[lane] = ray.direction.y();
      packet.ray.dir_z[lane] = ray.direction.z();
      packet.ray.tnear[lane] = 0.0f;
      packet.ray.tfar[lane] = ray.max_distance;
      packet.ray.time[lane] = 0.0f;
      packet.ray.mask[lane] = 0xffffffffu;
      packet.ray.id[lane] = static_cast<unsigned>(lane);
      packet.ray.flags[lane] = 0;
      packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect8(valid, impl_->scene, &context, &packet);
    for (int lane = 0; lane < count; ++lane) {
      RayHit& hit = hits[start + lane];
      if (packet.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) {
        hit = RayHit{};
      } else {
        hit.distance = packet.ray.tfar[lane];
        hit.instance_index = static_cast<int>(packet.hit.geomID[lane]);
      }
    }
  }
}

RayHit RayCaster::Cast(const Ray& ray) const {
  RayHit hit;
  Cast(std::span<const Ray>(&ray, 1), std::span<RayHit>(&hit, 1));
  return hit;
}

}  // namespace semloc::sim
