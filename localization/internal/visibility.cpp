#include "localization/internal/visibility.h"

#include <algorithm>
#include <cmath>

#include "localization/internal/landmarks_by_class.h"

namespace semloc::localization::internal {

VisibilityTable::VisibilityTable(const VisibilityOptions& options, const ObjectMap& map,
                                 const Eigen::Vector2d& area_min, const Eigen::Vector2d& area_max,
                                 const FloorPlan* floor_plan)
    : range_m_(options.range_m), cell_m_(options.cell_m), origin_(area_min) {
  landmarks_of_class_ = LandmarksByClass(map);
  num_classes_ = static_cast<int>(landmarks_of_class_.size());
  for (const Landmark& l : map.landmarks) {
    landmark_x_.push_back(l.xyz_world.x());
    landmark_y_.push_back(l.xyz_world.y());
    const double dz = l.xyz_world.z() - options.camera_height_m;
    landmark_dz2_.push_back(dz * dz);
  }
  const double cell = cell_m_;
  cols_ = std::max(1, static_cast<int>(std::ceil((area_max.x() - area_min.x()) / cell)));
  rows_ = std::max(1, static_cast<int>(std::ceil((area_max.y() - area_min.y()) / cell)));
  if (floor_plan && options.occlusion_aware) BuildOcclusion(options, map, *floor_plan);
  BuildCandidates();
}

void VisibilityTable::BuildCandidates() {
  const double cell = cell_m_;
  // A landmark farther (horizontally) than range + half a cell diagonal from a cell's centre is
  // out of range from every point of the cell.
  const double reach = range_m_ + cell * std::sqrt(0.5) + 1e-9;
  const int num_classes = num_classes_;
  const std::size_t num_landmarks = landmark_x_.size();
  candidate_start_.assign(static_cast<std::size_t>(cols_) * rows_ * num_classes + 1, 0);
  candidates_.clear();
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      const std::size_t k = static_cast<std::size_t>(r) * cols_ + c;
      const double cx = origin_.x() + (c + 0.5) * cell;
      const double cy = origin_.y() + (r + 0.5) * cell;
      for (int cls = 0; cls < num_classes; ++cls) {
        candidate_start_[k * num_classes + cls] = static_cast<std::uint32_t>(candidates_.size());
        for (int l : landmarks_of_class_[cls]) {
          if (std::hypot(landmark_x_[l] - cx, landmark_y_[l] - cy) > reach) continue;
          if (!visible_.empty() && !visible_[k * num_landmarks + l]) continue;
          candidates_.push_back(static_cast<std::uint16_t>(l));
        }
      }
    }
  }
  candidate_start_.back() = static_cast<std::uint32_t>(candidates_.size());
}

void VisibilityTable::BuildOcclusion(const VisibilityOptions& options, const ObjectMap& map,
                                     const FloorPlan& floor_plan) {
  const double cell = cell_m_;
  const int num_landmarks = static_cast<int>(map.landmarks.size());
  visible_.assign(static_cast<std::size_t>(cols_) * rows_ * num_landmarks, 1);
  const double range = options.range_m + cell;  // beyond range Phi is 0 anyway.
  // Heights above each class's map position that sight is tested to (see the options).
  std::vector<std::vector<double>> sight_heights(map.class_names.size(),
                                                 {options.landmark_sight_height_m});
  if (floor_plan.has_occluder_layers()) {
    for (std::size_t k = 0; k < map.class_extents.size(); ++k) {
      const VerticalExtent& e = map.class_extents[k];
      const double h = e.top_m - e.bottom_m;
      sight_heights[k] = {e.bottom_m + 0.25 * h, e.bottom_m + 0.5 * h, e.bottom_m + 0.9 * h};
    }
  }
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      const Eigen::Vector2d centre(origin_.x() + (c + 0.5) * cell, origin_.y() + (r + 0.5) * cell);
      const Eigen::Vector3d eye(centre.x(), centre.y(), options.camera_height_m);
      for (int l = 0; l < num_landmarks; ++l) {
        const Landmark& landmark = map.landmarks[l];
        if ((landmark.xyz_world.head<2>() - centre).norm() > range) continue;
        bool seen = false;
        for (double h : sight_heights[landmark.class_id - 1]) {
          seen =
              seen || floor_plan.LineOfSight3d(eye, landmark.xyz_world + Eigen::Vector3d(0, 0, h),
                                               options.end_clearance_m);
        }
        visible_[(static_cast<std::size_t>(r) * cols_ + c) * num_landmarks + l] = seen;
      }
    }
  }
}

bool VisibilityTable::IsVisible(const Eigen::Vector2d& position, int landmark) const {
  const double dx = landmark_x_[landmark] - position.x();
  const double dy = landmark_y_[landmark] - position.y();
  const double range = range_m_;
  if (dx * dx + dy * dy + landmark_dz2_[landmark] > range * range) return false;
  if (visible_.empty()) return true;
  const double cell = cell_m_;
  const int c = std::clamp(static_cast<int>((position.x() - origin_.x()) / cell), 0, cols_ - 1);
  const int r = std::clamp(static_cast<int>((position.y() - origin_.y()) / cell), 0, rows_ - 1);
  return visible_[(static_cast<std::size_t>(r) * cols_ + c) * landmark_x_.size() + landmark] != 0;
}

}  // namespace semloc::localization::internal
