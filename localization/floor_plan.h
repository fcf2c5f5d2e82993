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
  // A point drawn uniformly over the free cells. Throws semloc::InputError if none is free.
  Eigen::Vector2d SampleFree(std::mt19937_64& rng) const;

 private:
  bool CellOccupied(int col, int row) const;

  Eigen::Vector2d floor_min_;
  Eigen::Vector2d floor_max_;
  double resolution_m_ = 0.1;
  int cols_ = 0;
  int rows_ = 0;
  std::vector<std::uint8_t> occupied_;  // rows_ * cols_, row-major from floor_min_.
  std::vector<int> free_cells_;         // indices of free cells.
};

}  // namespace semloc::localization
