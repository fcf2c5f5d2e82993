#include "harness/floor_plan_builder.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "scenes/mesh.h"

namespace semloc::harness {
namespace {

// Occupancy raster over the floor, row-major from floor_min.
struct Raster {
  Eigen::Vector2d origin;
  double cell = 0.1;
  int cols = 0, rows = 0;
  std::vector<unsigned char> occupied;

  void MarkSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    // Quarter-cell steps: no cell the segment crosses is skipped by more than a corner clip,
    // which the dilation closes.
    const double length = (b - a).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * cell))));
    for (int i = 0; i <= steps; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / steps);
      const int c = static_cast<int>(std::floor((p.x() - origin.x()) / cell));
      const int r = static_cast<int>(std::floor((p.y() - origin.y()) / cell));
      if (c >= 0 && r >= 0 && c < cols && r < rows) occupied[static_cast<size_t>(r) * cols + c] = 1;
    }
  }

  // Cuts the triangles of `asset` placed by `T_world_mesh` with the plane z = height.
  void SliceMesh(const scenes::MeshAsset& asset, const Eigen::Affine3d& T_world_mesh,
                 double height) {
    for (const scenes::MeshPart& part : asset.parts) {
      std::vector<Eigen::Vector3d> world(part.positions.size());
      for (size_t i = 0; i < world.size(); ++i) {
        world[i] = T_world_mesh * part.positions[i].cast<double>();
      }
      for (size_t t = 0; t + 2 < part.indices.size(); t += 3) {
        const Eigen::Vector3d* v[3] = {&world[part.indices[t]], &world[part.indices[t + 1]],
                                       &world[part.indices[t + 2]]};
        std::vector<Eigen::Vector2d> cut;
        for (int e = 0; e < 3; ++e) {
          const Eigen::Vector3d& p = *v[e];
          const Eigen::Vector3d& q = *v[(e + 1) % 3];
          const double dp = p.z() - height, dq = q.z() - height;
          if ((dp < 0.0) != (dq < 0.0)) {
            const double s = dp / (dp - dq);
            cut.push_back((p + s * (q - p)).head<2>());
          }
        }
        if (cut.size() == 2) MarkSegment(cut[0], cut[1]);
      }
    }
  }

  void Dilate(int radius) {
    for (int pass = 0; pass < radius; ++pass) {
      std::vector<unsigned char> grown = occupied;
      for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) {
          if (!occupied[static_cast<size_t>(r) * cols + c]) continue;
          for (int dr = -1; dr <= 1; ++dr) {
            for (int dc = -1; dc <= 1; ++dc) {
              const int rr = r + dr, cc = c + dc;
              if (rr >= 0 && cc >= 0 && rr < rows && cc < cols) {
                grown[static_cast<size_t>(rr) * cols + cc] = 1;
              }
            }
          }
        }
      }
      occupied.swap(grown);
    }
  }

  // Marks every free cell not 4-connected to `start` occupied; no-op if `start` is occupied or
  // off the grid.
  void FillUnreachable(const Eigen::Vector2d& start) {
    const int c0 = static_cast<int>(std::floor((start.x() - origin.x()) / cell));
    const int r0 = static_cast<int>(std::floor((start.y() - origin.y()) / cell));
    if (c0 < 0 || r0 < 0 || c0 >= cols || r0 >= rows) return;
    if (occupied[static_cast<size_t>(r0) * cols + c0]) return;
    std::vector<unsigned char> reached(occupied.size(), 0);
    std::deque<int> queue = {r0 * cols + c0};
    reached[queue.front()] = 1;
    while (!queue.empty()) {
      const int i = queue.front();
      queue.pop_front();
      const int r = i / cols, c = i % cols;
      const int next[4][2] = {{r - 1, c}, {r + 1, c}, {r, c - 1}, {r, c + 1}};
      for (const auto& [rr, cc] : next) {
        if (rr < 0 || cc < 0 || rr >= rows || cc >= cols) continue;
        const int j = rr * cols + cc;
        if (reached[j] || occupied[j]) continue;
        reached[j] = 1;
        queue.push_back(j);
      }
    }
    for (size_t i = 0; i < occupied.size(); ++i) {
      if (!reached[i]) occupied[i] = 1;
    }
  }
};

