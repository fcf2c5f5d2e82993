#include "localization/floor_plan.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/error.h"

namespace semloc::localization {
namespace {

std::string Num(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Even-odd rule; points on an edge count as either side (cell centres rarely sit on one).
bool InsidePolygon(const Polygon2& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace

Polygon2 BoxPolygon(const Eigen::Vector2d& centre, const Eigen::Vector2d& size, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Polygon2 corners;
  for (const auto& [u, v] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}) {
    const double dx = u * size.x(), dy = v * size.y();
    corners.emplace_back(centre.x() + c * dx - s * dy, centre.y() + s * dx + c * dy);
  }
  return corners;
}

template <typename Visit>
void FloorPlan::ForEachCellInside(const Polygon2& polygon, Visit&& visit) const {
  Eigen::Vector2d lo = polygon.front(), hi = polygon.front();
  for (const Eigen::Vector2d& v : polygon) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double cell = resolution_m_;
  const int c0 = std::max(0, static_cast<int>(std::floor((lo.x() - floor_min_.x()) / cell)));
  const int c1 =
      std::min(cols_ - 1, static_cast<int>(std::floor((hi.x() - floor_min_.x()) / cell)));
  const int r0 = std::max(0, static_cast<int>(std::floor((lo.y() - floor_min_.y()) / cell)));
  const int r1 =
      std::min(rows_ - 1, static_cast<int>(std::floor((hi.y() - floor_min_.y()) / cell)));
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const Eigen::Vector2d centre(floor_min_.x() + (c + 0.5) * cell,
                                   floor_min_.y() + (r + 0.5) * cell);
      if (InsidePolygon(polygon, centre)) visit(static_cast<std::size_t>(r) * cols_ + c);
    }
  }
}

FloorPlan::FloorPlan(const Eigen::Vector2d& floor_min, const Eigen::Vector2d& floor_max,
                     double resolution_m, const std::vector<Polygon2>& obstacles)
    : floor_min_(floor_min), floor_max_(floor_max), resolution_m_(resolution_m) {
  std::vector<Problem> problems;
  if (!floor_min.allFinite() || !floor_max.allFinite() || !(floor_min.x() < floor_max.x()) ||
      !(floor_min.y() < floor_max.y())) {
    std::ostringstream value;
    value << "[" << floor_min.x() << ", " << floor_min.y() << "].."
          << "[" << floor_max.x() << ", " << floor_max.y() << "]";
    problems.push_back({"", 0, "FloorPlan.floor", value.str(),
                        "finite corners with floor_min below floor_max in x and y (metres)"});
  }
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m)) {
    problems.push_back(
        {"", 0, "FloorPlan.resolution_m", Num(resolution_m), "must be > 0 (metres)"});
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    bool finite = true;
    for (const Eigen::Vector2d& v : obstacles[i]) finite = finite && v.allFinite();
    if (obstacles[i].size() < 3 || !finite) {
      problems.push_back({"", 0, "FloorPlan.obstacles[" + std::to_string(i) + "]",
                          std::to_string(obstacles[i].size()) + " vertices",
                          "at least 3 finite vertices (metres)"});
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));

  cols_ = std::max(1, static_cast<int>(std::ceil((floor_max.x() - floor_min.x()) / resolution_m)));
  rows_ = std::max(1, static_cast<int>(std::ceil((floor_max.y() - floor_min.y()) / resolution_m)));
  occupied_.assign(static_cast<std::size_t>(rows_) * cols_, 0);
  for (const Polygon2& polygon : obstacles) {
    ForEachCellInside(polygon, [&](std::size_t cell) { occupied_[cell] = 1; });
  }
  for (int i = 0; i < rows_ * cols_; ++i) {
    if (!occupied_[i]) free_cells_.push_back(i);
  }
}

