#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/object_map.h"
#include "localization/floor_plan.h"
#include "localization/particle_filter_options.h"

namespace semloc::localization::internal {

// Which landmarks a particle sees (eq. 7's Phi: within range of the camera, plus occlusion by
// the floor plan), tabulated on a grid of VisibilityOptions::cell_m cells over the sampled
// area. The range test is exact per pose (3D, from the camera); occlusion is per cell.
class VisibilityTable {
 public:
  VisibilityTable() = default;
  // Grid over [area_min, area_max] (world metres). The occlusion table is built only with a
  // floor plan and options.occlusion_aware. `map` must be valid with at most 65535 landmarks.
  VisibilityTable(const VisibilityOptions& options, const ObjectMap& map,
                  const Eigen::Vector2d& area_min, const Eigen::Vector2d& area_max,
                  const FloorPlan* floor_plan);

  // Whether `landmark` (index into the map's landmarks) counts as visible from `position`.
  bool IsVisible(const Eigen::Vector2d& position, int landmark) const;

  double range_m() const { return range_m_; }
  double cell_m() const { return cell_m_; }
  const Eigen::Vector2d& origin() const { return origin_; }  // corner of cell 0.
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  int num_classes() const { return num_classes_; }
  // Class `cls` (class_id - 1): indices into the map's landmarks.
  const std::vector<int>& landmarks_of_class(int cls) const { return landmarks_of_class_[cls]; }
  // Landmark positions and (landmark z - camera height)^2, by landmark index.
  const double* landmark_x() const { return landmark_x_.data(); }
  const double* landmark_y() const { return landmark_y_.data(); }
  const double* landmark_dz2() const { return landmark_dz2_.data(); }
  // One byte per landmark, non-zero where cell `cell` (row-major) is not occluded from it;
  // null without an occlusion table.
  const unsigned char* visible_row(std::size_t cell) const {
    return visible_.empty() ? nullptr : &visible_[cell * landmark_x_.size()];
  }
  // Per cell and class, the landmarks a particle in the cell may see: within range of some
  // point of the cell and not occluded from it. Cell k's class c list is
  // candidates()[candidate_start()[k * C + c] .. candidate_start()[k * C + c + 1]), C classes.
  const std::uint32_t* candidate_start() const { return candidate_start_.data(); }
  const std::uint16_t* candidates() const { return candidates_.data(); }

 private:
  void BuildOcclusion(const VisibilityOptions& options, const ObjectMap& map,
                      const FloorPlan& floor_plan);
  void BuildCandidates();

  double range_m_ = 0.0, cell_m_ = 1.0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int cols_ = 0, rows_ = 0;
  int num_classes_ = 0;
  std::vector<std::vector<int>> landmarks_of_class_;
  std::vector<double> landmark_x_, landmark_y_, landmark_dz2_;
  std::vector<unsigned char> visible_;  // occlusion: one byte per (cell, landmark).
  std::vector<std::uint32_t> candidate_start_;
  std::vector<std::uint16_t> candidates_;
};

}  // namespace semloc::localization::internal