// One polygon per run of occupied cells in a row: FloorPlan marks cells by their centres, so
// a rectangle spanning the run's cells reproduces the raster exactly.
std::vector<localization::Polygon2> RowRuns(const Raster& raster) {
  std::vector<localization::Polygon2> runs;
  for (int r = 0; r < raster.rows; ++r) {
    int c = 0;
    while (c < raster.cols) {
      if (!raster.occupied[static_cast<size_t>(r) * raster.cols + c]) {
        ++c;
        continue;
      }
      const int begin = c;
      while (c < raster.cols && raster.occupied[static_cast<size_t>(r) * raster.cols + c]) ++c;
      const double x0 = raster.origin.x() + begin * raster.cell;
      const double x1 = raster.origin.x() + c * raster.cell;
      const double y0 = raster.origin.y() + r * raster.cell;
      const double y1 = y0 + raster.cell;
      runs.push_back({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
    }
  }
  return runs;
}

}  // namespace

localization::FloorPlan BuildFloorPlan(const scenes::SceneDescription& scene,
                                       const FloorPlanBuildOptions& options) {
  if (!(options.resolution_m > 0.0) || !std::isfinite(options.resolution_m) ||
      options.dilate_cells < 0 || !std::isfinite(options.slice_height_m) ||
      !(options.occluder_layer_height_m >= 0.0) ||
      !std::isfinite(options.occluder_layer_height_m)) {
    std::ostringstream message;
    message << "FloorPlanBuildOptions: resolution_m = " << options.resolution_m
            << " (must be > 0), dilate_cells = " << options.dilate_cells
            << " (must be >= 0), slice_height_m = " << options.slice_height_m
            << " (must be finite), occluder_layer_height_m = " << options.occluder_layer_height_m
            << " (must be >= 0)";
    throw InputError(message.str());
  }
  const double height =
      options.slice_height_m > 0.0 ? options.slice_height_m : scene.robot.camera_height_m;
  Raster raster;
  raster.origin = scene.floor_min;
  raster.cell = options.resolution_m;
  const Eigen::Vector2d extent = scene.floor_max - scene.floor_min;
  raster.cols = std::max(1, static_cast<int>(std::ceil(extent.x() / raster.cell)));
  raster.rows = std::max(1, static_cast<int>(std::ceil(extent.y() / raster.cell)));
  raster.occupied.assign(static_cast<size_t>(raster.cols) * raster.rows, 0);

  scenes::MeshCache meshes;
  std::vector<std::pair<std::shared_ptr<const scenes::MeshAsset>, Eigen::Affine3d>> placed;
  for (const scenes::StructureElement& s : scene.structure) {
    const Eigen::Affine3d T = scenes::PlacementTransform(s.placement);
    if (s.mesh) {
      placed.emplace_back(meshes.Get(*s.mesh), T);
    } else if (s.box_size) {
      placed.emplace_back(
          std::make_shared<const scenes::MeshAsset>(scenes::MakeBoxAsset(*s.box_size, s.material)),
          T);
    }
  }
  for (const scenes::Distractor& d : scene.distractors) {
    placed.emplace_back(meshes.Get(d.mesh), scenes::PlacementTransform(d.placement));
  }
  const Raster empty = raster;
  auto slice = [&](double z) {
    Raster cut = empty;
    for (const auto& [asset, T] : placed) cut.SliceMesh(*asset, T, z);
    cut.Dilate(options.dilate_cells);
    return cut;
  };
  raster = slice(height);
  if (options.flood_fill_from_start) {
    const Pose2 start = scene.StartPose();
    raster.FillUnreachable({start.x, start.y});
  }
  const std::vector<localization::Polygon2> obstacles = RowRuns(raster);
  if (options.occluder_layer_height_m <= 0.0) {
    return localization::FloorPlan(scene.floor_min, scene.floor_max, raster.cell, obstacles);
  }
  const double dz = options.occluder_layer_height_m;
  double top = 0.0;
  for (const scenes::ObjectInstance& o : scene.objects) top = std::max(top, o.placement.xyz.z());
  const int num_layers =
      std::min(localization::FloorPlan::kMaxLayers, static_cast<int>(std::ceil((top + 1.0) / dz)));
  std::vector<localization::Occluder> occluders;
  for (int k = 0; k < num_layers; ++k) {
    for (localization::Polygon2& run : RowRuns(slice((k + 0.5) * dz))) {
      occluders.push_back({std::move(run), k * dz, (k + 1) * dz});
    }
  }
  return localization::FloorPlan(scene.floor_min, scene.floor_max, raster.cell, obstacles, dz,
                                 occluders);
}

}  // namespace semloc::harness