FloorPlan::FloorPlan(const Eigen::Vector2d& floor_min, const Eigen::Vector2d& floor_max,
                     double resolution_m, const std::vector<Polygon2>& obstacles,
                     double layer_height_m, const std::vector<Occluder>& occluders)
    : FloorPlan(floor_min, floor_max, resolution_m, obstacles) {
  std::vector<Problem> problems;
  if (!(layer_height_m > 0.0) || !std::isfinite(layer_height_m)) {
    problems.push_back(
        {"", 0, "FloorPlan.layer_height_m", Num(layer_height_m), "must be > 0 (metres)"});
  }
  for (std::size_t i = 0; i < occluders.size(); ++i) {
    const Occluder& o = occluders[i];
    bool finite = std::isfinite(o.z_min_m) && std::isfinite(o.z_max_m);
    for (const Eigen::Vector2d& v : o.footprint) finite = finite && v.allFinite();
    if (o.footprint.size() < 3 || !finite || o.z_max_m < o.z_min_m) {
      problems.push_back({"", 0, "FloorPlan.occluders[" + std::to_string(i) + "]",
                          std::to_string(o.footprint.size()) + " vertices, z " + Num(o.z_min_m) +
                              ".." + Num(o.z_max_m),
                          "at least 3 finite vertices and finite z_min_m <= z_max_m (metres)"});
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  layer_height_m_ = layer_height_m;
  layers_.assign(static_cast<std::size_t>(rows_) * cols_, 0);
  for (const Occluder& o : occluders) {
    // Layer k spans [k, k + 1) * layer_height_m; an occluder marks every layer it overlaps.
    const int k0 = std::max(0, static_cast<int>(std::floor(o.z_min_m / layer_height_m)));
    const int k1 =
        std::min(kMaxLayers - 1, static_cast<int>(std::ceil(o.z_max_m / layer_height_m)) - 1);
    if (k1 < k0) continue;
    std::uint64_t mask = 0;
    for (int k = k0; k <= k1; ++k) mask |= std::uint64_t{1} << k;
    ForEachCellInside(o.footprint, [&](std::size_t cell) { layers_[cell] |= mask; });
  }
}

bool FloorPlan::CellOccupied(int col, int row) const {
  if (col < 0 || row < 0 || col >= cols_ || row >= rows_) return true;
  return occupied_[static_cast<std::size_t>(row) * cols_ + col] != 0;
}

bool FloorPlan::IsFree(const Eigen::Vector2d& point) const {
  if (point.x() < floor_min_.x() || point.y() < floor_min_.y() || point.x() > floor_max_.x() ||
      point.y() > floor_max_.y()) {
    return false;
  }
  const int col =
      std::min(cols_ - 1, static_cast<int>((point.x() - floor_min_.x()) / resolution_m_));
  const int row =
      std::min(rows_ - 1, static_cast<int>((point.y() - floor_min_.y()) / resolution_m_));
  return !CellOccupied(col, row);
}

namespace {

// Walks the segment from `from` along `delta` for `usable` of its `length` metres in half-cell
// steps, which visit every cell it crosses except corner clips (a cell-sized obstacle cannot
// hide behind those). Cells outside the floor are skipped: outside is not an obstacle for sight
// (landmarks hang on the boundary walls). Returns false at the first cell for which
// `blocks(cell_index, t)` is true (t: fraction of `length`), else true.
template <typename Blocks>
bool SegmentClear(const Eigen::Vector2d& from, const Eigen::Vector2d& delta, double length,
                  double usable, const Eigen::Vector2d& floor_min, double resolution, int cols,
                  int rows, const Blocks& blocks) {
  const double step = 0.5 * resolution;
  const int steps = static_cast<int>(std::ceil(usable / step));
  for (int i = 0; i <= steps; ++i) {
    const double t = std::min(usable, i * step) / length;
    const Eigen::Vector2d p = from + t * delta;
    const int col = static_cast<int>(std::floor((p.x() - floor_min.x()) / resolution));
    const int row = static_cast<int>(std::floor((p.y() - floor_min.y()) / resolution));
    if (col < 0 || row < 0 || col >= cols || row >= rows) continue;
    if (blocks(static_cast<std::size_t>(row) * cols + col, t)) return false;
  }
  return true;
}

}  // namespace

bool FloorPlan::LineOfSight(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                            double end_clearance_m) const {
  const Eigen::Vector2d delta = to - from;
  const double length = delta.norm();
  const double usable = length - end_clearance_m;
  if (usable <= 0.0) return true;
  return SegmentClear(from, delta, length, usable, floor_min_, resolution_m_, cols_, rows_,
                      [&](std::size_t cell, double) { return occupied_[cell] != 0; });
}

bool FloorPlan::LineOfSight3d(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                              double end_clearance_m) const {
  if (layers_.empty()) {
    return LineOfSight(Eigen::Vector2d(from.head<2>()), to.head<2>(), end_clearance_m);
  }
  const Eigen::Vector2d delta = to.head<2>() - from.head<2>();
  const double length = delta.norm();
  const double usable = length - end_clearance_m;
  if (usable <= 0.0) return true;
  return SegmentClear(from.head<2>(), delta, length, usable, floor_min_, resolution_m_, cols_,
                      rows_, [&](std::size_t cell, double t) {
                        const std::uint64_t mask = layers_[cell];
                        if (mask == 0) return false;
                        const double z = from.z() + t * (to.z() - from.z());
                        const int layer = static_cast<int>(std::floor(z / layer_height_m_));
                        return layer >= 0 && layer < kMaxLayers && ((mask >> layer) & 1u) != 0;
                      });
}

Eigen::Vector2d FloorPlan::SampleFree(std::mt19937_64& rng) const {
  if (free_cells_.empty()) throw InputError("FloorPlan: no free cell to sample a pose from");
  std::uniform_int_distribution<std::size_t> pick(0, free_cells_.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int cell = free_cells_[pick(rng)];
  const int row = cell / cols_, col = cell % cols_;
  const double x = floor_min_.x() + (col + unit(rng)) * resolution_m_;
  const double y = floor_min_.y() + (row + unit(rng)) * resolution_m_;
  return {std::min(x, floor_max_.x()), std::min(y, floor_max_.y())};
}

}  // namespace semloc::localization
