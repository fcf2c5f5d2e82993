#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

namespace semloc::localization {

// A closed polygon in the world frame's xy plane (metres), vertices in either winding order.
using Polygon2 = std::vector<Eigen::Vector2d>;

// The four corners of a box of `size` (metres, x and y before turning) centred at `centre`,
// turned by `yaw` (radians) about z: how a caller turns a scene's box structure into an
// obstacle.
Polygon2 BoxPolygon(const Eigen::Vector2d& centre, const Eigen::Vector2d& size, double yaw);

// An obstacle to sight between two heights above the floor (metres): one horizontal slice of
// structure, so that a line of sight can pass over a pilaster's base or a booth's roof.
struct Occluder {
  Polygon2 footprint;
  double z_min_m = 0.0;
  double z_max_m = 0.0;
};

// The floor as a 2D occupancy grid: free where the robot may stand, occupied inside obstacles
// (structure footprints) and outside the floor rectangle. Built from core-level polygons so
// localization never reads scene files or meshes: the harness converts a scene's structure.
// Used for uniform particle initialisation over the free floor and for line-of-sight tests.
class FloorPlan {
 public:
  // A grid over [floor_min, floor_max] (world metres) with square cells of `resolution_m`; a
  // cell is occupied if its centre lies inside any polygon. Throws semloc::InputError listing
  // every problem: floor_min not below floor_max, resolution_m <= 0 or non-finite, a polygon
  // with fewer than 3 vertices or a non-finite vertex.
  FloorPlan(const Eigen::Vector2d& floor_min, const Eigen::Vector2d& floor_max, double resolution_m,
            const std::vector<Polygon2>& obstacles = {});
  // The same, plus height-resolved occluders on the same grid: sight is then tested in 3D
  // against layers of `layer_height_m` (> 0) from the floor up, at most kMaxLayers of them
  // (occluders above the top layer are ignored: nothing the robot looks at hangs that high).
  // The 2D obstacles still decide where the robot may stand. Throws InputError as above, also
  // for layer_height_m <= 0 or an occluder with z_max_m < z_min_m or non-finite heights.
  FloorPlan(const Eigen::Vector2d& floor_min, const Eigen::Vector2d& floor_max, double resolution_m,
            const std::vector<Polygon2>& obstacles, double layer_height_m,
            const std::vector<Occluder>& occluders);

  static constexpr int kMaxLayers = 64;

  const Eigen::Vector2d& floor_min() const { return floor_min_; }
  const Eigen::Vector2d& floor_max() const { return floor_max_; }
  double resolution_m() const { return resolution_m_; }
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  int num_free_cells() const { return static_cast<int>(free_cells_.size()); }

  // True if `point` (world metres) is on the floor and in a free cell.
  bool IsFree(const Eigen::Vector2d& point) const;
  // True if no occupied cell lies on the segment from `from` to `to` (world metres), except
  // cells within `end_clearance_m` of `to`: landmarks stand against walls and pillars, and the
  // cell a landmark's map position falls in is often occupied by what it hangs on.
  bool LineOfSight(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                   double end_clearance_m) const;
  // Line of sight in 3D (z in metres above the floor) through the occluder layers: a cell
  // blocks only if an occluder covers the height the segment has over it. Without layers this
  // is the 2D test of the xy parts. Cells within end_clearance_m (horizontal) of `to` never
  // block, as above.
  bool LineOfSight3d(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                     double end_clearance_m) const;
  bool has_occluder_layers() const { return !layers_.empty(); }
  double layer_height_m() const { return layer_height_m_; }
  // A point drawn uniformly over the free cells. Throws semloc::InputError if none is free.
  Eigen::Vector2d SampleFree(std::mt19937_64& rng) const;

 private:
  bool CellOccupied(int col, int row) const;
  // Calls visit(cell index) for every cell whose centre lies inside `polygon`.
  template <typename Visit>
  void ForEachCellInside(const Polygon2& polygon, Visit&& visit) const;

  Eigen::Vector2d floor_min_;
  Eigen::Vector2d floor_max_;
  double resolution_m_ = 0.1;
  int cols_ = 0;
  int rows_ = 0;
  std::vector<std::uint8_t> occupied_;  // rows_ * cols_, row-major from floor_min_.
  std::vector<int> free_cells_;         // indices of free cells.
  double layer_height_m_ = 0.0;
  std::vector<std::uint64_t>
      layers_;  // rows_ * cols_ bit masks (bit k: layer k occluded), or empty.
};

}  // namespace semloc::localization
